//! The first stages of the cascade evaluated for eight windows of a row at once, in AVX2
//! lanes (detected at run time; the plain scalar evaluation otherwise), ahead of the scan's
//! walk along the row; only the windows that pass them walk the remaining stages, one by one.
//!
//! Every lane computes what the scalar [`Prepared::run_at`] computes for its window, with the
//! same operations in the same order at the same precision: integer rectangle sums (wrapping
//! `i32`), the normalisation in `f64` (`area * sqsum - sum^2`, its square root, one over it,
//! rounded to `f32`), each feature as `w0 * r0 + w1 * r1 (+ w2 * r2)` in `f32` (no fused
//! multiply-add), times the normalisation in `f32`, compared with the stump's `f32` threshold,
//! and the chosen leaves summed in `f64` in the cascade's order. IEEE 754 gives each of these
//! operations one result, so every lane's stage decisions are the scalar ones, bit for bit.
//!
//! The walk of a row skips the window after a stage-0 rejection, so which windows it visits
//! is known only as it goes; the lanes evaluate every window of the row's grid in blocks of
//! eight, when the walk first reaches a block, and the walk reads the results.

use super::detect::Prepared;
use super::integral::Integral;

/// Windows evaluated together.
pub(crate) const LANES: usize = 8;

/// Stages evaluated in the lanes before the survivors go on one by one: all of the shipped
/// cascade's 25 (on `benches/faces.rs`, 1 thread, frames per CPU-second: 2 stages 24.5,
/// 4 stages 30.2, 8 stages 36.2, all 37.7; the scalar walk gave 19.5).
const LANE_STAGES: usize = 25;

/// What the lanes found for one window: `code` is [`Prepared::run_at`]'s result when the
/// window is rejected (by its contrast or by one of the lanes' stages), 1 when it passed
/// them; `inv` its normalisation factor.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Early {
    pub code: i32,
    pub inv: f32,
}

/// Whether this machine evaluates windows in lanes (AVX2).
pub(crate) fn available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

impl Prepared<'_> {
    /// Stages evaluated in lanes (0 when the cascade is not made of stumps).
    fn lane_stages(&self) -> usize {
        self.stumps
            .as_ref()
            .map_or(0, |(_, ends)| ends.len().min(LANE_STAGES))
    }

    /// The windows at `base + i * step`, `i < LANES`, as far as the lanes' stages, into
    /// `out`; `None` (and nothing written) when the lanes cannot be used here (no AVX2, a
    /// cascade of deeper trees, a step other than 1 or 2, or a block that would read past
    /// the tables).
    pub(crate) fn early_block(
        &self,
        ii: &Integral,
        base: usize,
        step: usize,
        out: &mut [Early; LANES],
    ) -> Option<()> {
        let k = self.lane_stages();
        if k == 0 || !(step == 1 || step == 2) || !self.lanes {
            return None;
        }
        // Loads read up to `LANES * step` entries from each offset (below `reach`).
        if base + LANES * step + self.reach > ii.sum.len().min(ii.sqsum.len()) {
            return None;
        }
        #[cfg(target_arch = "x86_64")]
        {
            let (stumps, ends) = self.stumps.as_ref()?;
            let sum = ii.sum[base..].as_ptr();
            let sq = ii.sqsum[base..].as_ptr();
            // SAFETY: AVX2 was detected when `lanes` was set; every read is at an offset
            // below `reach` plus `LANES * step` from `base`, inside both tables (checked
            // above).
            unsafe {
                if step == 1 {
                    avx2::early8::<false>(self, stumps, &ends[..k], sum, sq, out);
                } else {
                    avx2::early8::<true>(self, stumps, &ends[..k], sum, sq, out);
                }
            }
            Some(())
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = (ii, base, out);
            None
        }
    }

    /// The scalar evaluation of the lanes' stages for one window (what a lane computes).
    pub(crate) fn early_at(&self, ii: &Integral, base: usize) -> Early {
        let sum = &ii.sum[base..base + self.reach];
        let sq = &ii.sqsum[base..base + self.reach];
        let Some(inv) = self.inv_norm(sum, sq) else {
            return Early { code: -1, inv: 0.0 };
        };
        let k = self.lane_stages();
        let code = match &self.stumps {
            Some((stumps, ends)) if k > 0 => {
                let mut code = 1;
                let mut start = 0;
                for (s, &(end, threshold)) in ends[..k].iter().enumerate() {
                    let mut acc = 0.0f64;
                    for st in &stumps[start..end] {
                        let v = st.feature.calc(sum) * inv;
                        acc += if v < st.threshold { st.left } else { st.right } as f64;
                    }
                    if acc < threshold {
                        code = -(s as i32);
                        break;
                    }
                    start = end;
                }
                code
            }
            _ => self.run_from(sum, inv, 0),
        };
        Early { code, inv }
    }

    /// [`Self::run_at`] of the window at `base` from what the lanes found for it.
    #[inline]
    pub(crate) fn finish(&self, ii: &Integral, base: usize, e: Early) -> i32 {
        let k = self.lane_stages();
        if e.code <= 0 || k == 0 {
            return e.code;
        }
        self.run_from(&ii.sum[base..base + self.reach], e.inv, k)
    }
}

