//! Neighbour grouping of raw detections, as OpenCV's `groupRectangles(rects,
//! groupThreshold, eps)`: rectangles are joined into classes by the transitive closure of a
//! similarity test, each class with more than `group_threshold` members becomes the
//! (truncated-to-nearest) average rectangle, and an average lying inside a bigger,
//! better-supported one is dropped.

use super::Rect;

/// A grouped detection: the average rectangle and how many raw windows it gathers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Grouped {
    pub rect: Rect,
    pub neighbors: usize,
}

/// OpenCV's `SimilarRects`: every edge of the two rectangles within
/// `eps * (min width + min height) / 2` of the other's.
pub fn similar(a: &Rect, b: &Rect, eps: f64) -> bool {
    let delta = eps * ((a.width.min(b.width) + a.height.min(b.height)) as f64) * 0.5;
    let close = |p: i32, q: i32| ((p - q).abs() as f64) <= delta;
    close(a.x, b.x)
        && close(a.y, b.y)
        && close(a.x + a.width, b.x + b.width)
        && close(a.y + a.height, b.y + b.height)
}

/// Class label of each rectangle (classes numbered by first appearance) and the number of
/// classes: the connected components of the similarity graph (OpenCV's `partition`).
pub fn partition(rects: &[Rect], eps: f64) -> (Vec<usize>, usize) {
    let n = rects.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for i in 0..n {
        for j in i + 1..n {
            if similar(&rects[i], &rects[j], eps) {
                let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                if ri != rj {
                    parent[ri.max(rj)] = ri.min(rj);
                }
            }
        }
    }
    let mut label_of_root = vec![usize::MAX; n];
    let mut labels = Vec::with_capacity(n);
    let mut count = 0;
    for i in 0..n {
        let r = find(&mut parent, i);
        if label_of_root[r] == usize::MAX {
            label_of_root[r] = count;
            count += 1;
        }
        labels.push(label_of_root[r]);
    }
    (labels, count)
}

/// OpenCV's `groupRectangles(rects, group_threshold, eps)` with the neighbour counts.
/// With `group_threshold <= 0` the rectangles come back unchanged, one neighbour each.
pub fn group_rectangles(rects: &[Rect], group_threshold: i32, eps: f64) -> Vec<Grouped> {
    if group_threshold <= 0 || rects.is_empty() {
        return rects
            .iter()
            .map(|&rect| Grouped { rect, neighbors: 1 })
            .collect();
    }
    let (labels, n) = partition(rects, eps);
    let mut acc = vec![[0i64; 4]; n];
    let mut counts = vec![0usize; n];
    for (r, &l) in rects.iter().zip(&labels) {
        acc[l][0] += r.x as i64;
        acc[l][1] += r.y as i64;
        acc[l][2] += r.width as i64;
        acc[l][3] += r.height as i64;
        counts[l] += 1;
    }
    // OpenCV averages in f32 (sum times 1/count) and rounds to nearest, ties to even.
    let avg: Vec<Rect> = acc
        .iter()
        .zip(&counts)
        .map(|(a, &c)| {
            let s = 1.0f32 / c as f32;
            let m = |v: i64| (v as i32 as f32 * s).round_ties_even() as i32;
            Rect {
                x: m(a[0]),
                y: m(a[1]),
                width: m(a[2]),
                height: m(a[3]),
            }
        })
        .collect();
    let thr = group_threshold as usize;
    let mut out = Vec::new();
    for i in 0..n {
        let (r1, n1) = (avg[i], counts[i]);
        if n1 <= thr {
            continue;
        }
        let inside_bigger = (0..n).any(|j| {
            let (r2, n2) = (avg[j], counts[j]);
            if j == i || n2 <= thr {
                return false;
            }
            let dx = (r2.width as f64 * eps).round_ties_even() as i32;
            let dy = (r2.height as f64 * eps).round_ties_even() as i32;
            r1.x >= r2.x - dx
                && r1.y >= r2.y - dy
                && r1.x + r1.width <= r2.x + r2.width + dx
                && r1.y + r1.height <= r2.y + r2.height + dy
                && (n2 > n1.max(3) || n1 < 3)
        });
        if !inside_bigger {
            out.push(Grouped {
                rect: r1,
                neighbors: n1,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(x: i32, y: i32, s: i32) -> Rect {
        Rect {
            x,
            y,
            width: s,
            height: s,
        }
    }

    #[test]
    fn similarity_is_opencv_delta() {
        // eps 0.2, sizes 40 and 44: delta = 0.2 * (40 + 40) / 2 = 8.
        assert!(similar(&r(0, 0, 40), &r(4, 4, 44), 0.2)); // right edges 40 vs 48: 8 <= 8
        assert!(!similar(&r(0, 0, 40), &r(5, 4, 44), 0.2)); // 49 - 40 = 9 > 8
    }

    #[test]
    fn chains_join_transitively() {
        // a~b and b~c but a !~ c: one class of three (partition is transitive).
        let rects = [r(0, 0, 50), r(9, 0, 50), r(18, 0, 50), r(300, 300, 30)];
        assert!(!similar(&rects[0], &rects[2], 0.2));
        let (labels, n) = partition(&rects, 0.2);
        assert_eq!((labels, n), (vec![0, 0, 0, 1], 2));
    }

    #[test]
    fn averages_thresholds_and_drops_inner_boxes() {
        let mut rects = vec![
            r(100, 100, 60),
            r(102, 101, 62),
            r(98, 99, 60),
            r(101, 100, 61),
        ];
        // Average x = 401/4 = 100.25 -> 100, y = 400/4 = 100, side = 243/4 = 60.75 -> 61.
        let g = group_rectangles(&rects, 3, 0.2);
        assert_eq!(
            g,
            vec![Grouped {
                rect: Rect {
                    x: 100,
                    y: 100,
                    width: 61,
                    height: 61
                },
                neighbors: 4
            }]
        );
        // Needs more than group_threshold members.
        assert!(group_rectangles(&rects, 4, 0.2).is_empty());
        // A small class of 4 inside the big one is dropped only if the big one has more
        // than max(3, 4) members: give the big one 5.
        rects.push(r(100, 100, 61));
        rects.extend([
            r(120, 120, 20),
            r(121, 120, 20),
            r(120, 121, 20),
            r(121, 121, 20),
        ]);
        let g = group_rectangles(&rects, 3, 0.2);
        assert_eq!(g.len(), 1);
        assert_eq!(g[0].neighbors, 5);
        // Ties of the f32 average go to even: x sum 2 + 3 = 5 over 2 = 2.5 -> 2.
        let g = group_rectangles(&[r(2, 0, 40), r(3, 0, 40)], 1, 0.2);
        assert_eq!(g[0].rect.x, 2);
        assert_eq!(group_rectangles(&[r(1, 1, 10)], 0, 0.2)[0].neighbors, 1);
    }
}
