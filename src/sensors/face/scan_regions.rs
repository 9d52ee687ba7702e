//! OpenCV-exact detection restricted to search regions: only the pyramid levels and window
//! positions that can make a face of a region are evaluated, and what is evaluated is what a
//! full-frame `detectMultiScale` evaluates there, so a region's boxes are the full frame's.
//!
//! Three things make a part of the scan equal to the whole:
//! - the pixels: each level is resampled only over the part scanned, with the whole level's
//!   coefficients ([`GrayImage::resize_crop`]), and window sums are differences of integral
//!   entries, the same over a part as over the whole;
//! - the visited windows: after a window fails stage 0 the full scan skips the next one, so
//!   which windows of a row are visited depends on what lies left of them. The true walk of a
//!   row passes through position `p` or `p + step`; both walks are followed from left of the
//!   region until they meet, from where on they are the true one (when they do not meet in
//!   time the row is walked from its start);
//! - the groups: a class of raw windows is complete when every window similar to one of its
//!   members (OpenCV's `SimilarRects`) lies in the scanned part; when one is not, the part is
//!   widened and scanned again (in the end, the whole frame).
//!
//! A class complete in the part is the full frame's class, so its box and neighbour count
//! are the full frame's. The one difference: the full frame drops a box lying inside a bigger,
//! better-supported one; when that bigger box lies outside every region, the region keeps it.

use super::detect::{detect_multi_scale, group_and_clip, Detection, Level, Plan, ScanParams};
use super::integral::Integral;
use super::lanes::Row;
use super::pyramid::{Crop, GrayImage};
use super::{Cascade, Rect};

/// Where a face is looked for: boxes lying in `area` (image pixels) with a side between
/// `min_size` and `max_size` pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    pub area: Rect,
    pub min_size: f64,
    pub max_size: f64,
}

impl Region {
    /// Whether a box lies in the region (area and size).
    pub fn holds(&self, r: &Rect) -> bool {
        let a = &self.area;
        let s = r.width as f64;
        r.x >= a.x
            && r.y >= a.y
            && r.x + r.width <= a.x + a.width
            && r.y + r.height <= a.y + a.height
            && s >= self.min_size
            && s <= self.max_size
    }
}

/// How far left of a region both walks of a row start, in window steps.
const SYNC_STEPS: usize = 24;
/// OpenCV's similarity tolerance (`detectMultiScale`'s `GROUP_EPS`): similar windows differ by
/// at most `eps` times the smaller side at each edge.
const EPS: f64 = super::detect::GROUP_EPS;
/// Scans of a widened part before falling back to the full frame.
const ATTEMPTS: u32 = 3;

/// Faces in `regions` of `img`, as [`detect_multi_scale`] finds them there (see the module
/// doc for the one difference), largest first. Boxes of the scanned part outside every region
/// are returned too: they are full-frame boxes as well.
pub fn detect_in_regions(
    cascade: &Cascade,
    img: &GrayImage,
    p: &ScanParams,
    regions: &[Region],
) -> Vec<Detection> {
    let Some(plan) = Plan::new(cascade, img.width, img.height, p) else {
        return Vec::new();
    };
    if regions.is_empty() {
        return Vec::new();
    }
    for attempt in 0..ATTEMPTS {
        let part = Part::new(&plan, regions, attempt);
        let raw = part.scan(&plan, img);
        if p.min_neighbors == 0 || part.complete(&plan, &raw) {
            return group_and_clip(&raw, img.width, img.height, p);
        }
    }
    detect_multi_scale(cascade, img, p)
}

/// Window positions of one level: `[x0, x1] x [y0, y1]`, inclusive, on the level's grid.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Span {
    x0: usize,
    x1: usize,
    y0: usize,
    y1: usize,
}

/// The scanned part of the pyramid: per level, the spans of window positions.
struct Part {
    spans: Vec<Vec<Span>>,
}

impl Part {
    /// Levels whose window is within a factor `1.5^(attempt + 1)` of a region's sizes, and
    /// positions whose box lies in the region's area widened by `(attempt + 1) / 2` window.
    fn new(plan: &Plan<'_>, regions: &[Region], attempt: u32) -> Self {
        let factor = 1.5f64.powi(attempt as i32 + 1);
        let margin = 0.5 * (attempt + 1) as f64;
        let spans = plan
            .levels
            .iter()
            .map(|l| {
                let w = plan.window_box(l, 0, 0).width as f64;
                regions
                    .iter()
                    .filter(|r| w >= r.min_size / factor && w <= r.max_size * factor)
                    .filter_map(|r| span_of(plan, l, &r.area, w, margin * w))
                    .collect()
            })
            .collect();
        Self { spans }
    }

