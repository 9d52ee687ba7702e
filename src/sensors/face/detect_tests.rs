//! Tests of the multi-scale window scan on small hand-made cascades.

use super::super::cascade::{Stage, TreeNode, WeakTree, WeightedRect};
use super::*;

/// A one-stump cascade on a 4x4 window: feature = left half minus right half.
fn tiny(threshold: f32) -> Cascade {
    let f = HaarFeature {
        rects: [
            WeightedRect {
                x: 0,
                y: 0,
                width: 4,
                height: 4,
                weight: -1.0,
            },
            WeightedRect {
                x: 0,
                y: 0,
                width: 2,
                height: 4,
                weight: 2.0,
            },
            WeightedRect::default(),
        ],
    };
    let tree = WeakTree {
        nodes: vec![TreeNode {
            feature: 0,
            threshold,
            left: 0,
            right: -1,
        }],
        leaves: vec![-1.0, 1.0],
    };
    Cascade {
        window_width: 4,
        window_height: 4,
        stages: vec![Stage {
            threshold: 0.5,
            trees: vec![tree],
        }],
        features: vec![f],
    }
}

#[test]
fn window_normalisation_and_stump() {
    // Left half 200, right half 0: the inner 2x2 rectangle at (1, 1) has columns of
    // 200 and 0, so inner sum 400, squares 80000, area 4:
    // nf = sqrt(4 * 80000 - 400^2) = 400; 4/400 = 0.01 < 0.1, evaluated.
    let mut data = vec![0u8; 16];
    for y in 0..4 {
        data[y * 4] = 200;
        data[y * 4 + 1] = 200;
    }
    let img = GrayImage::new(4, 4, data).unwrap();
    let ii = Integral::new(&img, 5);
    // Feature: -1 * 1600 + 2 * 1600 = 1600, normalised 1600 / 400 = 4.
    let c = tiny(3.9);
    let prep = Prepared::new(&c, 5);
    assert_eq!(prep.run_at(&ii, 0), 1); // 4 >= 3.9 -> right leaf +1 >= 0.5
    let c = tiny(4.1);
    let prep = Prepared::new(&c, 5);
    assert_eq!(prep.run_at(&ii, 0), 0); // 4 < 4.1 -> left leaf -1: stage 0 rejects
                                        // A flat window is never evaluated.
    let flat = Integral::new(&GrayImage::new(4, 4, vec![90; 16]).unwrap(), 5);
    assert_eq!(prep.run_at(&flat, 0), -1);
    // Low contrast (std 5 <= 10): inner columns 100 and 110 -> sd 5.
    let mut d = vec![100u8; 16];
    for y in 0..4 {
        d[y * 4 + 2] = 110;
        d[y * 4 + 3] = 110;
    }
    let low = Integral::new(&GrayImage::new(4, 4, d).unwrap(), 5);
    assert_eq!(prep.run_at(&low, 0), -1);
}

/// 96x96 gray crop of the public-domain NASA astronaut portrait (scikit-image); the
/// boxes are what OpenCV 4.14's `detectMultiScale` returns on it.
#[test]
fn astronaut_crop_gives_opencv_boxes() {
    let png = image::load_from_memory(include_bytes!("testdata/astronaut_face_96.png")).unwrap();
    let img = super::super::extractor::gray_of_dynamic(&png);
    assert_eq!((img.width, img.height), (96, 96));
    let c = Cascade::frontal_face_default();
    let scan = |sf, mn, ms| ScanParams {
        scale_factor: sf,
        min_neighbors: mn,
        min_size: ms,
        max_size: None,
    };
    let boxes = |d: Vec<Detection>| {
        let mut v: Vec<(i32, i32, i32, i32)> = d
            .iter()
            .map(|d| (d.rect.x, d.rect.y, d.rect.width, d.rect.height))
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        boxes(detect_multi_scale(c, &img, &scan(1.1, 3, 24))),
        vec![(34, 21, 41, 41)]
    );
    assert_eq!(
        boxes(detect_multi_scale(c, &img, &scan(1.05, 2, 30))),
        vec![(33, 21, 41, 41)]
    );
    let raw = boxes(detect_multi_scale(c, &img, &scan(1.1, 0, 24)));
    assert_eq!(
        raw,
        vec![
            (28, 15, 51, 51),
            (28, 17, 51, 51),
            (31, 19, 47, 47),
            (32, 18, 43, 43),
            (32, 21, 43, 43),
            (32, 23, 39, 39),
            (35, 19, 39, 39),
            (35, 21, 43, 43),
            (35, 23, 35, 35),
            (35, 23, 39, 39),
            (35, 26, 39, 39),
            (39, 27, 29, 29),
            (41, 27, 29, 29),
        ]
    );
}

#[test]
fn levels_follow_opencv_rounding() {
    let c = Cascade::frontal_face_default();
    let p = ScanParams {
        scale_factor: 1.1,
        min_neighbors: 3,
        min_size: 30,
        max_size: None,
    };
    let lv = levels(c, 640, 480, &p);
    // 24 * 1.1^k: 24, 26, 29 are below 30; the first level is 1.331 (window 32).
    assert!((lv[0].scale - 1.331).abs() < 1e-6);
    assert_eq!((lv[0].width, lv[0].height, lv[0].step), (481, 361, 2));
    // The last window fits in 480 rows: 24 * 1.1^31 = 460.7 -> 461; 1.1^32 gives 507.
    let last = lv.last().unwrap();
    assert_eq!((24.0 * last.scale).round_ties_even(), 461.0);
    assert_eq!(last.step, 1);
    assert_eq!(lv.len(), 29);
    assert!(levels(c, 20, 480, &p).is_empty());
}
