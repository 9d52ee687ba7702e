//! The driving robot and the bystanders (`drive.rs`, `bystanders.rs`): the base keeps its
//! limits and its distance from the furniture and is home for every game, the odometry is
//! exact without error and drifts little with it, the laser sees the room from the base's
//! pose, the bystanders stand by walls from the start, and an immobile robot's corpus has
//! the bytes it had before driving existed.

use std::f64::consts::PI;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use sha2::{Digest, Sha256};

use super::bystanders::{nearest_on, SPOTS};
use super::config::Profile;
use super::drive::{odometry, DriveParams, RobotPath, STEP_NANOS};
use super::laser::Laser;
use super::motion::state;
use super::plan::{plan, Activity, SEC};
use super::tests::experiments;
use super::world::{wrap, World, P2};

fn seg_dist(p: P2, a: P2, b: P2) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let l2 = ab[0] * ab[0] + ab[1] * ab[1];
    let u = (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2.max(1e-12)).clamp(0.0, 1.0);
    (p[0] - a[0] - u * ab[0]).hypot(p[1] - a[1] - u * ab[1])
}

/// Distance from `p` to the nearest wall, furniture side or leg surface.
fn clearance(w: &World, p: P2) -> f64 {
    let walls = w.walls.iter().map(|s| seg_dist(p, s.a, s.b));
    let legs = w
        .legs
        .iter()
        .map(|c| (p[0] - c.c[0]).hypot(p[1] - c.c[1]) - c.r);
    walls.chain(legs).fold(f64::INFINITY, f64::min)
}

