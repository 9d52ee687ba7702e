//! The two scans of second-order working-set selection over the active set, written
//! branch-free in four lanes (compare and select, no jumps on the data), compiled for AVX2
//! when the CPU has it (detected at run time), where the four lanes are one register.
//! They pick the same pair as the plain loops, ties included: the last index of the maximal
//! violation for `i`, the last index of the minimal objective for `j`.

/// Lanes per scan; indices keep their lane, so "last index" survives the reduction.
const W: usize = 4;

/// Status codes of the solver (`smo.rs`).
pub const LOWER: u8 = 0;
pub const UPPER: u8 = 1;

/// `i`: the last `t` maximising `-y_t g_t` over the indices that may move up
/// (`y = +1` not at the upper bound, `y = -1` not at the lower bound); `None` when no index
/// may. Returns `(t, -y_t g_t)`.
pub fn select_i(y: &[i8], g: &[f64], status: &[u8]) -> Option<(usize, f64)> {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports the features the function is compiled for.
            return unsafe { avx2::select_i(y, g, status) };
        }
    }
    select_i_lanes(y, g, status)
}

/// `j` for a chosen `i`: over the indices that may move down, `gmax2 = max y_t g_t` and the
/// last `t` minimising `-(gmax + y_t g_t)^2 / quad_t` among those with `gmax + y_t g_t > 0`,
/// `quad_t = qd_i + qd_t - y_t (2 y_i) q_i[t]` (`tau` where not positive). Returns
/// `(j, gmax2)`; `j` is `None` when no index improves.
#[allow(clippy::too_many_arguments)]
pub fn select_j(
    y: &[i8],
    g: &[f64],
    status: &[u8],
    qd: &[f64],
    qi: &[f32],
    qd_i: f64,
    yi: f64,
    gmax: f64,
    tau: f64,
) -> (Option<usize>, f64) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: as above.
            return unsafe { avx2::select_j(y, g, status, qd, qi, qd_i, yi, gmax, tau) };
        }
    }
    select_j_lanes(y, g, status, qd, qi, qd_i, yi, gmax, tau)
}

#[inline(always)]
fn may_go_up(y: i8, s: u8) -> bool {
    (y == 1 && s != UPPER) || (y != 1 && s != LOWER)
}

#[inline(always)]
fn may_go_down(y: i8, s: u8) -> bool {
    (y == 1 && s != LOWER) || (y != 1 && s != UPPER)
}

