//! Kernel values of a tile of rows against a group of query rows at once, for the warm
//! start's gradient rebuild, where every nonzero alpha's row meets every row. A column at
//! a time reads the whole tile once per query; here each load of a tile row's feature
//! serves [`GROUP`] queries, and the products stay in registers until the feature sum is
//! done. The tile is kept feature-major, sixteen rows to a pair of vectors.
//!
//! The dot products go feature by feature from 0. Rows narrower than [`super::NARROW`]
//! multiply then add, as their kernel columns do, so their values have the bits of
//! [`super::Rows::column`]; wider rows use fused multiply-adds (their columns sum in
//! another order, so the values differ from the columns' in the last bits).

use super::{finish, KernelFn, Rows, NARROW};

/// Query rows per group.
pub const GROUP: usize = 6;
/// Rows per block of the inner loop (two AVX2 vectors); a tile is a multiple of it.
pub const BLOCK: usize = 16;

/// Rows `start..start + len` of a [`Rows`], feature-major (feature `f` of row `t` at
/// `f * m + t`), zero-padded to `m` rows, with their squared norms.
pub struct Tile {
    cols: Vec<f32>,
    norms: Vec<f32>,
    m: usize,
    len: usize,
    d: usize,
}

impl Tile {
    /// A tile of at most `rows` rows (rounded up to a multiple of [`BLOCK`]) of width `d`.
    pub fn new(rows: usize, d: usize) -> Self {
        let m = rows.max(1).div_ceil(BLOCK) * BLOCK;
        Self {
            cols: vec![0.0; m * d],
            norms: vec![0.0; m],
            m,
            len: 0,
            d,
        }
    }

    /// Rows the tile can hold.
    pub fn capacity(&self) -> usize {
        self.m
    }

    /// Rows held.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Loads rows `start..start + len` (`len <= capacity`).
    pub fn load(&mut self, rows: &Rows, start: usize, len: usize) {
        assert!(len <= self.m && rows.d == self.d, "tile too small");
        let (m, d) = (self.m, self.d);
        for (t, r) in rows.x[start * d..(start + len) * d]
            .chunks_exact(d)
            .enumerate()
        {
            for (f, &v) in r.iter().enumerate() {
                self.cols[f * m + t] = v;
            }
        }
        self.norms[..len].copy_from_slice(&rows.norms[start..start + len]);
        // Rows past `len` from an earlier load are harmless (their values are not read)
        // but zeroed so that they stay finite.
        if len < self.len {
            for f in 0..d {
                self.cols[f * m + len..f * m + self.len].fill(0.0);
            }
            self.norms[len..self.len].fill(0.0);
        }
        self.len = len;
    }
}

/// Up to [`GROUP`] query rows, row-major, zero rows after the last one given.
pub struct Group {
    q: Vec<f32>,
    norms: [f32; GROUP],
    d: usize,
}

impl Group {
    pub fn new(d: usize) -> Self {
        Self {
            q: vec![0.0; GROUP * d],
            norms: [0.0; GROUP],
            d,
        }
    }

    /// Rows `idx` (at most [`GROUP`]) of `rows` as the queries.
    pub fn set(&mut self, rows: &Rows, idx: &[usize]) {
        assert!(idx.len() <= GROUP && rows.d == self.d, "group too large");
        let d = self.d;
        for (s, &j) in idx.iter().enumerate() {
            self.q[s * d..(s + 1) * d].copy_from_slice(rows.row(j));
            self.norms[s] = rows.norms[j];
        }
        // A short group's missing queries are zero rows: computed, then not read.
        self.q[idx.len() * d..].fill(0.0);
        self.norms[idx.len()..].fill(0.0);
    }
}

/// `out[s * m + t] = K(query s, tile row t)` for every query `s` of the group, `m` the
/// tile's capacity (`out` holds `GROUP * m` values; those past the group's or the tile's
/// length are meaningless).
pub fn group_values(k: KernelFn, tile: &Tile, group: &Group, out: &mut [f32]) {
    let (m, d) = (tile.m, tile.d);
    assert!(
        group.d == d && out.len() >= GROUP * m,
        "tile, group and output disagree"
    );
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports the features the function is compiled for, and the
            // lengths were checked above.
            unsafe { avx2::group_values(k, tile, group, out) };
            return;
        }
    }
    group_dots(&tile.cols, m, d, &group.q, out);
    for s in 0..GROUP {
        finish(k, group.norms[s], &tile.norms, &mut out[s * m..(s + 1) * m]);
    }
}

