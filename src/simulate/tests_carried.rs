//! Trolleys and suitcases pulled through the room, as the laser sees them: hand-computed
//! ray casts, and who pulls one in a planned corpus.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::carried::{self, crossings, Pulled, PULL_SHARE};
use super::laser::{Laser, Shape, Target, REALISTIC};
use super::plan::{plan, Activity, Attention};
use super::tests::{experiments, standing};
use super::world::{Circle, World};

#[test]
fn a_pulled_trolley_is_cast_where_its_hand_computed_outline_is() {
    let world = World::home();
    let laser = Laser::new(&world, &super::SimConfig::default().sensors);
    assert_eq!(laser.origin, [0.10, 0.0]);
    // A walker at (3.0, 0) heading +y (across the laser's view) pulls a 0.36 x 0.24 m trolley
    // 0.65 m behind and 0.20 m to the left (the -x side): its centre is at (2.80, -0.65), its
    // sides x 2.62..2.98 and y -0.77..-0.53.
    let b = standing([3.0, 0.0], std::f64::consts::FRAC_PI_2);
    let c = Pulled {
        t0: 0,
        t1: 1,
        width_m: 0.36,
        depth_m: 0.24,
        trail_m: 0.65,
        side_m: 0.20,
    };
    let q = c.footprint(&b);
    let xs = q.map(|p| p[0]);
    let ys = q.map(|p| p[1]);
    let span = |v: [f64; 4]| {
        (
            v.iter().copied().fold(f64::INFINITY, f64::min),
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    };
    let ((x0, x1), (y0, y1)) = (span(xs), span(ys));
    assert!(
        (x0 - 2.62).abs() < 1e-12 && (x1 - 2.98).abs() < 1e-12,
        "{q:?}"
    );
    assert!(
        (y0 + 0.77).abs() < 1e-12 && (y1 + 0.53).abs() < 1e-12,
        "{q:?}"
    );
    // From the laser at (0.10, 0) the near side x = 2.62 spans bearings atan2(-0.77, 2.52) =
    // -16.99 to atan2(-0.53, 2.52) = -11.88 degrees, and the side y = -0.53 (which faces the
    // laser, at y 0) continues to atan2(-0.53, 2.88) = -10.43 degrees: 13 beams at 0.5.
    let shins: Vec<Shape> = b
        .legs
        .iter()
        .map(|&l| Shape::Circle(Circle { c: l, r: 0.06 }))
        .collect();
    let mut shapes = shins.clone();
    shapes.push(Shape::Quad(q));
    let mut owner = vec![usize::MAX; laser.beams()];
    let r = laser.trace_shapes(&shapes, &mut owner);
    let empty = laser.trace(&[]);
    let corner = (-0.53f64).atan2(2.52);
    let (lo, hi) = ((-0.77f64).atan2(2.52), (-0.53f64).atan2(2.88));
    assert!((lo.to_degrees() + 16.99).abs() < 0.01 && (hi.to_degrees() + 10.43).abs() < 0.01);
    let mut on = 0;
    for (i, &ri) in r.iter().enumerate() {
        let a = laser.angle_min + i as f64 * laser.increment;
        if a > lo + 1e-9 && a < hi - 1e-9 {
            let want = if a <= corner {
                2.52 / a.cos()
            } else {
                0.53 / (-a).sin()
            };
            assert!((ri - want).abs() < 1e-9, "beam {i} at {a}: {ri} vs {want}");
            assert_eq!(owner[i], 2);
            on += 1;
        } else if a < lo - 0.01 || a > hi + 0.01 {
            // elsewhere only the shins (near bearing 0) or the room
            assert!(owner[i] != 2);
            if owner[i] == usize::MAX {
                assert_eq!(ri, empty[i]);
            }
        }
    }
    assert_eq!(on, 13);
    // The shins are still there, unhidden: 2.85 - 0.06 - 0.10 = 2.69 m straight ahead.
    let ahead = (-laser.angle_min / laser.increment).round() as usize;
    assert!(
        (r[ahead] - 2.69).abs() < 1e-9 && owner[ahead] == 0,
        "{}",
        r[ahead]
    );
}

#[test]
fn the_realistic_scan_shows_the_trolley_of_a_planned_crossing() {
    let cfg = experiments("paper.toml");
    let world = World::home();
    let cp = plan(&cfg, &world).unwrap();
    let (mut n_cross, mut n_pulled) = (0usize, 0usize);
    let mut checked = 0;
    for s in &cp.sessions {
        for p in &s.people {
            let cr = crossings(p, &world);
            // crossings never play, approach, sit or go to the sink
            for &(t0, t1) in &cr {
                for seg in p.segments.iter().filter(|g| g.t0 >= t0 && g.t1 <= t1) {
                    assert!(!matches!(seg.act, Activity::Sit { .. }));
                    assert!(!matches!(
                        seg.att,
                        Attention::Play | Attention::Robot | Attention::Table | Attention::Sink
                    ));
                }
            }
            n_cross += cr.len();
            let pulled = carried::pulled(p, &world);
            n_pulled += pulled.len();
            for c in pulled.iter().take(1) {
                // the first time in the crossing the trolley's centre is 1.5-4 m in front
                // of the laser and the walker is in the room
                let laser = Laser::new(&world, &cfg.sensors);
                let t = (c.t0..c.t1).step_by(80_000_000).find(|&t| {
                    super::motion::state(p, &world, t).is_some_and(|b| {
                        let q = c.footprint(&b);
                        let m = [(q[0][0] + q[2][0]) / 2.0, (q[0][1] + q[2][1]) / 2.0];
                        let d = (m[0] - 0.1).hypot(m[1]);
                        World::in_room(b.pos)
                            && World::in_room(m)
                            && m[0] > 0.5
                            && (1.5..4.0).contains(&d)
                    })
                });
                let Some(t) = t else { continue };
                let b = super::motion::state(p, &world, t).unwrap();
                let q = c.footprint(&b);
                let m = [(q[0][0] + q[2][0]) / 2.0, (q[0][1] + q[2][1]) / 2.0];
                let beam = (((m[1]).atan2(m[0] - 0.1) - laser.angle_min) / laser.increment).round()
                    as usize;
                let mut owner = vec![usize::MAX; laser.beams()];
                let truth = laser.trace_shapes(&[Shape::Quad(q)], &mut owner);
                if owner[beam] != 0 || truth[beam] > laser.trace(&[])[beam] - 0.05 {
                    continue; // behind furniture from the laser
                }
                let st = vec![Some(b.clone())];
                let tg: Vec<Target> = carried::targets(&st, std::slice::from_ref(&pulled), t);
                assert_eq!(tg.len(), 1);
                let mut rng = ChaCha8Rng::seed_from_u64(5);
                let hits = (0..20)
                    .filter(|_| {
                        let scan = laser.scan_realistic(&tg, &REALISTIC, &mut rng);
                        (scan[beam] as f64 - truth[beam]).abs() < 0.05
                    })
                    .count();
                // the 1 % dropouts and the mixed pixels at its edges aside, the beam at the
                // trolley's centre returns its near side
                assert!(hits >= 17, "{hits} of 20 at {t} ({} m)", truth[beam]);
                // outside its crossing nothing is pulled
                assert!(carried::targets(&st, std::slice::from_ref(&pulled), c.t1).is_empty());
                checked += 1;
            }
        }
    }
    // The paper's plan has some 45 crossings; PULL_SHARE of them, within a wide binomial band.
    let want = PULL_SHARE * n_cross as f64;
    let sd = (want * (1.0 - PULL_SHARE)).sqrt();
    eprintln!("{n_pulled} of {n_cross} crossings pull something; {checked} scans checked");
    assert!(n_cross >= 30, "{n_cross} crossings");
    assert!(
        (n_pulled as f64 - want).abs() < 3.0 * sd,
        "{n_pulled} vs {want:.1}"
    );
    assert!(checked >= 2, "{checked}");
}