    /// Raw windows of the part, level by level.
    fn scan(&self, plan: &Plan<'_>, img: &GrayImage) -> Vec<Rect> {
        let mut out = Vec::new();
        for (l, spans) in plan.levels.iter().zip(&self.spans) {
            if !spans.is_empty() {
                scan_level(plan, l, spans, img, &mut out);
            }
        }
        out
    }

    /// Whether every window similar to a raw window of `raw` lies in the part, so that each
    /// class of `raw` is a whole class of the full frame.
    fn complete(&self, plan: &Plan<'_>, raw: &[Rect]) -> bool {
        if raw.is_empty() {
            return true;
        }
        raw.iter().all(|m| self.covers_neighbours(plan, m))
    }

    fn covers_neighbours(&self, plan: &Plan<'_>, m: &Rect) -> bool {
        let wm = m.width as f64;
        // similar boxes: sides within 0.4 of the smaller, corners within 0.2 of it
        let d = EPS * wm + 1.0;
        plan.levels.iter().zip(&self.spans).all(|(l, spans)| {
            let w = plan.window_box(l, 0, 0).width as f64;
            if w < wm / (1.0 + 2.0 * EPS) - 1.0 || w > wm * (1.0 + 2.0 * EPS) + 1.0 {
                return true;
            }
            let area = Rect {
                x: (m.x as f64 - d).floor() as i32,
                y: (m.y as f64 - d).floor() as i32,
                width: (w + 2.0 * d).ceil() as i32,
                height: (w + 2.0 * d).ceil() as i32,
            };
            let Some(need) = span_of(plan, l, &area, w, 0.0) else {
                return true; // no visited window there at this level
            };
            spans
                .iter()
                .any(|s| s.x0 <= need.x0 && s.x1 >= need.x1 && s.y0 <= need.y0 && s.y1 >= need.y1)
        })
    }
}

/// Window positions of level `l` whose box (side `w` px) can lie in `area` widened by
/// `margin` px, clipped to the positions a full scan visits; `None` when there are none.
fn span_of(plan: &Plan<'_>, l: &Level, area: &Rect, w: f64, margin: f64) -> Option<Span> {
    let (x_end, y_end) = plan.extent(l);
    if x_end == 0 || y_end == 0 {
        return None;
    }
    let s = l.scale as f64;
    let lo = |a: i32| ((a as f64 - margin) / s).floor() - 1.0;
    let hi = |a: i32, len: i32| ((a as f64 + len as f64 + margin - w) / s).ceil() + 1.0;
    let (x0, x1) = (lo(area.x).max(0.0), hi(area.x, area.width));
    let (y0, y1) = (lo(area.y).max(0.0), hi(area.y, area.height));
    if x1 < x0 || y1 < y0 {
        return None;
    }
    let st = l.step;
    let grid = |v: f64| (v as usize) / st * st;
    let (x1, y1) = (
        grid(x1.min((x_end - 1) as f64)),
        grid(y1.min((y_end - 1) as f64)),
    );
    let (x0, y0) = (grid(x0), grid(y0));
    (x0 <= x1 && y0 <= y1).then_some(Span { x0, x1, y0, y1 })
}

/// Raw windows of `spans` of one level, walking each row as the full scan does.
fn scan_level(plan: &Plan<'_>, l: &Level, spans: &[Span], img: &GrayImage, out: &mut Vec<Rect>) {
    let st = l.step;
    let (ww, wh) = plan.window;
    let left = spans.iter().map(|s| s.x0).min().unwrap_or(0);
    let sync_x0 = left.saturating_sub(SYNC_STEPS * st) / st * st;
    let y0 = spans.iter().map(|s| s.y0).min().unwrap_or(0);
    let y1 = spans.iter().map(|s| s.y1).max().unwrap_or(0);
    let x1 = spans.iter().map(|s| s.x1).max().unwrap_or(0);
    let mut from = sync_x0;
    loop {
        let crop = Crop {
            x0: from,
            y0,
            x1: x1 + ww,
            y1: y1 + wh,
        };
        let small = img.resize_crop(l.width, l.height, crop);
        let ii = Integral::new(&small, plan.stride);
        // windows of a crop row on the level's grid
        let n = (small.width + 1).saturating_sub(ww).div_ceil(st);
        let mut cached = Row::new(&plan.prep, &ii, st);
        let mut found = Vec::new();
        let mut ok = true;
        for y in (y0..=y1).step_by(st) {
            let mut row: Vec<(usize, usize)> = spans
                .iter()
                .filter(|s| s.y0 <= y && y <= s.y1)
                .map(|s| (s.x0, s.x1))
                .collect();
            if row.is_empty() {
                continue;
            }
            row.sort_unstable();
            cached.start((y - y0) * plan.stride, n);
            let mut walk = Walk {
                row: &mut cached,
                from,
                step: st,
            };
            if !walk.row(&merge(row), &mut |x| found.push(plan.window_box(l, x, y))) {
                ok = false;
                break;
            }
        }
        if ok || from == 0 {
            out.extend(found);
            return;
        }
        from = 0; // a row whose walks did not meet: walk every row from its start
    }
}

