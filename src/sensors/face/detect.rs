//! Multi-scale Viola–Jones scanning with OpenCV's `CascadeClassifier::detectMultiScale`
//! semantics: the image (not the features) is scaled down by `scale_factor^k`, each level's
//! integral images are scanned with a 24x24 window (step 2 px below scale 2, else 1 px,
//! skipping one extra step after a stage-0 rejection), every window is normalised by the
//! standard deviation of its inner rectangle, the stages are evaluated in order with early
//! rejection, and the raw hits are grouped (`groupRectangles`, eps 0.2) and clipped to the
//! image.

use rayon::prelude::*;

use super::cascade::{Cascade, HaarFeature};
use super::group::{group_rectangles, Grouped};
use super::integral::Integral;
use super::lanes::Row;
use super::pyramid::GrayImage;
use super::Rect;

/// OpenCV's grouping tolerance in `detectMultiScale`.
pub const GROUP_EPS: f64 = 0.2;

/// Scan settings in OpenCV's terms (a square minimum and maximum object size).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanParams {
    /// Must be > 1.
    pub scale_factor: f64,
    /// OpenCV's `minNeighbors`; 0 returns the raw windows.
    pub min_neighbors: u32,
    /// Smallest box side, pixels (0: the cascade window).
    pub min_size: u32,
    /// Largest box side, pixels (`None`: the image).
    pub max_size: Option<u32>,
}

/// A detection: the box in image pixels and how many raw windows support it.
pub type Detection = Grouped;

/// One pyramid level: its scale, the size of the scaled image and the window step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Level {
    pub scale: f32,
    pub width: usize,
    pub height: usize,
    pub step: usize,
}

/// A feature's rectangle corners as offsets from the window's top-left table entry.
#[derive(Debug, Clone, Copy)]
pub(super) struct OptFeature {
    pub(super) ofs: [[u32; 4]; 3],
    pub(super) weight: [f32; 3],
}

impl OptFeature {
    fn new(f: &HaarFeature, stride: usize) -> Self {
        let mut ofs = [[0u32; 4]; 3];
        let mut weight = [0.0f32; 3];
        for (k, r) in f.rects.iter().enumerate() {
            let (x, y, w, h) = (
                r.x as usize,
                r.y as usize,
                r.width as usize,
                r.height as usize,
            );
            ofs[k] = [
                y * stride + x,
                y * stride + x + w,
                (y + h) * stride + x,
                (y + h) * stride + x + w,
            ]
            .map(|o| o as u32);
            weight[k] = r.weight;
        }
        Self { ofs, weight }
    }

    /// OpenCV's `HaarEvaluator::OptFeature::calc`: integer rectangle sums weighted in `f32`.
    /// `t` is the table from the window's top-left entry; it must hold every offset (checked
    /// once per window by the caller's slice of `reach` entries).
    #[inline(always)]
    pub(super) fn calc(&self, t: &[i32]) -> f32 {
        let s = |o: &[u32; 4]| {
            debug_assert!(o.iter().all(|&i| (i as usize) < t.len()));
            // SAFETY: every offset is below `Prepared::reach` (asserted when the cascade is
            // prepared) and `t` is a slice of exactly `reach` entries.
            let g = |i: u32| unsafe { *t.get_unchecked(i as usize) };
            g(o[0])
                .wrapping_sub(g(o[1]))
                .wrapping_sub(g(o[2]))
                .wrapping_add(g(o[3])) as f32
        };
        let mut v = self.weight[0] * s(&self.ofs[0]) + self.weight[1] * s(&self.ofs[1]);
        if self.weight[2] != 0.0 {
            v += self.weight[2] * s(&self.ofs[2]);
        }
        v
    }
}

/// A one-node tree with its feature inlined, so that a stage is one contiguous run of
/// memory (the shipped cascade is made of stumps only).
#[derive(Debug, Clone, Copy)]
pub(super) struct Stump {
    pub(super) feature: OptFeature,
    pub(super) threshold: f32,
    pub(super) left: f32,
    pub(super) right: f32,
}

