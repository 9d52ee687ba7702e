//! Kernel evaluation on f32 rows with precomputed squared norms: a whole kernel column at a
//! time (one query row against a block of rows), RBF as `exp(-gamma (|a|^2 + |b|^2 - 2 a.b))`
//! with a vectorisable exp, AVX2/FMA when the CPU has it (detected at run time).

/// Which kernel, with its resolved parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KernelFn {
    Rbf { gamma: f32 },
    Linear,
}

/// Rows narrower than this also keep a feature-major copy for kernel columns: a row-major
/// dot product of so few features has no full vector to work on.
pub const NARROW: usize = 8;

/// Rows (row-major, `d` wide) with their squared norms; rows can be swapped in place so a
/// solver's active rows stay contiguous.
#[derive(Debug, Clone)]
pub struct Rows {
    pub x: Vec<f32>,
    pub d: usize,
    pub norms: Vec<f32>,
    /// Feature `f` of row `t` at `f * len + t`, for rows narrower than [`NARROW`].
    by_feature: Option<Vec<f32>>,
}

impl Rows {
    pub fn new(x: Vec<f32>, d: usize) -> Self {
        let norms: Vec<f32> = x
            .chunks_exact(d)
            .map(|r| r.iter().map(|v| v * v).sum())
            .collect();
        let by_feature = (d < NARROW).then(|| {
            let n = norms.len();
            let mut t = vec![0f32; n * d];
            for (i, r) in x.chunks_exact(d).enumerate() {
                for (f, &v) in r.iter().enumerate() {
                    t[f * n + i] = v;
                }
            }
            t
        });
        Self {
            x,
            d,
            norms,
            by_feature,
        }
    }

    pub fn len(&self) -> usize {
        self.norms.len()
    }

    pub fn is_empty(&self) -> bool {
        self.norms.is_empty()
    }

    pub fn row(&self, i: usize) -> &[f32] {
        &self.x[i * self.d..(i + 1) * self.d]
    }

    pub fn swap(&mut self, i: usize, j: usize) {
        if i == j {
            return;
        }
        let d = self.d;
        let (a, b) = if i < j { (i, j) } else { (j, i) };
        let (lo, hi) = self.x.split_at_mut(b * d);
        lo[a * d..(a + 1) * d].swap_with_slice(&mut hi[..d]);
        self.norms.swap(i, j);
        let n = self.norms.len();
        if let Some(t) = &mut self.by_feature {
            for f in 0..d {
                t.swap(f * n + i, f * n + j);
            }
        }
    }

    /// `out[t] = K(row i, row start + t)`.
    pub fn column(&self, k: KernelFn, i: usize, start: usize, out: &mut [f32]) {
        let end = start + out.len();
        if let Some(t) = &self.by_feature {
            let n = self.norms.len();
            narrow_column(
                k,
                self.row(i),
                self.norms[i],
                t,
                n,
                start,
                &self.norms[start..end],
                out,
            );
            return;
        }
        kernel_row(
            k,
            self.row(i),
            self.norms[i],
            &self.x[start * self.d..end * self.d],
            &self.norms[start..end],
            self.d,
            out,
        );
    }

    pub fn eval(&self, k: KernelFn, i: usize, j: usize) -> f32 {
        let mut o = [0f32];
        kernel_row(
            k,
            self.row(i),
            self.norms[i],
            self.row(j),
            &self.norms[j..j + 1],
            self.d,
            &mut o,
        );
        o[0]
    }
}

/// `out[t] = K(q, rows[t])` for a query row `q` with squared norm `qn`.
pub fn kernel_row(
    k: KernelFn,
    q: &[f32],
    qn: f32,
    rows: &[f32],
    norms: &[f32],
    d: usize,
    out: &mut [f32],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports the features the function is compiled for.
            unsafe { avx2::kernel_row(k, q, qn, rows, norms, d, out) };
            return;
        }
    }
    generic_dots(q, rows, d, out);
    finish(k, qn, norms, out);
}

/// [`kernel_row`] over feature-major rows `start..start + out.len()` of `n`, for narrow
/// rows: the same sums in the same order (from 0, feature by feature, multiply then add),
/// so the same bits, vectorised across rows instead of features.
#[allow(clippy::too_many_arguments)]
fn narrow_column(
    k: KernelFn,
    q: &[f32],
    qn: f32,
    by_feature: &[f32],
    n: usize,
    start: usize,
    norms: &[f32],
    out: &mut [f32],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports the features the function is compiled for.
            unsafe { avx2::narrow_column(k, q, qn, by_feature, n, start, norms, out) };
            return;
        }
    }
    narrow_dots(q, by_feature, n, start, out);
    finish(k, qn, norms, out);
}