#[inline(always)]
fn select_i_lanes(y: &[i8], g: &[f64], status: &[u8]) -> Option<(usize, f64)> {
    let n = g.len();
    let (y, status) = (&y[..n], &status[..n]);
    let mut best = [f64::NEG_INFINITY; W];
    let mut at = [usize::MAX; W];
    let body = n / W * W;
    for c in (0..body).step_by(W) {
        for l in 0..W {
            let t = c + l;
            let v = -(y[t] as f64) * g[t];
            let take = may_go_up(y[t], status[t]) & (v >= best[l]);
            best[l] = if take { v } else { best[l] };
            at[l] = if take { t } else { at[l] };
        }
    }
    let (mut gmax, mut imax) = (f64::NEG_INFINITY, usize::MAX);
    for l in 0..W {
        if at[l] != usize::MAX && (best[l] > gmax || (best[l] == gmax && at[l] > imax)) {
            gmax = best[l];
            imax = at[l];
        }
    }
    for t in body..n {
        let v = -(y[t] as f64) * g[t];
        if may_go_up(y[t], status[t]) && v >= gmax {
            gmax = v;
            imax = t;
        }
    }
    (imax != usize::MAX).then_some((imax, gmax))
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn select_j_lanes(
    y: &[i8],
    g: &[f64],
    status: &[u8],
    qd: &[f64],
    qi: &[f32],
    qd_i: f64,
    yi: f64,
    gmax: f64,
    tau: f64,
) -> (Option<usize>, f64) {
    let n = g.len();
    let (y, status, qd, qi) = (&y[..n], &status[..n], &qd[..n], &qi[..n]);
    let two_yi = 2.0 * yi;
    let mut g2 = [f64::NEG_INFINITY; W];
    let mut best = [f64::INFINITY; W];
    let mut at = [usize::MAX; W];
    let point = |t: usize| {
        let yt = y[t] as f64;
        let w = yt * g[t];
        let diff = gmax + w;
        let quad = qd_i + qd[t] - yt * (two_yi * qi[t] as f64);
        let obj = -(diff * diff) / if quad > 0.0 { quad } else { tau };
        (may_go_down(y[t], status[t]), w, diff > 0.0, obj)
    };
    let body = n / W * W;
    for c in (0..body).step_by(W) {
        for l in 0..W {
            let t = c + l;
            let (ok, w, improves, obj) = point(t);
            g2[l] = if ok && w > g2[l] { w } else { g2[l] };
            let take = ok & improves & (obj <= best[l]);
            best[l] = if take { obj } else { best[l] };
            at[l] = if take { t } else { at[l] };
        }
    }
    let mut gmax2 = f64::NEG_INFINITY;
    let (mut obj_min, mut jmin) = (f64::INFINITY, usize::MAX);
    for l in 0..W {
        gmax2 = gmax2.max(g2[l]);
        if at[l] != usize::MAX && (best[l] < obj_min || (best[l] == obj_min && at[l] > jmin)) {
            obj_min = best[l];
            jmin = at[l];
        }
    }
    for t in body..n {
        let (ok, w, improves, obj) = point(t);
        if ok {
            gmax2 = gmax2.max(w);
            if improves && obj <= obj_min {
                obj_min = obj;
                jmin = t;
            }
        }
    }
    ((jmin != usize::MAX).then_some(jmin), gmax2)
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    //! The lane scans in AVX2 registers: four f64 lanes, the same operations in the same
    //! order as the lane code (no fused multiply-add), so the same pair, bit for bit.
    use super::{LOWER, UPPER, W};
    use std::arch::x86_64::*;

    /// Four labels (+1/-1) and four status codes from `t` on, as 64-bit integer lanes.
    #[inline(always)]
    unsafe fn four_bytes(p: *const u8) -> __m128i {
        _mm_cvtsi32_si128(i32::from_le_bytes([*p, *p.add(1), *p.add(2), *p.add(3)]))
    }

    /// Lanes `c .. c + 4`: which labels are +1, which statuses are at the upper and at the
    /// lower bound (all-ones lanes), and the labels as f64.
    #[inline(always)]
    unsafe fn lanes_at(y: &[i8], status: &[u8], c: usize) -> (__m256i, __m256i, __m256i, __m256d) {
        let yb = four_bytes(y.as_ptr().add(c) as *const u8);
        let sl = _mm256_cvtepu8_epi64(four_bytes(status.as_ptr().add(c)));
        (
            _mm256_cmpeq_epi64(_mm256_cvtepi8_epi64(yb), _mm256_set1_epi64x(1)),
            _mm256_cmpeq_epi64(sl, _mm256_set1_epi64x(UPPER as i64)),
            _mm256_cmpeq_epi64(sl, _mm256_set1_epi64x(LOWER as i64)),
            _mm256_cvtepi32_pd(_mm_cvtepi8_epi32(yb)),
        )
    }

    #[target_feature(enable = "avx2")]
    pub unsafe fn select_i(y: &[i8], g: &[f64], status: &[u8]) -> Option<(usize, f64)> {
        let n = g.len();
        let (y, status) = (&y[..n], &status[..n]);
        let body = n / W * W;
        let mut best = _mm256_set1_pd(f64::NEG_INFINITY);
        let mut at = _mm256_set1_epi64x(-1);
        let mut t4 = _mm256_setr_epi64x(0, 1, 2, 3);
        let step = _mm256_set1_epi64x(W as i64);
        let sign = _mm256_set1_pd(-0.0);
        for c in (0..body).step_by(W) {
            let (pos, upper, lower, yf) = lanes_at(y, status, c);
            // v = -(y_t) * g_t
            let v = _mm256_mul_pd(_mm256_xor_pd(yf, sign), _mm256_loadu_pd(g.as_ptr().add(c)));
            // may go up: y = +1 and not at the upper bound, or y = -1 and not at the lower.
            let blocked = _mm256_or_si256(
                _mm256_and_si256(pos, upper),
                _mm256_andnot_si256(pos, lower),
            );
            let ge = _mm256_castpd_si256(_mm256_cmp_pd::<_CMP_GE_OQ>(v, best));
            let take = _mm256_andnot_si256(blocked, ge);
            best = _mm256_blendv_pd(best, v, _mm256_castsi256_pd(take));
            at = _mm256_blendv_epi8(at, t4, take);
            t4 = _mm256_add_epi64(t4, step);
        }
        let mut b = [0f64; W];
        let mut a = [0i64; W];
        _mm256_storeu_pd(b.as_mut_ptr(), best);
        _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, at);
        let (mut gmax, mut imax) = (f64::NEG_INFINITY, usize::MAX);
        for l in 0..W {
            let al = a[l] as usize;
            if a[l] >= 0 && (b[l] > gmax || (b[l] == gmax && al > imax)) {
                gmax = b[l];
                imax = al;
            }
        }
        for t in body..n {
            let v = -(y[t] as f64) * g[t];
            if super::may_go_up(y[t], status[t]) && v >= gmax {
                gmax = v;
                imax = t;
            }
        }
        (imax != usize::MAX).then_some((imax, gmax))
    }

    #[allow(clippy::too_many_arguments)]
    #[target_feature(enable = "avx2")]
    pub unsafe fn select_j(
        y: &[i8],
        g: &[f64],
        status: &[u8],
        qd: &[f64],
        qi: &[f32],
        qd_i: f64,
        yi: f64,
        gmax: f64,
        tau: f64,
    ) -> (Option<usize>, f64) {
        let n = g.len();
        let (y, status, qd, qi) = (&y[..n], &status[..n], &qd[..n], &qi[..n]);
        let two_yi = 2.0 * yi;
        let body = n / W * W;
        let mut g2 = _mm256_set1_pd(f64::NEG_INFINITY);
        let mut best = _mm256_set1_pd(f64::INFINITY);
        let mut at = _mm256_set1_epi64x(-1);
        let mut t4 = _mm256_setr_epi64x(0, 1, 2, 3);
        let step = _mm256_set1_epi64x(W as i64);
        let sign = _mm256_set1_pd(-0.0);
        let zero = _mm256_setzero_pd();
        let (gmax4, qd_i4, two_yi4, tau4) = (
            _mm256_set1_pd(gmax),
            _mm256_set1_pd(qd_i),
            _mm256_set1_pd(two_yi),
            _mm256_set1_pd(tau),
        );
        for c in (0..body).step_by(W) {
            let (pos, upper, lower, yt) = lanes_at(y, status, c);
            let w = _mm256_mul_pd(yt, _mm256_loadu_pd(g.as_ptr().add(c)));
            let diff = _mm256_add_pd(gmax4, w);
            let q = _mm256_cvtps_pd(_mm_loadu_ps(qi.as_ptr().add(c)));
            // quad = qd_i + qd_t - y_t (2 y_i q_i[t])
            let quad = _mm256_sub_pd(
                _mm256_add_pd(qd_i4, _mm256_loadu_pd(qd.as_ptr().add(c))),
                _mm256_mul_pd(yt, _mm256_mul_pd(two_yi4, q)),
            );
            let quad_pos = _mm256_cmp_pd::<_CMP_GT_OQ>(quad, zero);
            let den = _mm256_blendv_pd(tau4, quad, quad_pos);
            let obj = _mm256_div_pd(_mm256_xor_pd(_mm256_mul_pd(diff, diff), sign), den);
            // may go down: y = +1 and not at the lower bound, or y = -1 and not at the upper.
            let blocked = _mm256_or_si256(
                _mm256_and_si256(pos, lower),
                _mm256_andnot_si256(pos, upper),
            );
            let ok = _mm256_castsi256_pd(_mm256_xor_si256(blocked, _mm256_set1_epi64x(-1)));
            let raise = _mm256_and_pd(ok, _mm256_cmp_pd::<_CMP_GT_OQ>(w, g2));
            g2 = _mm256_blendv_pd(g2, w, raise);
            let take = _mm256_and_pd(
                _mm256_and_pd(ok, _mm256_cmp_pd::<_CMP_GT_OQ>(diff, zero)),
                _mm256_cmp_pd::<_CMP_LE_OQ>(obj, best),
            );
            best = _mm256_blendv_pd(best, obj, take);
            at = _mm256_blendv_epi8(at, t4, _mm256_castpd_si256(take));
            t4 = _mm256_add_epi64(t4, step);
        }
        let (mut g2a, mut b, mut a) = ([0f64; W], [0f64; W], [0i64; W]);
        _mm256_storeu_pd(g2a.as_mut_ptr(), g2);
        _mm256_storeu_pd(b.as_mut_ptr(), best);
        _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, at);
        let mut gmax2 = f64::NEG_INFINITY;
        let (mut obj_min, mut jmin) = (f64::INFINITY, usize::MAX);
        for l in 0..W {
            gmax2 = gmax2.max(g2a[l]);
            let al = a[l] as usize;
            if a[l] >= 0 && (b[l] < obj_min || (b[l] == obj_min && al > jmin)) {
                obj_min = b[l];
                jmin = al;
            }
        }
        for t in body..n {
            let yt = y[t] as f64;
            let w = yt * g[t];
            if super::may_go_down(y[t], status[t]) {
                gmax2 = gmax2.max(w);
                let diff = gmax + w;
                let quad = qd_i + qd[t] - yt * (two_yi * qi[t] as f64);
                let obj = -(diff * diff) / if quad > 0.0 { quad } else { tau };
                if diff > 0.0 && obj <= obj_min {
                    obj_min = obj;
                    jmin = t;
                }
            }
        }
        ((jmin != usize::MAX).then_some(jmin), gmax2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain loops the scans replace (the solver's earlier selection).
    fn plain(
        y: &[i8],
        g: &[f64],
        st: &[u8],
        qd: &[f64],
        q: &[f32],
    ) -> Option<(usize, f64, Option<usize>, f64)> {
        let (mut gmax, mut imax) = (f64::NEG_INFINITY, usize::MAX);
        for t in 0..g.len() {
            if y[t] == 1 {
                if st[t] != UPPER && -g[t] >= gmax {
                    gmax = -g[t];
                    imax = t;
                }
            } else if st[t] != LOWER && g[t] >= gmax {
                gmax = g[t];
                imax = t;
            }
        }
        if imax == usize::MAX {
            return None;
        }
        let yi = y[imax] as f64;
        let (mut gmax2, mut jmin, mut obj_min) = (f64::NEG_INFINITY, usize::MAX, f64::INFINITY);
        for t in 0..g.len() {
            let (diff, quad) = if y[t] == 1 {
                if st[t] == LOWER {
                    continue;
                }
                gmax2 = gmax2.max(g[t]);
                (gmax + g[t], qd[imax] + qd[t] - 2.0 * yi * q[t] as f64)
            } else {
                if st[t] == UPPER {
                    continue;
                }
                gmax2 = gmax2.max(-g[t]);
                (gmax - g[t], qd[imax] + qd[t] + 2.0 * yi * q[t] as f64)
            };
            if diff > 0.0 {
                let obj = -(diff * diff) / if quad > 0.0 { quad } else { 1e-12 };
                if obj <= obj_min {
                    jmin = t;
                    obj_min = obj;
                }
            }
        }
        Some((imax, gmax, (jmin != usize::MAX).then_some(jmin), gmax2))
    }

    #[test]
    fn scans_pick_the_plain_loops_pair_ties_included() {
        let mut seed = 12345u64;
        let mut rnd = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as u32
        };
        for case in 0..400 {
            let n = 1 + (rnd() % 37) as usize;
            // Few distinct values so that ties are common.
            let y: Vec<i8> = (0..n)
                .map(|_| if rnd() % 2 == 0 { 1 } else { -1 })
                .collect();
            let g: Vec<f64> = (0..n).map(|_| (rnd() % 5) as f64 * 0.5 - 1.0).collect();
            let st: Vec<u8> = (0..n)
                .map(|_| {
                    if case % 7 == 0 {
                        LOWER
                    } else {
                        (rnd() % 3) as u8
                    }
                })
                .collect();
            let qd: Vec<f64> = (0..n).map(|_| 1.0 + (rnd() % 2) as f64).collect();
            let q: Vec<f32> = (0..n).map(|_| (rnd() % 3) as f32 * 0.5 - 0.5).collect();
            let want = plain(&y, &g, &st, &qd, &q);
            let got = select_i(&y, &g, &st).map(|(i, gmax)| {
                let (j, g2) = select_j(&y, &g, &st, &qd, &q, qd[i], y[i] as f64, gmax, 1e-12);
                (i, gmax, j, g2)
            });
            assert_eq!(got, want, "case {case}, n {n}");
            // The lane code path without AVX2 gives the same.
            let lanes = select_i_lanes(&y, &g, &st).map(|(i, gmax)| {
                let (j, g2) = select_j_lanes(&y, &g, &st, &qd, &q, qd[i], y[i] as f64, gmax, 1e-12);
                (i, gmax, j, g2)
            });
            assert_eq!(lanes, want, "case {case} (lanes)");
        }
    }
}