/// The cascade flattened for one table stride.
pub(crate) struct Prepared<'a> {
    cascade: &'a Cascade,
    features: Vec<OptFeature>,
    /// When every tree is a stump: the stumps in stage order and each stage's end index and
    /// threshold.
    pub(super) stumps: Option<(Vec<Stump>, Vec<(usize, f64)>)>,
    /// Inner normalisation rectangle (1, 1, w-2, h-2) corners and its area.
    pub(super) norm_ofs: [usize; 4],
    pub(super) norm_area: f64,
    /// Largest table offset a window touches, for a cheap bounds test.
    pub(super) reach: usize,
    /// Whether rows are evaluated in SIMD lanes ([`super::lanes`]; AVX2 detected at run time).
    pub(super) lanes: bool,
}

impl<'a> Prepared<'a> {
    fn new(cascade: &'a Cascade, stride: usize) -> Self {
        let (w, h) = (
            cascade.window_width as usize,
            cascade.window_height as usize,
        );
        let features: Vec<OptFeature> = cascade
            .features
            .iter()
            .map(|f| OptFeature::new(f, stride))
            .collect();
        let all_stumps = cascade.stages.iter().all(|st| {
            st.trees
                .iter()
                .all(|t| t.nodes.len() == 1 && t.nodes[0].left <= 0 && t.nodes[0].right <= 0)
        });
        let stumps = all_stumps.then(|| {
            let (mut flat, mut ends) = (Vec::new(), Vec::new());
            for st in &cascade.stages {
                for t in &st.trees {
                    let n = &t.nodes[0];
                    flat.push(Stump {
                        feature: features[n.feature],
                        threshold: n.threshold,
                        left: t.leaves[(-n.left) as usize],
                        right: t.leaves[(-n.right) as usize],
                    });
                }
                ends.push((flat.len(), st.threshold as f64));
            }
            (flat, ends)
        });
        let norm_ofs = [
            stride + 1,
            stride + w - 1,
            (h - 1) * stride + 1,
            (h - 1) * stride + w - 1,
        ];
        let reach = h * stride + w + 1;
        // The unchecked reads of `OptFeature::calc` rely on this; the cascade loader keeps
        // every rectangle inside the window, so it always holds.
        assert!(
            features
                .iter()
                .flat_map(|f| f.ofs.iter().flatten())
                .all(|&o| (o as usize) < reach),
            "a cascade rectangle leaves the {w}x{h} window"
        );
        Self {
            cascade,
            features,
            stumps,
            norm_ofs,
            norm_area: ((w - 2) * (h - 2)) as f64,
            reach,
            lanes: super::lanes::available(),
        }
    }

    /// OpenCV's `runAt`: 1 when the window passes every stage, `-k` when stage `k > 0`
    /// rejects it, 0 when stage 0 does, -1 when its contrast is too low to evaluate.
    #[inline]
    pub(crate) fn run_at(&self, ii: &Integral, base: usize) -> i32 {
        let sum = &ii.sum[base..base + self.reach];
        let sq = &ii.sqsum[base..base + self.reach];
        match self.inv_norm(sum, sq) {
            Some(inv) => self.run_from(sum, inv, 0),
            None => -1,
        }
    }

    /// The window's normalisation factor (one over `area` times its inner rectangle's
    /// standard deviation), `None` when its standard deviation is at most 10 grey levels.
    /// `sum` and `sq` are the tables from the window's top-left entry, `reach` entries.
    #[inline(always)]
    pub(super) fn inv_norm(&self, sum: &[i32], sq: &[i32]) -> Option<f32> {
        let o = &self.norm_ofs;
        let valsum = sum[o[0]] - sum[o[1]] - sum[o[2]] + sum[o[3]];
        let valsq = sq[o[0]]
            .wrapping_sub(sq[o[1]])
            .wrapping_sub(sq[o[2]])
            .wrapping_add(sq[o[3]]) as u32;
        let nf = self.norm_area * valsq as f64 - valsum as f64 * valsum as f64;
        if nf <= 0.0 {
            return None;
        }
        let inv = (1.0 / nf.sqrt()) as f32;
        // Windows whose standard deviation is at most 10 grey levels are not evaluated.
        if self.norm_area * inv as f64 >= 0.1 {
            return None;
        }
        Some(inv)
    }