/// A tile of rows small enough that its sums stay in L1 while every feature is added in.
const TILE: usize = 512;

#[inline(always)]
fn narrow_dots(q: &[f32], by_feature: &[f32], n: usize, start: usize, out: &mut [f32]) {
    for (c, tile) in out.chunks_mut(TILE).enumerate() {
        let s = start + c * TILE;
        tile.iter_mut().for_each(|v| *v = 0.0);
        for (f, &qf) in q.iter().enumerate() {
            let col = &by_feature[f * n + s..f * n + s + tile.len()];
            for (a, &b) in tile.iter_mut().zip(col) {
                *a += qf * b;
            }
        }
    }
}

fn generic_dots(q: &[f32], rows: &[f32], d: usize, out: &mut [f32]) {
    for (o, r) in out.iter_mut().zip(rows.chunks_exact(d)) {
        let mut acc = [0f32; 8];
        let mut qc = q.chunks_exact(8);
        let mut rc = r.chunks_exact(8);
        for (a, b) in (&mut qc).zip(&mut rc) {
            for l in 0..8 {
                acc[l] += a[l] * b[l];
            }
        }
        let mut s: f32 = acc.iter().sum();
        for (a, b) in qc.remainder().iter().zip(rc.remainder()) {
            s += a * b;
        }
        *o = s;
    }
}

/// Turns dot products into kernel values.
#[inline(always)]
fn finish(k: KernelFn, qn: f32, norms: &[f32], out: &mut [f32]) {
    if let KernelFn::Rbf { gamma } = k {
        for (o, &n) in out.iter_mut().zip(norms) {
            let d2 = (qn + n - 2.0 * *o).max(0.0);
            *o = exp_neg(-gamma * d2);
        }
    }
}

