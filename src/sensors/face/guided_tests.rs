//! Tests of the guided face search: the images it picks, the regions the skeletons and the
//! laser give, and when it scans the whole frame.

use super::*;

const MS: i64 = 1_000_000;

#[test]
fn the_newest_image_at_each_tick_is_kept() {
    // 30 Hz images (33.3 ms) on 80 ms ticks from 0: ticks 0, 80, 160, 240 ms.
    let times: Vec<i64> = (0..9).map(|i| i * 100 * MS / 3).collect();
    // 0 (tick 0), 66.7 (tick 80), 133.3 (tick 160), 233.3 (tick 240), 266.7 (the last)
    assert_eq!(tick_images(&times, 0, 80 * MS), vec![0, 2, 4, 7, 8]);
    // an image exactly on a tick is the newest at it
    assert_eq!(
        tick_images(&[0, 40 * MS, 80 * MS, 90 * MS], 0, 80 * MS),
        vec![0, 2, 3]
    );
    // a camera that stops for 10 s: the last image before the gap is searched once (the
    // image at 0 is the newest at tick 0)
    assert_eq!(
        tick_images(&[0, 10 * MS, 10_000 * MS], 0, 80 * MS),
        vec![0, 1, 2]
    );
    assert_eq!(
        tick_images(&[5 * MS, 10 * MS, 10_000 * MS], 0, 80 * MS),
        vec![1, 2]
    );
    // images before the clock starts count for the first tick only
    assert_eq!(
        tick_images(&[-50 * MS, -10 * MS, 30 * MS], 0, 80 * MS),
        vec![1, 2]
    );
    assert_eq!(tick_images(&[], 0, 80 * MS), Vec::<usize>::new());
    // the same through push/finish, carrying the items
    let mut t = FrameTicks::new(5 * MS, 80 * MS);
    assert_eq!(t.push(0, 'a'), None);
    assert_eq!(t.push(4 * MS, 'b'), None); // both before the tick at 5 ms
    assert_eq!(t.push(6 * MS, 'c'), Some((4 * MS, 'b')));
    assert_eq!(t.finish(), Some((6 * MS, 'c')));
}

fn search(params: &FaceParams) -> FaceSearch<'static> {
    // a camera 1.1 m above the floor looking along the robot's x axis
    FaceSearch::new(
        Cascade::frontal_face_default(),
        params,
        Transform::from_xyz_yaw([0.0, 0.0, 1.1], 0.0),
        0,
    )
}

#[test]
fn a_head_joint_gives_a_region_around_it_at_its_size() {
    let p = FaceParams::default();
    let s = search(&p);
    let f = 320.0 / 31f64.to_radians().tan();
    // a head 2 m ahead, 0.5 m left, 0.3 m above the camera (camera frame)
    let body = BodyEvidence {
        head: [2.0, 0.5, 0.3],
        legs: vec![],
    };
    let r = s.regions(
        640,
        480,
        SearchContext {
            legs: &[],
            bodies: std::slice::from_ref(&body),
        },
    );
    assert_eq!(r.len(), 1);
    let (u, v) = (320.0 - f * 0.5 / 2.0, 240.0 - f * 0.3 / 2.0);
    // an adult face box (0.18 m) centred on the joint lies in it, at its size
    let side = (f * 0.18 / 2.0).round() as i32;
    let b = Rect {
        x: (u - side as f64 / 2.0) as i32,
        y: (v - side as f64 / 2.0) as i32,
        width: side,
        height: side,
    };
    assert!(r[0].holds(&b), "{:?} not in {:?}", b, r[0]);
    // sizes: 0.1 m at 2.3 m to 0.25 m at 1.7 m
    assert!((r[0].min_size - f * 0.1 / 2.3).abs() < 1e-9);
    assert!((r[0].max_size - f * 0.25 / 1.7).abs() < 1e-9);
    // a box twice as far to the side is not
    let far = Rect { x: b.x + 200, ..b };
    assert!(!r[0].holds(&far));
}

#[test]
fn a_laser_cluster_gives_a_column_above_it() {
    let p = FaceParams::default();
    let s = search(&p);
    let f = 320.0 / 31f64.to_radians().tan();
    // two legs 2.5 m ahead, straight on
    let legs = [[2.5, 0.09], [2.51, -0.09]];
    let r = s.regions(
        640,
        480,
        SearchContext {
            legs: &legs,
            bodies: &[],
        },
    );
    assert_eq!(r.len(), 2, "a region per leg: {r:?}");
    // a standing adult's face (1.7 m high) and a seated one's (1.2 m) at 2.5 m
    for h in [1.7, 1.2] {
        let side = (f * 0.18 / 2.5).round() as i32;
        let v = 240.0 - f * (h - 1.1) / 2.5;
        let b = Rect {
            x: 320 - side / 2,
            y: (v - side as f64 / 2.0) as i32,
            width: side,
            height: side,
        };
        assert!(r.iter().any(|r| r.holds(&b)), "{b:?} in none of {r:?}");
    }
    // not at the image's side edge
    let edge = Rect {
        x: 0,
        y: 200,
        width: 40,
        height: 40,
    };
    assert!(!r.iter().any(|r| r.holds(&edge)));
    // a cluster behind the camera gives none
    let behind = s.regions(
        640,
        480,
        SearchContext {
            legs: &[[-2.0, 0.0]],
            bodies: &[],
        },
    );
    assert!(behind.is_empty());
}

#[test]
fn full_scans_fall_on_the_first_image_of_each_interval_and_full_mode_scans_all() {
    let img = GrayImage::new(64, 48, vec![128; 64 * 48]).unwrap();
    let mut p = FaceParams::default();
    let mut s = search(&p);
    let full: Vec<bool> = [0, 80, 960, 1000, 1080, 2500, 2580]
        .iter()
        .map(|&t| s.search(&img, t * MS, SearchContext::default()).full)
        .collect();
    assert_eq!(full, vec![true, false, false, true, false, true, false]);
    p.search = SearchMode::Full;
    let mut s = search(&p);
    assert!((0..5).all(|i| s.search(&img, i * 80 * MS, SearchContext::default()).full));
}
