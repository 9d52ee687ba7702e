//! The laser tracker on people beyond the range of the labelled legs its leg detector was
//! trained on, seen by a scanner as fine as the detector's own from a robot with odometry.

use super::tests::tracked_with_odometry;
use super::testscene::{Scene, Walker};
use super::*;
use std::collections::HashMap;

#[test]
fn walkers_beyond_the_labelled_range_are_found_by_a_fine_scanner_with_odometry() {
    // A 768-beam 270° scanner at 7.5 Hz (the labelled bags' own) on a robot driving with
    // odometry; two people walk across 7-9 m and 5-7 m away, one walks towards it from 12 m,
    // four stand at 2-7 m, and three shin-wide posts stand 6-8 m away. The leg detector has
    // seen no leg beyond 5 m and doubts the 3-4 returns of one there (scores 0.3-0.5): such
    // a cluster is now a leg as likely as not, and a walking person once it has walked.
    // Measured (scans with a track within 0.5 m): the walkers 31 of 32, 46 of 49 and 50 of 50
    // (12, 0 and 34 before), the person standing at 6.6 m 51 of 73 (14), the others as before;
    // 3 false positives either way, none on a post.
    let stand = |x: f64, y: f64| {
        let mut w = Walker::new(vec![(0.0, x, y), (20.0, x, y)]);
        w.step_m = 0.1;
        w
    };
    let walkers = vec![
        Walker::new(vec![(0.0, 9.0, -6.0), (9.0, 9.0, 6.0)]),
        Walker::new(vec![(0.0, 6.5, 5.0), (8.0, 6.5, -6.5)]),
        Walker::new(vec![(0.0, 12.0, 1.0), (10.0, 3.0, 1.0)]),
        stand(3.5, -1.5),
        stand(5.5, 2.0),
        stand(7.0, -2.5),
        stand(8.5, 1.5),
    ];
    let n = walkers.len();
    let mut scene = Scene::room(walkers);
    let (x0, x1, y0, y1) = (-3.0, 14.0, -7.0, 7.0);
    scene.walls = vec![
        ([x0, y0], [x1, y0]),
        ([x1, y0], [x1, y1]),
        ([x1, y1], [x0, y1]),
        ([x0, y1], [x0, y0]),
    ];
    scene.posts = vec![
        ([3.0, -5.8], 0.05),
        ([3.0, 6.0], 0.06),
        ([-1.5, -6.2], 0.05),
    ];
    scene.noise_m = 0.005;
    scene.beams = 768;
    scene.angle_increment = (270.0f64 / 767.0).to_radians();
    scene.period_s = 1.0 / 7.5;
    scene.robot_motion = Some(([0.3, 0.0], 0.02));
    let frames = scene.render(90, 5);
    let stream = tracked_with_odometry(&scene, &frames);
    let by_time: HashMap<i64, &Sample> = stream.samples.iter().map(|x| (x.time_nanos, x)).collect();
    let near = |p: &Person, q: [f64; 2]| (p.values[1] - q[0]).hypot(p.values[2] - q[1]) < 0.5;
    let mut found = vec![(0usize, 0usize); n];
    let mut false_positives = 0;
    let t0 = frames[0].time_nanos;
    for f in frames.iter().filter(|f| f.time_nanos - t0 >= 1_500_000_000) {
        let people: &[Person] = by_time.get(&f.time_nanos).map_or(&[], |x| &x.people);
        for tr in f
            .truth
            .iter()
            .filter(|tr| tr.pos[0].hypot(tr.pos[1]) <= 8.0)
        {
            found[tr.walker].1 += 1;
            found[tr.walker].0 += people.iter().any(|p| near(p, tr.pos)) as usize;
        }
        false_positives += people
            .iter()
            .filter(|p| !f.truth.iter().any(|tr| near(p, tr.pos)))
            .count();
    }
    let share = |k: usize| found[k].0 as f64 / found[k].1 as f64;
    let what = format!("{found:?}, {false_positives} false positives");
    assert!((0..3).all(|k| share(k) > 0.9), "{what}");
    assert!(share(3) == 1.0 && share(4) > 0.85, "{what}");
    assert!(false_positives <= 10, "{what}");
}
