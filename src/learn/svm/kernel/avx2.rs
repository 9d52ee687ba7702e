//! The AVX2/FMA versions of the kernel loops, used when the CPU has them.

use super::{FeatureMajor, Query};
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
pub unsafe fn narrow_column(query: Query, rows: FeatureMajor, norms: &[f32], out: &mut [f32]) {
    super::narrow_tiles(query, rows, norms, out);
}

#[target_feature(enable = "avx2,fma")]
pub unsafe fn kernel_row(
    query: Query,
    rows: &[f32],
    norms: &[f32],
    d: usize,
    tail_cols: Option<FeatureMajor>,
    out: &mut [f32],
) {
    let Query { k, q, qn } = query;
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
        let mut s = hsum8(&a);
        if let Some(tc) = tail_cols {
            // Lane k is row j + k: the scalar loop below, eight rows at once (a
            // multiply, then an add, as there).
            let base = tc.cols.as_ptr().add(tc.start + j);
            for t in tail..d {
                let col = _mm256_loadu_ps(base.add((t - tail) * tc.n));
                s = _mm256_add_ps(s, _mm256_mul_ps(_mm256_set1_ps(*qp.add(t)), col));
            }
            _mm256_storeu_ps(out.as_mut_ptr().add(j), s);
        } else {
            let mut v = [0f32; 8];
            _mm256_storeu_ps(v.as_mut_ptr(), s);
            for t in tail..d {
                let qt = *qp.add(t);
                for k in 0..8 {
                    v[k] += qt * *r[k].add(t);
                }
            }
            out[j..j + 8].copy_from_slice(&v);
        }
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