/// The windows of one row of a level's tables, evaluated block by block on first use.
pub(crate) struct Row<'p, 'c> {
    prep: &'p Prepared<'c>,
    ii: &'p Integral,
    step: usize,
    /// Table index of the row's first window.
    base: usize,
    /// Windows of the row on its grid (positions `0, step, ..`).
    n: usize,
    /// Whether the lanes are used (else each window is evaluated as the walk reaches it).
    lanes: bool,
    early: Vec<Early>,
    filled: Vec<bool>,
}

impl<'p, 'c> Row<'p, 'c> {
    /// A row reader for tables `ii` whose windows are `step` apart; see [`Self::start`].
    pub fn new(prep: &'p Prepared<'c>, ii: &'p Integral, step: usize) -> Self {
        Self {
            prep,
            ii,
            step,
            base: 0,
            n: 0,
            lanes: prep.lanes && prep.lane_stages() > 0 && (step == 1 || step == 2),
            early: Vec::new(),
            filled: Vec::new(),
        }
    }

    /// Starts a row: its first window at table index `base`, `n` windows.
    pub fn start(&mut self, base: usize, n: usize) {
        self.base = base;
        self.n = n;
        let blocks = n.div_ceil(LANES);
        self.early.clear();
        self.early.resize(blocks * LANES, Early::default());
        self.filled.clear();
        self.filled.resize(blocks, false);
    }

    /// [`Prepared::run_at`] of window `i` of the row.
    #[inline]
    pub fn at(&mut self, i: usize) -> i32 {
        let (b, at) = (i / LANES, self.base + i * self.step);
        if !self.lanes || i >= self.n {
            return self.prep.run_at(self.ii, at);
        }
        if !self.filled[b] {
            self.fill(b);
        }
        self.prep.finish(self.ii, at, self.early[i])
    }