    /// The stages from `first` on of a window normalised by `inv`, with [`Self::run_at`]'s
    /// result codes. `sum` is the table from the window's top-left entry, `reach` entries.
    #[inline]
    pub(super) fn run_from(&self, sum: &[i32], inv: f32, first: usize) -> i32 {
        assert!(sum.len() >= self.reach);
        if let Some((stumps, ends)) = &self.stumps {
            // OpenCV's `predictOrderedStump`: the same arithmetic as the tree walk below
            // (the f32 value compared with the f32 threshold is the f64 comparison).
            let mut start = if first == 0 { 0 } else { ends[first - 1].0 };
            for (k, &(end, threshold)) in ends.iter().enumerate().skip(first) {
                let mut acc = 0.0f64;
                for st in &stumps[start..end] {
                    let v = st.feature.calc(sum) * inv;
                    acc += if v < st.threshold { st.left } else { st.right } as f64;
                }
                if acc < threshold {
                    return -(k as i32);
                }
                start = end;
            }
            return 1;
        }
        for (k, stage) in self.cascade.stages.iter().enumerate().skip(first) {
            let mut acc = 0.0f64;
            for tree in &stage.trees {
                let mut idx = 0i32;
                loop {
                    let node = &tree.nodes[idx as usize];
                    let v = (self.features[node.feature].calc(sum) * inv) as f64;
                    idx = if v < node.threshold as f64 {
                        node.left
                    } else {
                        node.right
                    };
                    if idx <= 0 {
                        break;
                    }
                }
                acc += tree.leaves[(-idx) as usize] as f64;
            }
            if acc < stage.threshold as f64 {
                return -(k as i32);
            }
        }
        1
    }
}

/// The pyramid levels OpenCV scans for an image of `width` x `height`.
pub(crate) fn levels(cascade: &Cascade, width: usize, height: usize, p: &ScanParams) -> Vec<Level> {
    let (ww, wh) = (cascade.window_width, cascade.window_height);
    let (iw, ih) = (width as i32, height as i32);
    if iw < ww || ih < wh || !(p.scale_factor > 1.0) {
        return Vec::new();
    }
    let max = p.max_size.map_or((iw, ih), |m| (m as i32, m as i32));
    let max = if max.0 == 0 || max.1 == 0 {
        (iw, ih)
    } else {
        max
    };
    let mut all = Vec::new();
    let mut factor = 1.0f64;
    loop {
        let (w, h) = (
            (ww as f64 * factor).round_ties_even() as i32,
            (wh as f64 * factor).round_ties_even() as i32,
        );
        if w > iw || h > ih {
            break;
        }
        all.push(factor as f32);
        factor *= p.scale_factor;
    }
    let mut out = Vec::new();
    for s in all {
        let (w, h) = (
            (ww as f32 * s).round_ties_even() as i32,
            (wh as f32 * s).round_ties_even() as i32,
        );
        if w > max.0 || h > max.1 {
            break;
        }
        if w < p.min_size as i32 || h < p.min_size as i32 {
            continue;
        }
        out.push(Level {
            scale: s,
            width: (width as f32 / s).round_ties_even() as usize,
            height: (height as f32 / s).round_ties_even() as usize,
            step: if s >= 2.0 { 1 } else { 2 },
        });
    }
    out
}

/// What a scan of one image needs: the levels, the cascade prepared for the tables' stride,
/// and OpenCV's row stripes.
pub(crate) struct Plan<'a> {
    pub prep: Prepared<'a>,
    pub levels: Vec<Level>,
    /// Row stride of every level's tables (one for all levels, as OpenCV's shared buffer,
    /// so that offsets are computed once).
    pub stride: usize,
    nstripes: usize,
    pub window: (usize, usize),
}

impl<'a> Plan<'a> {
    /// `None` when no level fits the image.
    pub fn new(cascade: &'a Cascade, width: usize, height: usize, p: &ScanParams) -> Option<Self> {
        let levels = levels(cascade, width, height, p);
        let first = *levels.first()?;
        let window = (
            cascade.window_width as usize,
            cascade.window_height as usize,
        );
        let stride = first.width + 1;
        // OpenCV scans rows in stripes sized from the first level; rows past the last full
        // stripe are never visited.
        let nstripes = ((first.width + 1).saturating_sub(window.0) as f64 / 32.0)
            .ceil()
            .max(1.0) as usize;
        Some(Self {
            prep: Prepared::new(cascade, stride),
            levels,
            stride,
            nstripes,
            window,
        })
    }