/// exp(x) for x <= 0 (Cephes expf polynomial, relative error ~1e-7), branch-free so loops
/// over it vectorise; below -87 it returns ~1e-38 rather than 0.
#[inline(always)]
pub fn exp_neg(x: f32) -> f32 {
    let x = x.clamp(-87.0, 0.0);
    let n = (x * std::f32::consts::LOG2_E + 0.5).floor();
    let r = x - n * 0.693_359_4 - n * -2.121_944_4e-4;
    let p = ((((1.987_569_1e-4 * r + 1.398_2e-3) * r + 8.333_452e-3) * r + 4.166_579_6e-2) * r
        + 0.166_666_65)
        * r
        + 0.5;
    let e = p * r * r + r + 1.0;
    // 2^n from the low mantissa bits of (n + 127 + 1.5 * 2^23).
    let bits = ((n + 127.0 + 12_582_912.0)
        .to_bits()
        .wrapping_sub(0x4B40_0000))
        << 23;
    e * f32::from_bits(bits)
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::KernelFn;
    use std::arch::x86_64::*;

    #[target_feature(enable = "avx2,fma")]
    unsafe fn hsum(v: __m256) -> f32 {
        let s4 = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
        let s2 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
        _mm_cvtss_f32(_mm_add_ss(s2, _mm_shuffle_ps(s2, s2, 1)))
    }

    /// [`hsum`] of eight vectors at once, lane `k` of the result that of `a[k]`: the same
    /// additions in the same order, `((v0+v4)+(v2+v6)) + ((v1+v5)+(v3+v7))`.
    #[target_feature(enable = "avx2,fma")]
    unsafe fn hsum8(a: &[__m256; 8]) -> __m256 {
        // Per vector, its low half plus its high half, two vectors per register.
        let half = |x: __m256, y: __m256| {
            _mm256_add_ps(
                _mm256_permute2f128_ps(x, y, 0x20),
                _mm256_permute2f128_ps(x, y, 0x31),
            )
        };
        let (p01, p23, p45, p67) = (
            half(a[0], a[1]),
            half(a[2], a[3]),
            half(a[4], a[5]),
            half(a[6], a[7]),
        );
        // Then element 0 + 2 and 1 + 3 of each half.
        let pairs = |x: __m256, y: __m256| {
            _mm256_add_ps(
                _mm256_shuffle_ps(x, y, 0b01_00_01_00),
                _mm256_shuffle_ps(x, y, 0b11_10_11_10),
            )
        };
        let (r, s) = (pairs(p01, p23), pairs(p45, p67));
        // Then the two; lanes come out in the order 0 2 4 6 | 1 3 5 7.
        let t = _mm256_add_ps(
            _mm256_shuffle_ps(r, s, 0b10_00_10_00),
            _mm256_shuffle_ps(r, s, 0b11_01_11_01),
        );
        _mm256_permutevar8x32_ps(t, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7))
    }

    #[target_feature(enable = "avx2,fma")]
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn narrow_column(
        k: KernelFn,
        q: &[f32],
        qn: f32,
        by_feature: &[f32],
        n: usize,
        start: usize,
        norms: &[f32],
        out: &mut [f32],
    ) {
        super::narrow_dots(q, by_feature, n, start, out);
        super::finish(k, qn, norms, out);
    }

    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn kernel_row(
        k: KernelFn,
        q: &[f32],
        qn: f32,
        rows: &[f32],
        norms: &[f32],
        d: usize,
        out: &mut [f32],
    ) {
        let n = out.len();
        let chunks = d / 8;
        let tail = chunks * 8;
        let qp = q.as_ptr();
        let rp = rows.as_ptr();
        let mut j = 0;
        // Eight rows at a time: eight FMA chains, their horizontal sums in one transpose.
        while j + 8 <= n {
            let r: [*const f32; 8] = std::array::from_fn(|k| rp.add((j + k) * d));
            let mut a = [_mm256_setzero_ps(); 8];
            for c in 0..chunks {
                let qv = _mm256_loadu_ps(qp.add(c * 8));
                for k in 0..8 {
                    a[k] = _mm256_fmadd_ps(qv, _mm256_loadu_ps(r[k].add(c * 8)), a[k]);
                }
            }
            let mut s = [0f32; 8];
            _mm256_storeu_ps(s.as_mut_ptr(), hsum8(&a));
            for t in tail..d {
                let qt = *qp.add(t);
                for k in 0..8 {
                    s[k] += qt * *r[k].add(t);
                }
            }
            out[j..j + 8].copy_from_slice(&s);
            j += 8;
        }
        // Four rows at a time: four independent FMA chains.
        while j + 4 <= n {
            let (r0, r1, r2, r3) = (
                rp.add(j * d),
                rp.add((j + 1) * d),
                rp.add((j + 2) * d),
                rp.add((j + 3) * d),
            );
            let (mut a0, mut a1, mut a2, mut a3) = (
                _mm256_setzero_ps(),
                _mm256_setzero_ps(),
                _mm256_setzero_ps(),
                _mm256_setzero_ps(),
            );
            for c in 0..chunks {
                let qv = _mm256_loadu_ps(qp.add(c * 8));
                a0 = _mm256_fmadd_ps(qv, _mm256_loadu_ps(r0.add(c * 8)), a0);
                a1 = _mm256_fmadd_ps(qv, _mm256_loadu_ps(r1.add(c * 8)), a1);
                a2 = _mm256_fmadd_ps(qv, _mm256_loadu_ps(r2.add(c * 8)), a2);
                a3 = _mm256_fmadd_ps(qv, _mm256_loadu_ps(r3.add(c * 8)), a3);
            }
            let mut s = [hsum(a0), hsum(a1), hsum(a2), hsum(a3)];
            for t in tail..d {
                let qt = *qp.add(t);
                s[0] += qt * *r0.add(t);
                s[1] += qt * *r1.add(t);
                s[2] += qt * *r2.add(t);
                s[3] += qt * *r3.add(t);
            }
            out[j..j + 4].copy_from_slice(&s);
            j += 4;
        }
        while j < n {
            let r = rp.add(j * d);
            let mut a = _mm256_setzero_ps();
            for c in 0..chunks {
                a = _mm256_fmadd_ps(
                    _mm256_loadu_ps(qp.add(c * 8)),
                    _mm256_loadu_ps(r.add(c * 8)),
                    a,
                );
            }
            let mut s = hsum(a);
            for t in tail..d {
                s += *qp.add(t) * *r.add(t);
            }
            out[j] = s;
            j += 1;
        }
        super::finish(k, qn, norms, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_matches_std() {
        let mut worst = 0f32;
        for i in 0..20_000 {
            let x = -(i as f32) * 0.004;
            let rel = (exp_neg(x) - x.exp()).abs() / x.exp();
            worst = worst.max(rel);
        }
        assert!(worst < 3e-7, "{worst}");
        assert!(exp_neg(-1000.0) < 1e-37);
    }

    /// A row's dot product in the order of the AVX2 code: eight lanes of fused
    /// multiply-adds over whole chunks, their sum `((v0+v4)+(v2+v6)) + ((v1+v5)+(v3+v7))`,
    /// then the remaining features one by one.
    fn dot_in_lane_order(q: &[f32], r: &[f32]) -> f32 {
        let chunks = q.len() / 8;
        let mut v = [0f32; 8];
        for c in 0..chunks {
            for l in 0..8 {
                v[l] = q[c * 8 + l].mul_add(r[c * 8 + l], v[l]);
            }
        }
        let mut s = ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
        for t in chunks * 8..q.len() {
            s += q[t] * r[t];
        }
        s
    }

    #[test]
    fn wide_columns_sum_in_the_lane_order() {
        // Every block size of the AVX2 code (8, 4 and 1 rows) against the order it promises,
        // bit for bit: what makes a fit reproducible from one version to the next.
        #[cfg(target_arch = "x86_64")]
        if !(std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")) {
            return;
        }
        for d in [8, 13, 32, 37] {
            let n = 29;
            let x: Vec<f32> = (0..n * d)
                .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 97.0)
                .collect();
            let rows = Rows::new(x, d);
            let mut out = vec![0f32; n];
            rows.column(KernelFn::Linear, 3, 0, &mut out);
            for t in 0..n {
                let want = dot_in_lane_order(rows.row(3), rows.row(t));
                assert_eq!(out[t].to_bits(), want.to_bits(), "d {d}, row {t}");
            }
        }
    }

    #[test]
    fn narrow_columns_have_the_bits_of_row_major_ones() {
        // Feature-major columns of rows narrower than 8 against kernel_row on the row-major
        // copy: bit for bit, from any start, over more than one tile, after swaps.
        for d in 1..NARROW {
            let n = 1300;
            let x: Vec<f32> = (0..n * d)
                .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 97.0)
                .collect();
            let mut rows = Rows::new(x, d);
            assert!(rows.by_feature.is_some());
            rows.swap(3, 1200);
            rows.swap(700, 5);
            for k in [KernelFn::Rbf { gamma: 0.7 }, KernelFn::Linear] {
                for (i, start) in [(0, 0), (1200, 3), (5, 517)] {
                    let mut narrow = vec![0f32; n - start];
                    rows.column(k, i, start, &mut narrow);
                    let mut wide = vec![0f32; n - start];
                    kernel_row(
                        k,
                        rows.row(i),
                        rows.norms[i],
                        &rows.x[start * d..],
                        &rows.norms[start..],
                        d,
                        &mut wide,
                    );
                    let same = narrow
                        .iter()
                        .zip(&wide)
                        .all(|(a, b)| a.to_bits() == b.to_bits());
                    assert!(same, "d {d}, row {i}, start {start}");
                    assert!(narrow.iter().any(|&v| v != 0.0));
                }
            }
        }
        assert!(Rows::new(vec![0.0; 16], NARROW).by_feature.is_none());
    }

    #[test]
    fn rbf_and_linear_columns() {
        let d = 11;
        let x: Vec<f32> = (0..7 * d)
            .map(|i| ((i * 37 % 19) as f32 - 9.0) / 7.0)
            .collect();
        let rows = Rows::new(x.clone(), d);
        let g = 0.3f32;
        let mut out = vec![0f32; 6];
        rows.column(KernelFn::Rbf { gamma: g }, 2, 1, &mut out);
        for t in 0..6 {
            let (a, b) = (&x[2 * d..3 * d], &x[(t + 1) * d..(t + 2) * d]);
            let d2: f32 = a.iter().zip(b).map(|(u, v)| (u - v).powi(2)).sum();
            assert!((out[t] - (-g * d2).exp()).abs() < 1e-5, "{t}");
        }
        let mut lin = vec![0f32; 7];
        rows.column(KernelFn::Linear, 0, 0, &mut lin);
        let dot: f32 = x[..d]
            .iter()
            .zip(&x[3 * d..4 * d])
            .map(|(u, v)| u * v)
            .sum();
        assert!((lin[3] - dot).abs() < 1e-5);
        let mut s = rows.clone();
        s.swap(1, 5);
        assert_eq!(s.row(1), rows.row(5));
        assert_eq!(s.norms[5], rows.norms[1]);
    }
}