/// The dot products of [`group_values`] in portable code, in the same order as the AVX2
/// code (feature by feature from 0; multiply then add for narrow rows, fused otherwise).
fn group_dots(cols: &[f32], m: usize, d: usize, q: &[f32], out: &mut [f32]) {
    for s in 0..GROUP {
        let o = &mut out[s * m..(s + 1) * m];
        o.fill(0.0);
        for f in 0..d {
            let qf = q[s * d + f];
            let col = &cols[f * m..(f + 1) * m];
            if d < NARROW {
                for (a, &b) in o.iter_mut().zip(col) {
                    *a += qf * b;
                }
            } else {
                for (a, &b) in o.iter_mut().zip(col) {
                    *a = b.mul_add(qf, *a);
                }
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{finish, Group, KernelFn, Tile, BLOCK, GROUP, NARROW};
    use std::arch::x86_64::*;

    /// [`super::group_values`] on AVX2: sixteen rows against the six queries per pass
    /// over the features, twelve sums in registers.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn group_values(k: KernelFn, tile: &Tile, group: &Group, out: &mut [f32]) {
        let (m, d) = (tile.m, tile.d);
        let (c, q, o) = (tile.cols.as_ptr(), group.q.as_ptr(), out.as_mut_ptr());
        if d < NARROW {
            dots::<false>(c, m, d, q, o);
        } else {
            dots::<true>(c, m, d, q, o);
        }
        for s in 0..GROUP {
            finish(k, group.norms[s], &tile.norms, &mut out[s * m..(s + 1) * m]);
        }
    }

    #[target_feature(enable = "avx2,fma")]
    unsafe fn dots<const FUSED: bool>(
        cols: *const f32,
        m: usize,
        d: usize,
        q: *const f32,
        out: *mut f32,
    ) {
        let mut t = 0;
        while t < m {
            let mut a = [[_mm256_setzero_ps(); GROUP]; 2];
            for f in 0..d {
                let base = cols.add(f * m + t);
                let r = [_mm256_loadu_ps(base), _mm256_loadu_ps(base.add(8))];
                for s in 0..GROUP {
                    let b = _mm256_broadcast_ss(&*q.add(s * d + f));
                    for h in 0..2 {
                        a[h][s] = if FUSED {
                            _mm256_fmadd_ps(r[h], b, a[h][s])
                        } else {
                            _mm256_add_ps(a[h][s], _mm256_mul_ps(r[h], b))
                        };
                    }
                }
            }
            for s in 0..GROUP {
                for h in 0..2 {
                    _mm256_storeu_ps(out.add(s * m + t + 8 * h), a[h][s]);
                }
            }
            t += BLOCK;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(n: usize, d: usize) -> Rows {
        let x = (0..n * d)
            .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 300.0)
            .collect();
        Rows::new(x, d)
    }

    /// The portable sums of [`group_values`], for comparison with the dispatched ones.
    fn portable(k: KernelFn, tile: &Tile, group: &Group) -> Vec<f32> {
        let m = tile.m;
        let mut out = vec![0f32; GROUP * m];
        group_dots(&tile.cols, m, tile.d, &group.q, &mut out);
        for s in 0..GROUP {
            finish(k, group.norms[s], &tile.norms, &mut out[s * m..(s + 1) * m]);
        }
        out
    }

    #[test]
    fn groups_are_columns_and_both_code_paths_agree() {
        // 37 rows (a tile of 48, the last block partial), a group of 4 of 6, every width
        // class: narrow, whole vectors, with a tail.
        for d in [1, 5, 8, 13, 31] {
            let r = rows(50, d);
            for k in [KernelFn::Rbf { gamma: 0.1 }, KernelFn::Linear] {
                let mut tile = Tile::new(37, d);
                assert_eq!(tile.capacity(), 48);
                tile.load(&r, 9, 37);
                let mut group = Group::new(d);
                let ids = [0, 3, 44, 49];
                group.set(&r, &ids);
                let mut out = vec![0f32; GROUP * 48];
                group_values(k, &tile, &group, &mut out);
                let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&out), bits(&portable(k, &tile, &group)), "d {d}");
                for (s, &j) in ids.iter().enumerate() {
                    let mut col = vec![0f32; 37];
                    r.column(k, j, 9, &mut col);
                    let got = &out[s * 48..s * 48 + 37];
                    if d < NARROW {
                        assert_eq!(bits(got), bits(&col), "d {d}, query {j}");
                    } else {
                        for (a, b) in got.iter().zip(&col) {
                            assert!((a - b).abs() <= 1e-5 * b.abs().max(1.0), "d {d}: {a} {b}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_shorter_load_clears_the_rows_past_it() {
        let r = rows(40, 3);
        let mut tile = Tile::new(40, 3);
        tile.load(&r, 0, 40);
        tile.load(&r, 0, 5);
        assert_eq!(tile.len(), 5);
        assert!((0..3).all(|f| tile.cols[f * 48 + 5..f * 48 + 40].iter().all(|&v| v == 0.0)));
        assert!(tile.norms[5..].iter().all(|&v| v == 0.0));
    }
}