/// Overlapping or touching intervals joined.
fn merge(sorted: Vec<(usize, usize)>) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::with_capacity(sorted.len());
    for (a, b) in sorted {
        match out.last_mut() {
            Some(last) if a <= last.1 + 1 => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}

/// One row of a level's crop, whose first column is level column `from`.
struct Walk<'r, 'p, 'c> {
    row: &'r mut Row<'p, 'c>,
    from: usize,
    step: usize,
}

impl Walk<'_, '_, '_> {
    /// The stage result at level column `x` and the next position of the full scan's walk.
    fn next(&mut self, x: usize) -> (i32, usize) {
        let r = self.row.at((x - self.from) / self.step);
        (r, x + if r == 0 { 2 * self.step } else { self.step })
    }

    /// Calls `hit` for each passing window of the full scan's walk inside `intervals`
    /// (sorted, disjoint, inclusive). `false` when the walk could not be known from the crop.
    fn row(&mut self, intervals: &[(usize, usize)], hit: &mut impl FnMut(usize)) -> bool {
        let st = self.step;
        let mut x = None::<usize>;
        for &(a, b) in intervals {
            let mut cur = match x {
                // close enough: keep walking
                Some(x) if x + SYNC_STEPS * st >= a => x,
                _ => match self.sync(a) {
                    Some(q) => q,
                    None => return false,
                },
            };
            while cur <= b {
                let (r, nx) = self.next(cur);
                if r > 0 && cur >= a {
                    hit(cur);
                }
                cur = nx;
            }
            x = Some(cur);
        }
        true
    }

    /// A position of the true walk at which it can be followed into `[a, ..]`: where the two
    /// candidate walks started left of `a` meet, every evaluation before `a` (so neither
    /// visits a position between `a` and the meeting). `None` when they do not meet before
    /// `a` and the crop does not reach the row's start.
    fn sync(&mut self, a: usize) -> Option<usize> {
        let st = self.step;
        let start = a.saturating_sub(SYNC_STEPS * st) / st * st;
        if start < self.from {
            return None;
        }
        if start == 0 {
            return Some(0); // the walk of every row starts at 0
        }
        let (mut c1, mut c2) = (start, start + st);
        while c1 != c2 {
            let lo = c1.min(c2);
            if lo >= a {
                return (self.from == 0).then_some(0);
            }
            let (_, nx) = self.next(lo);
            if c1 < c2 {
                c1 = nx;
            } else {
                c2 = nx;
            }
        }
        Some(c1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::face::extractor::gray_of_dynamic;

    /// The public-domain astronaut portrait crop pasted at `sides` px onto a textured
    /// `w` x `h` background.
    fn scene(w: u32, h: u32, faces: &[(u32, i64, i64)], seed: u32) -> GrayImage {
        let face = image::load_from_memory(include_bytes!("testdata/astronaut_face_96.png"))
            .unwrap()
            .to_rgb8();
        let mut canvas = image::RgbImage::from_fn(w, h, |x, y| {
            let v = (x.wrapping_mul(2654435761u32 ^ seed) ^ y.wrapping_mul(40503)) >> 7;
            let g = (96 + (v % 64) + (x / 8 + y / 5) % 40) as u8;
            image::Rgb([g, g.wrapping_add(9), g.wrapping_sub(7)])
        });
        for &(side, x, y) in faces {
            let f =
                image::imageops::resize(&face, side, side, image::imageops::FilterType::Triangle);
            image::imageops::overlay(&mut canvas, &f, x, y);
        }
        gray_of_dynamic(&image::DynamicImage::ImageRgb8(canvas))
    }

    fn scan(min_neighbors: u32) -> ScanParams {
        ScanParams {
            scale_factor: 1.1,
            min_neighbors,
            min_size: 0,
            max_size: None,
        }
    }

    /// Regions of many places and sizes, deterministic.
    fn regions(w: i32, h: i32, n: usize) -> Vec<Region> {
        let mut s = 12345u64;
        let mut next = |m: i32| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) % m.max(1) as u64) as i32
        };
        (0..n)
            .map(|_| {
                let side = 24 + next(120);
                let (rw, rh) = (side + next(200), side + next(150));
                Region {
                    area: Rect {
                        x: next(w) - 30,
                        y: next(h) - 30,
                        width: rw,
                        height: rh,
                    },
                    min_size: side as f64 * 0.6,
                    max_size: side as f64 * 1.4,
                }
            })
            .collect()
    }

    #[test]
    fn every_full_frame_box_in_a_region_is_found_with_the_same_coordinates() {
        let c = Cascade::frontal_face_default();
        let cases = [
            (
                320,
                240,
                vec![(96, 40, 30), (60, 200, 120), (40, 150, 20)],
                1,
            ),
            (320, 240, vec![(130, 120, 60), (30, 20, 170)], 2),
            (256, 200, vec![(72, 10, 100), (72, 160, 10)], 3),
        ];
        let (mut checked, mut raw_checked) = (0, 0);
        for (w, h, faces, seed) in cases {
            let img = scene(w, h, &faces, seed);
            // grouped boxes, and the raw windows (which test the row walks alone)
            for mn in [3, 0] {
                let full = detect_multi_scale(c, &img, &scan(mn));
                assert!(mn == 0 || !full.is_empty(), "no face found in scene {seed}");
                let rs = regions(w as i32, h as i32, 12);
                // each region alone, then all together
                let mut sets: Vec<Vec<Region>> = rs.iter().map(|r| vec![*r]).collect();
                sets.push(rs.clone());
                // regions around each full-frame face
                sets.push(
                    full.iter()
                        .map(|d| Region {
                            area: Rect {
                                x: d.rect.x - 10,
                                y: d.rect.y - 10,
                                width: d.rect.width + 20,
                                height: d.rect.height + 20,
                            },
                            min_size: d.rect.width as f64 / 1.3,
                            max_size: d.rect.width as f64 * 1.3,
                        })
                        .take(if mn == 0 { 40 } else { 10 })
                        .collect(),
                );
                for set in &sets {
                    let guided = detect_in_regions(c, &img, &scan(mn), set);
                    for d in &full {
                        if set.iter().any(|r| r.holds(&d.rect)) {
                            assert!(
                                guided
                                    .iter()
                                    .any(|g| g.rect == d.rect && g.neighbors == d.neighbors),
                                "scene {seed}, min_neighbors {mn}: {:?} missing from {set:?}",
                                d
                            );
                            if mn == 0 {
                                raw_checked += 1;
                            } else {
                                checked += 1;
                            }
                        }
                    }
                    // and nothing that the full frame does not have (grouped boxes may keep
                    // a box the full frame drops inside a bigger one outside the regions)
                    if mn == 0 {
                        for g in &guided {
                            assert!(
                                full.iter().any(|d| d.rect == g.rect),
                                "{g:?} not in full frame"
                            );
                        }
                    }
                }
            }
        }
        assert!(
            checked >= 5 && raw_checked >= 60,
            "{checked} boxes, {raw_checked} raw windows"
        );
    }

    #[test]
    fn no_regions_scan_nothing_and_regions_outside_the_image_find_nothing() {
        let c = Cascade::frontal_face_default();
        let img = scene(200, 160, &[(80, 60, 40)], 4);
        assert!(detect_in_regions(c, &img, &scan(3), &[]).is_empty());
        let away = Region {
            area: Rect {
                x: 500,
                y: 0,
                width: 100,
                height: 100,
            },
            min_size: 24.0,
            max_size: 100.0,
        };
        assert!(detect_in_regions(c, &img, &scan(3), &[away]).is_empty());
    }

    #[test]
    fn intervals_merge_when_they_touch() {
        assert_eq!(
            merge(vec![(0, 4), (5, 8), (10, 12), (11, 20)]),
            vec![(0, 8), (10, 20)]
        );
    }
}