fn segments_cross(a: P2, b: P2, c: P2, d: P2) -> bool {
    let o = |p: P2, q: P2, r: P2| (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    o(a, b, c) * o(a, b, d) < 0.0 && o(c, d, a) * o(c, d, b) < 0.0
}

#[test]
fn the_driving_robot_keeps_its_limits_its_clearance_and_its_home_during_games() {
    let cfg = experiments("driving.toml");
    let w = World::home();
    let cp = plan(&cfg, &w).unwrap();
    let p = &cfg.drive;
    let dt = STEP_NANOS as f64 / 1e9;
    let (mut away, mut steps, mut metres) = (0usize, 0usize, 0.0);
    for s in &cp.sessions {
        let path = RobotPath::plan(p, &w, s);
        assert!(path.poses.len() as i64 * STEP_NANOS >= s.duration_nanos());
        for q in path.poses.windows(2) {
            let d = (q[1][0] - q[0][0]).hypot(q[1][1] - q[0][1]);
            assert!(d / dt <= p.speed_mps + 1e-9, "{} m/s", d / dt);
            assert!(wrap(q[1][2] - q[0][2]).abs() / dt <= p.turn_rate_radps + 1e-9);
            metres += d;
        }
        for q in &path.poses {
            steps += 1;
            if q != &[0.0, 0.0, 0.0] {
                away += 1;
                // a base of 0.25 m radius with 0.2 m to spare
                assert!(clearance(&w, [q[0], q[1]]) > 0.45, "{q:?}");
            }
        }
        for e in &s.episodes {
            for t in (e.decide - 4 * SEC..e.leave_end + 2 * SEC).step_by(STEP_NANOS as usize) {
                assert_eq!(path.at(t), [0.0, 0.0, 0.0], "away during a game at {t}");
            }
        }
    }
    let share = away as f64 / steps as f64;
    assert!(
        share > 0.5 && metres > 40.0,
        "away {share:.2}, {metres:.1} m"
    );
}

#[test]
fn odometry_is_exact_without_error_and_drifts_little_with_it() {
    let cfg = experiments("driving.toml");
    let w = World::home();
    let s = &plan(&cfg, &w).unwrap().sessions[0];
    let path = RobotPath::plan(&cfg.drive, &w, s);
    let exact = DriveParams {
        odom_scale_error: 0.0,
        odom_turn_error: 0.0,
        odom_rot_per_rad: 0.0,
        odom_rot_per_m: 0.0,
        odom_trans_per_m: 0.0,
        ..cfg.drive.clone()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let o = odometry(&exact, &path, &mut rng);
    assert_eq!(o.len(), path.poses.len());
    for (r, q) in o.iter().zip(&path.poses) {
        assert!(
            (r.pose[0] - q[0]).hypot(r.pose[1] - q[1]) < 1e-6,
            "{r:?} {q:?}"
        );
        assert!(wrap(r.pose[2] - q[2]).abs() < 1e-9);
    }
    // With the default errors: the error grows with the distance driven, stays within a few
    // per cent of it, and nothing moves while the base stands.
    let mut worst: f64 = 0.0;
    for seed in 0..8 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let o = odometry(&cfg.drive, &path, &mut rng);
        let mut driven = 0.0;
        for k in 1..o.len() {
            let (a, b) = (path.poses[k - 1], path.poses[k]);
            driven += (b[0] - a[0]).hypot(b[1] - a[1]);
            if a == b {
                assert_eq!(o[k].pose, o[k - 1].pose);
            }
        }
        let (r, q) = (o[o.len() - 1].pose, path.poses[o.len() - 1]);
        let err = (r[0] - q[0]).hypot(r[1] - q[1]);
        worst = worst.max(err / driven);
        assert!(wrap(r[2] - q[2]).abs() < 0.2, "yaw error {}", r[2] - q[2]);
    }
    eprintln!("worst odometry position error over 8 seeds: {worst:.4} of the distance");
    assert!(
        worst > 1e-4 && worst < 0.05,
        "worst drift {worst:.4} of the distance"
    );
}

#[test]
fn a_laser_on_a_driven_base_sees_the_room_from_its_pose() {
    let cfg = experiments("driving.toml");
    let w = World::home();
    // At home the placed laser is the immobile one.
    let home = Laser::at_pose(&w, &cfg.sensors, [0.0, 0.0, 0.0]);
    assert_eq!(home.trace(&[]), Laser::new(&w, &cfg.sensors).trace(&[]));
    // Facing +y at (2, 0): the laser sits at (2, 0.1); straight ahead the kitchen island's
    // side at y = 3.0 is 2.9 m away.
    let pose = [2.0, 0.0, PI / 2.0];
    let l = Laser::at_pose(&w, &cfg.sensors, pose);
    let r = l.trace(&[]);
    let ahead = ((0.0 - l.angle_min) / l.increment).round() as usize;
    assert!((r[ahead] - 2.9).abs() < 1e-9, "{}", r[ahead]);
    // Every return lies on the static scene.
    for (i, &t) in r.iter().enumerate() {
        if t.is_finite() {
            let a = pose[2] + l.angle_min + i as f64 * l.increment;
            let p = [l.origin[0] + t * a.cos(), l.origin[1] + t * a.sin()];
            assert!(clearance(&w, p) < 1e-6, "beam {i} ends at {p:?}");
        }
    }
}

#[test]
fn bystander_spots_are_by_walls_clear_of_walkways_and_off_the_route() {
    let w = World::home();
    let route = DriveParams::default().route;
    let mut near_route = 0;
    for (p, out) in SPOTS {
        assert!(World::in_room(p));
        let c = clearance(&w, p);
        assert!(
            (0.25..0.75).contains(&c),
            "{p:?}: {c:.2} m from the nearest obstacle"
        );
        let walk = w
            .edges
            .iter()
            .map(|&(a, b)| seg_dist(p, w.nodes[a], w.nodes[b]))
            .fold(f64::INFINITY, f64::min);
        assert!(walk > 0.55, "{p:?}: {walk:.2} m from a walkway");
        for ch in &w.chairs {
            assert!((p[0] - ch.seat[0]).hypot(p[1] - ch.seat[1]) > 0.8);
        }
        let q = nearest_on(&route, p);
        let d = (q[0] - p[0]).hypot(q[1] - p[1]);
        assert!(d > 0.9, "{p:?}: {d:.2} m from the route");
        near_route += (d < 3.0) as usize;
        // the outward direction points into the room
        let ahead = [p[0] + 0.5 * out.cos(), p[1] + 0.5 * out.sin()];
        assert!(clearance(&w, ahead) > c, "{p:?} faces a wall");
        // the way to the walking graph crosses no wall
        let n = w.nodes[w.nearest_node(p)];
        for s in &w.walls {
            assert!(!segments_cross(p, n, s.a, s.b), "{p:?} -> {n:?}");
        }
    }
    assert!(
        near_route >= 5,
        "{near_route} spots within 3 m of the route"
    );
}

#[test]
fn bystanders_stand_from_the_start_and_never_share_a_spot() {
    let cfg = experiments("driving.toml");
    let w = World::home();
    let cp = plan(&cfg, &w).unwrap();
    for s in &cp.sessions {
        let by: Vec<_> = s.people.iter().filter(|p| p.id.contains('B')).collect();
        assert_eq!(by.len(), cfg.bystanders.count);
        for p in &by {
            assert!(matches!(p.segments[0].act, Activity::Stand { .. }));
            assert_eq!(p.segments[0].t0, 0);
            assert!(World::in_room(state(p, &w, 0).unwrap().pos));
        }
        for t in (0..s.duration_nanos()).step_by(SEC as usize) {
            let st: Vec<P2> = by
                .iter()
                .filter_map(|p| state(p, &w, t))
                .map(|b| b.pos)
                .collect();
            assert_eq!(st.len(), by.len(), "a bystander left at {t}");
            for i in 0..st.len() {
                for j in i + 1..st.len() {
                    let d = (st[i][0] - st[j][0]).hypot(st[i][1] - st[j][1]);
                    assert!(d > 0.05 || t == 0, "two bystanders at one spot at {t}");
                }
            }
        }
    }
}

/// SHA-256 of `tiny.toml`'s recordings and people tables (clean and realistic): with the
/// driving robot and the bystanders off, the simulator writes the bytes it wrote before they
/// existed (commit 566e319; the recordings' hashes re-taken when the laser's range noise
/// became the measured one, the truth tables unchanged; the truth tables' re-taken when
/// they gained the `laser_returns` column, the recordings unchanged). A different platform maths library may change them; the
/// same-seed test in `tests.rs` then still holds.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
#[test]
fn an_immobile_robot_writes_the_bytes_it_wrote_before_driving_existed() {
    let want = [
        (
            Profile::Clean,
            "recordings/S01.mcap",
            "fa6810e082d5609a4e4b5fa9ea9d346772b5a2de96a86c3115724793bbef7516",
        ),
        (
            Profile::Clean,
            "recordings/S02.mcap",
            "5fcb9dd49a44bf29115f955fc7c9151f10fec0361735ceb2357ac01bf642cd4b",
        ),
        (
            Profile::Clean,
            "truth/S01_people.parquet",
            "bae0144b1decd7fb791cda3155023f87475b06aa2f98e743f6361bdc4dfb722f",
        ),
        (
            Profile::Clean,
            "truth/S02_people.parquet",
            "4a67274b586e01b8cee4252b4749cce63825a1bf18d77f3cd0f189f3b3e79084",
        ),
        (
            Profile::Realistic,
            "recordings/S01.mcap",
            "c37250bc009ee1a974a7921e28da0a766171f99a4f5bdaeb25835e8a33288bc1",
        ),
        (
            Profile::Realistic,
            "recordings/S02.mcap",
            "a9abe177bc7a5a59802443c490c7eb416c133653297dd7f7f00b2a7a4e94e97f",
        ),
        (
            Profile::Realistic,
            "truth/S01_people.parquet",
            "d0e3aacf03549ed73e5693c3315cfe02dc48e4d12cdafbae1aa421afaa5e03e5",
        ),
        (
            Profile::Realistic,
            "truth/S02_people.parquet",
            "1de70776b1269326e9631e769f82511a0d696d5264d6465c3d35431dd987f322",
        ),
    ];
    for profile in [Profile::Clean, Profile::Realistic] {
        let mut cfg = experiments("tiny.toml");
        cfg.profile = profile;
        assert!(!cfg.drive.enabled && cfg.bystanders.count == 0);
        let d = tempfile::tempdir().unwrap();
        super::run(&cfg, None, d.path(), &|_, _| {}).unwrap();
        for (_, file, sum) in want.iter().filter(|w| w.0 == profile) {
            let bytes = std::fs::read(d.path().join(file)).unwrap();
            let got: String = Sha256::digest(&bytes)
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect();
            assert_eq!(&got, sum, "{} {file}", profile.as_str());
        }
    }
}