    /// Window positions a full scan of level `l` visits: `x < x_end` and rows `y < y_end`
    /// on the level's step.
    pub fn extent(&self, l: &Level) -> (usize, usize) {
        let (ww, wh) = self.window;
        let szw_w = (l.width + 1).saturating_sub(ww);
        let szw_h = (l.height + 1).saturating_sub(wh);
        let stripe = (szw_h / l.step).div_ceil(self.nstripes).max(1) * l.step;
        (szw_w, szw_h.min(stripe * self.nstripes))
    }

    /// The box in image pixels of the window at level position (x, y).
    pub fn window_box(&self, l: &Level, x: usize, y: usize) -> Rect {
        Rect {
            x: (x as f32 * l.scale).round_ties_even() as i32,
            y: (y as f32 * l.scale).round_ties_even() as i32,
            width: (self.window.0 as f32 * l.scale).round_ties_even() as i32,
            height: (self.window.1 as f32 * l.scale).round_ties_even() as i32,
        }
    }
}

/// Raw windows (before grouping) of every level, in level then row order.
pub fn raw_windows(cascade: &Cascade, img: &GrayImage, p: &ScanParams) -> Vec<Rect> {
    raw_windows_lanes(cascade, img, p, true)
}

/// [`raw_windows`], with the rows evaluated in SIMD lanes when `lanes` and the machine has
/// them, else window by window (the two give the same windows).
pub(crate) fn raw_windows_lanes(
    cascade: &Cascade,
    img: &GrayImage,
    p: &ScanParams,
    lanes: bool,
) -> Vec<Rect> {
    let Some(mut plan) = Plan::new(cascade, img.width, img.height, p) else {
        return Vec::new();
    };
    plan.prep.lanes &= lanes;
    let plan = plan;
    let per_level: Vec<Vec<Rect>> = plan
        .levels
        .par_iter()
        .map(|l| {
            let small = img.resize_linear_exact(l.width, l.height);
            let ii = Integral::new(&small, plan.stride);
            let (x_end, y_end) = plan.extent(l);
            let mut found = Vec::new();
            let mut row = Row::new(&plan.prep, &ii, l.step);
            for y in (0..y_end).step_by(l.step) {
                row.start(y * plan.stride, x_end.div_ceil(l.step));
                let mut i = 0;
                while i * l.step < x_end {
                    let r = row.at(i);
                    if r > 0 {
                        found.push(plan.window_box(l, i * l.step, y));
                    }
                    // a stage-0 rejection skips the next window
                    i += if r == 0 { 2 } else { 1 };
                }
            }
            found
        })
        .collect();
    per_level.into_iter().flatten().collect()
}

/// Grouped boxes clipped to a `width` x `height` image, largest first (then top to bottom,
/// left to right), as `detectMultiScale` returns them.
pub(crate) fn group_and_clip(
    raw: &[Rect],
    width: usize,
    height: usize,
    p: &ScanParams,
) -> Vec<Detection> {
    let bounds = Rect {
        x: 0,
        y: 0,
        width: width as i32,
        height: height as i32,
    };
    let mut out: Vec<Detection> = group_rectangles(raw, p.min_neighbors as i32, GROUP_EPS)
        .into_iter()
        .filter_map(|g| {
            g.rect.intersect(&bounds).map(|rect| Grouped {
                rect,
                neighbors: g.neighbors,
            })
        })
        .collect();
    out.sort_by_key(|d| {
        (
            -(d.rect.width as i64 * d.rect.height as i64),
            d.rect.y,
            d.rect.x,
        )
    });
    out
}

/// OpenCV's `detectMultiScale`: grouped, clipped detections, largest first (then top to
/// bottom, left to right).
pub fn detect_multi_scale(cascade: &Cascade, img: &GrayImage, p: &ScanParams) -> Vec<Detection> {
    let raw = raw_windows(cascade, img, p);
    group_and_clip(&raw, img.width, img.height, p)
}

#[cfg(test)]
#[path = "detect_tests.rs"]
mod tests;
