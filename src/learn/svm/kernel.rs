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
    /// For wider rows whose width is no multiple of 8, the features past the last whole
    /// group of eight, feature-major (feature `whole + f` of row `t` at `f * len + t`): in
    /// a block of eight rows, each such feature is then one vector load instead of eight
    /// scalar ones, added in the same order with the same roundings.
    tail_by_feature: Option<Vec<f32>>,
}

/// Feature-major columns of rows (the narrow copy, or the tail copy of wider rows): the
/// buffer, its row count and the first row wanted.
#[derive(Clone, Copy)]
struct FeatureMajor<'a> {
    cols: &'a [f32],
    n: usize,
    start: usize,
}

/// A query row, its squared norm and the kernel to evaluate it with.
#[derive(Clone, Copy)]
struct Query<'a> {
    k: KernelFn,
    q: &'a [f32],
    qn: f32,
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
        let whole = d / 8 * 8;
        let tail_by_feature = (d >= NARROW && whole < d).then(|| {
            let n = norms.len();
            let mut t = vec![0f32; n * (d - whole)];
            for (i, r) in x.chunks_exact(d).enumerate() {
                for (f, &v) in r[whole..].iter().enumerate() {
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
            tail_by_feature,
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
        if let Some(t) = &mut self.tail_by_feature {
            for f in 0..d - d / 8 * 8 {
                t.swap(f * n + i, f * n + j);
            }
        }
    }

    /// `out[t] = K(row i, row start + t)`.
    pub fn column(&self, k: KernelFn, i: usize, start: usize, out: &mut [f32]) {
        self.against(k, self.row(i), self.norms[i], start, out);
    }

    /// `out[t] = K(q, row start + t)` for a query `q` with squared norm `qn` (the sum of
    /// its squares in feature order, as [`Rows::new`] computes the rows' norms). The same
    /// bits as [`kernel_row`] on the row-major copy.
    pub fn against(&self, k: KernelFn, q: &[f32], qn: f32, start: usize, out: &mut [f32]) {
        let end = start + out.len();
        let n = self.norms.len();
        let norms = &self.norms[start..end];
        if let Some(cols) = self.by_feature.as_deref() {
            let rows = FeatureMajor { cols, n, start };
            narrow_column(Query { k, q, qn }, rows, norms, out);
            return;
        }
        let tail = self
            .tail_by_feature
            .as_deref()
            .map(|cols| FeatureMajor { cols, n, start });
        let rows = &self.x[start * self.d..end * self.d];
        kernel_row_with(Query { k, q, qn }, rows, norms, self.d, tail, out);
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
    kernel_row_with(Query { k, q, qn }, rows, norms, d, None, out);
}

/// [`kernel_row`], with the rows' tail features also feature-major when `tail` is given.
fn kernel_row_with(
    query: Query,
    rows: &[f32],
    norms: &[f32],
    d: usize,
    tail: Option<FeatureMajor>,
    out: &mut [f32],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports the features the function is compiled for.
            unsafe { avx2::kernel_row(query, rows, norms, d, tail, out) };
            return;
        }
    }
    let _ = tail;
    let Query { k, q, qn } = query;
    generic_dots(q, rows, d, out);
    finish(k, qn, norms, out);
}

/// [`kernel_row`] over feature-major rows `start..start + out.len()` of `n`, for narrow
/// rows: the same sums in the same order (from 0, feature by feature, multiply then add),
/// so the same bits, vectorised across rows instead of features.
fn narrow_column(query: Query, rows: FeatureMajor, norms: &[f32], out: &mut [f32]) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU supports the features the function is compiled for.
            unsafe { avx2::narrow_column(query, rows, norms, out) };
            return;
        }
    }
    narrow_tiles(query, rows, norms, out);
}

/// A tile of rows small enough that its sums stay in L1 while every feature is added in.
const TILE: usize = 512;

/// The dot products of [`narrow_column`], each tile turned into kernel values while it is
/// still in L1.
#[inline(always)]
fn narrow_tiles(query: Query, rows: FeatureMajor, norms: &[f32], out: &mut [f32]) {
    let (Query { k, q, qn }, FeatureMajor { cols, n, start }) = (query, rows);
    for (c, tile) in out.chunks_mut(TILE).enumerate() {
        let s = start + c * TILE;
        if q.is_empty() {
            tile.fill(0.0);
        }
        for (f, &qf) in q.iter().enumerate() {
            let col = &cols[f * n + s..f * n + s + tile.len()];
            if f == 0 {
                // `0.0 +`: the sum starts from +0.0, as before, so a product of -0.0 gives +0.0.
                for (a, &b) in tile.iter_mut().zip(col) {
                    *a = 0.0 + qf * b;
                }
            } else {
                for (a, &b) in tile.iter_mut().zip(col) {
                    *a += qf * b;
                }
            }
        }
        finish(k, qn, &norms[c * TILE..c * TILE + tile.len()], tile);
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
/// over it vectorise; below -87 it returns ~1e-38 rather than 0. The reduction and the
/// polynomial are fused multiply-adds (one rounding each; one instruction each where the
/// loop is compiled for FMA).
#[inline(always)]
pub fn exp_neg(x: f32) -> f32 {
    let x = x.clamp(-87.0, 0.0);
    let n = x.mul_add(std::f32::consts::LOG2_E, 0.5).floor();
    let r = n.mul_add(-0.693_359_4, x);
    let r = n.mul_add(2.121_944_4e-4, r);
    let p = 1.987_569_1e-4f32
        .mul_add(r, 1.398_2e-3)
        .mul_add(r, 8.333_452e-3)
        .mul_add(r, 4.166_579_6e-2)
        .mul_add(r, 0.166_666_65)
        .mul_add(r, 0.5);
    let e = p.mul_add(r * r, r) + 1.0;
    // 2^n from the low mantissa bits of (n + 127 + 1.5 * 2^23).
    let bits = ((n + 127.0 + 12_582_912.0)
        .to_bits()
        .wrapping_sub(0x4B40_0000))
        << 23;
    e * f32::from_bits(bits)
}

pub mod block;

#[cfg(target_arch = "x86_64")]
mod avx2;

#[cfg(test)]
mod tests;