    fn fill(&mut self, b: usize) {
        self.filled[b] = true;
        let first = b * LANES;
        let block: &mut [Early; LANES] = (&mut self.early[first..first + LANES])
            .try_into()
            .expect("blocks are LANES long");
        let base = self.base + first * self.step;
        if first + LANES <= self.n
            && self
                .prep
                .early_block(self.ii, base, self.step, block)
                .is_some()
        {
            return;
        }
        for (j, e) in block.iter_mut().enumerate().take(self.n - first) {
            *e = self.prep.early_at(self.ii, base + j * self.step);
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use std::arch::x86_64::*;

    use super::super::detect::{Prepared, Stump};
    use super::{Early, LANES};

    /// Entries `p[0], p[s], .., p[7 s]` for `s` 1 or 2 (`S2`).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn load<const S2: bool>(p: *const i32) -> __m256i {
        if !S2 {
            _mm256_loadu_si256(p as *const __m256i)
        } else {
            let lo = _mm256_castsi256_ps(_mm256_loadu_si256(p as *const __m256i));
            let hi = _mm256_castsi256_ps(_mm256_loadu_si256(p.add(8) as *const __m256i));
            // per 128-bit half: lo0 lo2 hi0 hi2 | lo4 lo6 hi4 hi6; then the 64-bit quarters
            // reordered to lo0 lo2 lo4 lo6 hi0 hi2 hi4 hi6
            let even = _mm256_shuffle_ps::<0b10_00_10_00>(lo, hi);
            _mm256_permute4x64_epi64::<0b11_01_10_00>(_mm256_castps_si256(even))
        }
    }

    /// Wrapping rectangle sums `t[o0] - t[o1] - t[o2] + t[o3]` of the eight windows.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn rect<const S2: bool>(t: *const i32, o: [usize; 4]) -> __m256i {
        let a = load::<S2>(t.add(o[0]));
        let b = load::<S2>(t.add(o[1]));
        let c = load::<S2>(t.add(o[2]));
        let d = load::<S2>(t.add(o[3]));
        _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(a, b), c), d)
    }

    /// Four `u32` lanes (as `i32` bits) to `f64`, exactly.
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn u32_to_f64(x: __m128i) -> __m256d {
        let d = _mm256_cvtepi32_pd(x);
        let neg = _mm256_cmp_pd::<_CMP_LT_OQ>(d, _mm256_setzero_pd());
        _mm256_add_pd(d, _mm256_and_pd(neg, _mm256_set1_pd(4_294_967_296.0)))
    }

    /// Four windows' normalisation from their inner sums `s` and sums of squares `q`:
    /// `nf = area * q - s * s`, `inv = (1 / sqrt(nf)) as f32`, and the mask of those
    /// evaluated (`nf > 0` and `area * inv < 0.1`).
    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn norm_half(area: __m256d, s: __m128i, q: __m128i) -> (__m128, u32) {
        let s = _mm256_cvtepi32_pd(s);
        let nf = _mm256_sub_pd(_mm256_mul_pd(area, u32_to_f64(q)), _mm256_mul_pd(s, s));
        let inv = _mm256_cvtpd_ps(_mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(nf)));
        let low = _mm256_cmp_pd::<_CMP_GE_OQ>(
            _mm256_mul_pd(area, _mm256_cvtps_pd(inv)),
            _mm256_set1_pd(0.1),
        );
        let ok = _mm256_andnot_pd(low, _mm256_cmp_pd::<_CMP_GT_OQ>(nf, _mm256_setzero_pd()));
        (inv, _mm256_movemask_pd(ok) as u32)
    }

    /// The eight windows from `sum` and `sq` (table entries of the first window), `step` 1
    /// or 2 (`S2`), through the stages ending at `ends`.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn early8<const S2: bool>(
        prep: &Prepared<'_>,
        stumps: &[Stump],
        ends: &[(usize, f64)],
        sum: *const i32,
        sq: *const i32,
        out: &mut [Early; LANES],
    ) {
        let o = prep.norm_ofs;
        let vs = rect::<S2>(sum, o);
        let vq = rect::<S2>(sq, o);
        let area = _mm256_set1_pd(prep.norm_area);
        let zero = _mm256_setzero_pd();
        // nf = area * valsq - valsum * valsum; inv = (1 / sqrt(nf)) as f32; evaluated when
        // nf > 0 and area * inv < 0.1
        let (inv_lo, ok_lo) =
            norm_half(area, _mm256_castsi256_si128(vs), _mm256_castsi256_si128(vq));
        let (inv_hi, ok_hi) = norm_half(
            area,
            _mm256_extracti128_si256::<1>(vs),
            _mm256_extracti128_si256::<1>(vq),
        );
        let inv = _mm256_set_m128(inv_hi, inv_lo);
        let mut invs = [0.0f32; LANES];
        _mm256_storeu_ps(invs.as_mut_ptr(), inv);
        let mut alive = ok_lo | ok_hi << 4;
        let mut code = [-1i32; LANES];
        let mut start = 0;
        for (s, &(end, threshold)) in ends.iter().enumerate() {
            if alive == 0 {
                break;
            }
            let (mut acc_lo, mut acc_hi) = (zero, zero);
            for st in &stumps[start..end] {
                let f = &st.feature;
                let r0 = _mm256_cvtepi32_ps(rect::<S2>(sum, f.ofs[0].map(|x| x as usize)));
                let r1 = _mm256_cvtepi32_ps(rect::<S2>(sum, f.ofs[1].map(|x| x as usize)));
                let mut v = _mm256_add_ps(
                    _mm256_mul_ps(_mm256_set1_ps(f.weight[0]), r0),
                    _mm256_mul_ps(_mm256_set1_ps(f.weight[1]), r1),
                );
                if f.weight[2] != 0.0 {
                    let r2 = _mm256_cvtepi32_ps(rect::<S2>(sum, f.ofs[2].map(|x| x as usize)));
                    v = _mm256_add_ps(v, _mm256_mul_ps(_mm256_set1_ps(f.weight[2]), r2));
                }
                let v = _mm256_mul_ps(v, inv);
                let lt = _mm256_cmp_ps::<_CMP_LT_OQ>(v, _mm256_set1_ps(st.threshold));
                let leaf = _mm256_blendv_ps(_mm256_set1_ps(st.right), _mm256_set1_ps(st.left), lt);
                acc_lo = _mm256_add_pd(acc_lo, _mm256_cvtps_pd(_mm256_castps256_ps128(leaf)));
                acc_hi = _mm256_add_pd(acc_hi, _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(leaf)));
            }
            let t = _mm256_set1_pd(threshold);
            // passes when !(acc < threshold), as the scalar test
            let pass = (!(_mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(acc_lo, t)) as u32) & 0xf)
                | (!(_mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(acc_hi, t)) as u32) & 0xf) << 4;
            let rejected = alive & !pass;
            for (j, c) in code.iter_mut().enumerate() {
                if rejected >> j & 1 == 1 {
                    *c = -(s as i32);
                }
            }
            alive &= pass;
            start = end;
        }
        for (j, (e, c)) in out.iter_mut().zip(code).enumerate() {
            let ok = (ok_lo | ok_hi << 4) >> j & 1 == 1;
            *e = Early {
                code: if alive >> j & 1 == 1 { 1 } else { c },
                inv: if ok { invs[j] } else { 0.0 },
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::detect::{raw_windows_lanes, Plan, ScanParams};
    use super::super::extractor::gray_of_dynamic;
    use super::super::pyramid::GrayImage;
    use super::super::Cascade;
    use super::*;

    fn astronaut() -> GrayImage {
        let png =
            image::load_from_memory(include_bytes!("testdata/astronaut_face_96.png")).unwrap();
        gray_of_dynamic(&png)
    }

    /// xorshift32 noise, `lo..lo + span` grey levels.
    fn noise(w: usize, h: usize, seed: u32, lo: u8, span: u32) -> GrayImage {
        let mut s = seed.max(1);
        let data = (0..w * h)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                lo.saturating_add((s % span) as u8)
            })
            .collect();
        GrayImage::new(w, h, data).unwrap()
    }

    /// The astronaut pasted, at twice its size, onto noise (a face among many windows).
    fn scene() -> GrayImage {
        let face = astronaut().resize_linear_exact(192, 192);
        let mut img = noise(320, 240, 7, 40, 120);
        for y in 0..192 {
            for x in 0..192 {
                img.data[(y + 24) * 320 + x + 100] = face.at(x, y);
            }
        }
        img
    }

    fn images() -> Vec<GrayImage> {
        vec![
            astronaut(),
            scene(),
            // full-range noise, noise whose contrast is about OpenCV's limit of 10 grey
            // levels (standard deviation of a uniform span of 35 is 10.1), saturated noise
            noise(157, 93, 1, 0, 256),
            noise(131, 77, 2, 100, 35),
            noise(64, 203, 3, 200, 100),
        ]
    }

    /// Every window of every level and row, in blocks of eight: the lanes' results are the
    /// scalar ones (codes and normalisation factors bit for bit), and so is the walk's result.
    #[test]
    fn lanes_give_the_scalar_result_of_every_window() {
        let c = Cascade::frontal_face_default();
        let p = ScanParams {
            scale_factor: 1.1,
            min_neighbors: 0,
            min_size: 0,
            max_size: None,
        };
        let (mut blocks, mut codes) = (0usize, std::collections::BTreeMap::new());
        for img in images() {
            let plan = Plan::new(c, img.width, img.height, &p).unwrap();
            for l in &plan.levels {
                let small = img.resize_linear_exact(l.width, l.height);
                let ii = Integral::new(&small, plan.stride);
                let (x_end, y_end) = plan.extent(l);
                let mut row = Row::new(&plan.prep, &ii, l.step);
                for y in (0..y_end).step_by(l.step) {
                    let n = x_end.div_ceil(l.step);
                    row.start(y * plan.stride, n);
                    for i in 0..n {
                        let at = y * plan.stride + i * l.step;
                        let want = plan.prep.run_at(&ii, at);
                        assert_eq!(row.at(i), want, "level {l:?} row {y} window {i}");
                        *codes.entry(want).or_insert(0usize) += 1;
                    }
                    for b in 0..n / LANES {
                        let at = y * plan.stride + b * LANES * l.step;
                        let mut lanes = [Early::default(); LANES];
                        if plan.prep.early_block(&ii, at, l.step, &mut lanes).is_none() {
                            continue;
                        }
                        blocks += 1;
                        for (j, e) in lanes.iter().enumerate() {
                            let want = plan.prep.early_at(&ii, at + j * l.step);
                            assert_eq!(e.code, want.code, "level {l:?} row {y} window {b}.{j}");
                            assert_eq!(e.inv.to_bits(), want.inv.to_bits());
                        }
                    }
                }
            }
        }
        // the windows cover every outcome: low contrast or stage 1 (-1), stage 0 and later
        // rejections, faces
        for code in [-1, 0, -2, -5, 1] {
            assert!(codes.get(&code).copied().unwrap_or(0) > 0, "{codes:?}");
        }
        if available() {
            assert!(blocks > 10_000, "{blocks} blocks in lanes");
        } else {
            eprintln!("no AVX2 here: only the scalar path was compared");
        }
    }

    /// Whole scans with and without the lanes give the same raw windows, on the photo, the
    /// scene and noise, at the step-1 and step-2 scales.
    #[test]
    fn scans_with_and_without_lanes_give_the_same_windows() {
        let c = Cascade::frontal_face_default();
        let mut faces = 0;
        for img in images() {
            for (sf, ms) in [(1.1, 0), (1.05, 24), (1.3, 40)] {
                let p = ScanParams {
                    scale_factor: sf,
                    min_neighbors: 0,
                    min_size: ms,
                    max_size: None,
                };
                let fast = raw_windows_lanes(c, &img, &p, true);
                assert_eq!(fast, raw_windows_lanes(c, &img, &p, false), "{sf} {ms}");
                faces += fast.len();
            }
        }
        assert!(faces > 50, "{faces} raw windows");
    }
}
