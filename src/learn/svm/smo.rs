//! The binary C-SVC dual solver: SMO with second-order working-set selection (Fan, Chen &
//! Lin 2005, libsvm's WSS), shrinking with gradient reconstruction, kernel columns from a
//! bounded LRU cache. Minimises `0.5 a'Qa - e'a` subject to `y'a = 0`, `0 <= a_i <= C_i`,
//! with `Q_ij = y_i y_j K(x_i, x_j)`.

use super::cache::Cache;
use super::kernel::{block, KernelFn, Rows};

const TAU: f64 = 1e-12;
/// Rows per tile of the gradient rebuild: this many bytes of them, within a core's L2.
const REBUILD_TILE_BYTES: usize = 64 * 1024;
use super::select::{self, LOWER, UPPER};
const FREE: u8 = 2;

/// The solved binary problem, in the caller's row order.
#[derive(Debug, Clone, PartialEq)]
pub struct BinarySolution {
    /// `alpha_i` (not multiplied by `y_i`).
    pub alpha: Vec<f64>,
    /// Decision function `sum alpha_i y_i K(x_i, x) - rho`.
    pub rho: f64,
    pub iterations: u64,
    /// Dual objective value.
    pub objective: f64,
}

struct Solver {
    l: usize,
    active: usize,
    y: Vec<i8>,
    g: Vec<f64>,
    g_bar: Vec<f64>,
    alpha: Vec<f64>,
    status: Vec<u8>,
    c: Vec<f64>,
    order: Vec<usize>,
    qd: Vec<f64>,
    rows: Rows,
    k: KernelFn,
    cache: Cache,
    eps: f64,
    unshrink: bool,
}

#[allow(clippy::too_many_arguments)]
/// Solves the C-SVC dual for rows with labels `y` (+1/-1) and per-row bounds `c`.
pub fn solve(
    rows: Rows,
    y: &[i8],
    c: &[f64],
    k: KernelFn,
    eps: f64,
    shrinking: bool,
    cache_bytes: usize,
    max_iter: Option<u64>,
    start: Option<&[f64]>,
) -> BinarySolution {
    let l = y.len();
    let mut s = Solver::new(rows, y, c, k, eps, cache_bytes);
    if let Some(a) = start {
        s.warm_start(a);
    }
    let max_iter = max_iter.unwrap_or_else(|| (100 * l as u64).max(10_000_000));
    let mut iter = 0u64;
    let mut counter = l.min(1000) + 1;
    while iter < max_iter {
        counter -= 1;
        if counter == 0 {
            counter = l.min(1000);
            if shrinking {
                s.do_shrinking();
            }
        }
        let (i, j) = match s.select_working_set() {
            Some(p) => p,
            None => {
                s.reconstruct_gradient();
                s.active = l;
                match s.select_working_set() {
                    Some(p) => {
                        counter = 1;
                        p
                    }
                    None => break,
                }
            }
        };
        iter += 1;
        s.step(i, j);
    }
    if s.active < l {
        s.reconstruct_gradient();
        s.active = l;
    }
    let rho = s.rho();
    let objective = (0..l).map(|i| s.alpha[i] * (s.g[i] - 1.0)).sum::<f64>() / 2.0;
    let mut alpha = vec![0.0; l];
    for i in 0..l {
        alpha[s.order[i]] = s.alpha[i];
    }
    BinarySolution {
        alpha,
        rho,
        iterations: iter,
        objective,
    }
}

/// Runs `f` in a function compiled for AVX2 when the CPU has it, so that the loops inlined
/// into `f` use AVX2 registers; the same operations either way.
#[inline(always)]
fn in_avx2<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        unsafe fn run<R>(f: impl FnOnce() -> R) -> R {
            f()
        }
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports the features `run` is compiled for.
            return unsafe { run(f) };
        }
    }
    f()
}

/// `g[t] += qi[t] dai + qj[t] daj`, the gradient update of a step.
#[inline(always)]
fn add_two_columns(g: &mut [f64], qi: &[f32], qj: &[f32], dai: f64, daj: f64) {
    for ((g, &a), &b) in g.iter_mut().zip(qi).zip(qj) {
        *g += a as f64 * dai + b as f64 * daj;
    }
}

/// `acc[t] += c k[t]`, one alpha's terms of the gradient rebuild over a tile.
#[inline(always)]
fn add_scaled(acc: &mut [f64], k: &[f32], c: f64) {
    for (a, &v) in acc.iter_mut().zip(k) {
        *a += c * v as f64;
    }
}

impl Solver {
    /// The solver at `alpha = 0` (gradient `-e`).
    fn new(rows: Rows, y: &[i8], c: &[f64], k: KernelFn, eps: f64, cache_bytes: usize) -> Self {
        let l = y.len();
        let qd = (0..l).map(|i| rows.eval(k, i, i) as f64).collect();
        Self {
            l,
            active: l,
            y: y.to_vec(),
            g: vec![-1.0; l],
            g_bar: vec![0.0; l],
            alpha: vec![0.0; l],
            status: vec![LOWER; l],
            c: c.to_vec(),
            order: (0..l).collect(),
            qd,
            rows,
            k,
            cache: Cache::new(l, cache_bytes),
            eps,
            unshrink: false,
        }
    }

    /// Starts from a feasible `alpha` (caller's order, the same rows and bounds as a solved
    /// problem): the dual is convex, so the solver reaches the same optimum from any feasible
    /// point, and from a near one in fewer steps. The gradient is rebuilt from the nonzero
    /// alphas' kernel columns.
    fn warm_start(&mut self, start: &[f64]) {
        assert_eq!(start.len(), self.l, "warm start of another problem");
        for i in 0..self.l {
            self.alpha[i] = start[i].clamp(0.0, self.c[i]);
            self.set_status(i);
        }
        self.rebuild_gradient();
    }

    /// Adds `Q alpha` to a gradient still at `-e`, and `C_j Q_j` of each alpha at its upper
    /// bound to a `g_bar` still at 0. One tile of rows at a time against every nonzero
    /// alpha's row, [`block::GROUP`] of those rows at once ([`block::group_values`]): the
    /// tile stays in the core's cache while the rows stream past, and each of its loads
    /// serves a group. Each row's terms add up in alpha order, `y_t` factored out (a sign,
    /// so exact): for rows narrower than [`super::kernel::NARROW`] the bits are those of a
    /// column-by-column rebuild; wider rows' kernel values round differently from their
    /// columns' in the last bits.
    fn rebuild_gradient(&mut self) {
        let (l, d) = (self.l, self.rows.d);
        let moved: Vec<usize> = (0..l).filter(|&j| self.alpha[j] > 0.0).collect();
        if moved.is_empty() {
            return;
        }
        // alpha_j y_j, and C_j y_j for an alpha at its upper bound (else 0)
        let coef: Vec<(f64, f64)> = moved
            .iter()
            .map(|&j| {
                let y = self.y[j] as f64;
                let upper = if self.status[j] == UPPER {
                    self.c[j]
                } else {
                    0.0
                };
                (self.alpha[j] * y, upper * y)
            })
            .collect();
        let mut tile = block::Tile::new((REBUILD_TILE_BYTES / (4 * d.max(1))).min(l), d);
        let m = tile.capacity();
        let mut group = block::Group::new(d);
        let mut values = vec![0f32; block::GROUP * m];
        let (mut acc_g, mut acc_bar) = (vec![0f64; m], vec![0f64; m]);
        for t0 in (0..l).step_by(m) {
            let len = m.min(l - t0);
            tile.load(&self.rows, t0, len);
            // g_t = -1 + y_t sum_j (alpha_j y_j) K_tj, summed as y_t (-y_t + ...)
            for (a, &y) in acc_g.iter_mut().zip(&self.y[t0..t0 + len]) {
                *a = -(y as f64);
            }
            acc_bar[..len].fill(0.0);
            for (ids, cs) in moved.chunks(block::GROUP).zip(coef.chunks(block::GROUP)) {
                group.set(&self.rows, ids);
                block::group_values(self.k, &tile, &group, &mut values);
                let (acc_g, acc_bar) = (&mut acc_g[..len], &mut acc_bar[..len]);
                in_avx2(|| {
                    for (s, &(a, b)) in cs.iter().enumerate() {
                        let kv = &values[s * m..s * m + len];
                        add_scaled(acc_g, kv, a);
                        if b != 0.0 {
                            add_scaled(acc_bar, kv, b);
                        }
                    }
                });
            }
            for t in 0..len {
                let y = self.y[t0 + t] as f64;
                // `+ 0.0`: a zero comes out +0.0, as from sums started at -1 and 0
                self.g[t0 + t] = y * acc_g[t] + 0.0;
                self.g_bar[t0 + t] = y * acc_bar[t] + 0.0;
            }
        }
    }

    /// Kernel column `i` (times the labels) over the first `len` indices, into the cache.
    fn fill(&mut self, i: usize, len: usize) {
        let start = self.cache.request(i, len);
        if start < len {
            let col = &mut self.cache.col_mut(i)[start..len];
            self.rows.column(self.k, i, start, col);
            // Times +-1 is exact; in this form the loop vectorises.
            let yi = self.y[i] as f32;
            for (v, &yt) in col.iter_mut().zip(&self.y[start..len]) {
                *v *= yi * yt as f32;
            }
        }
    }

    fn set_status(&mut self, i: usize) {
        self.status[i] = if self.alpha[i] >= self.c[i] {
            UPPER
        } else if self.alpha[i] <= 0.0 {
            LOWER
        } else {
            FREE
        };
    }

    fn select_working_set(&mut self) -> Option<(usize, usize)> {
        let a = self.active;
        let (i, gmax) = select::select_i(&self.y[..a], &self.g[..a], &self.status[..a])?;
        self.fill(i, a);
        let (j, gmax2) = select::select_j(
            &self.y[..a],
            &self.g[..a],
            &self.status[..a],
            &self.qd[..a],
            &self.cache.col(i)[..a],
            self.qd[i],
            self.y[i] as f64,
            gmax,
            TAU,
        );
        if gmax + gmax2 < self.eps {
            return None;
        }
        Some((i, j?))
    }

    fn step(&mut self, i: usize, j: usize) {
        let len = self.active;
        self.fill(i, len);
        self.fill(j, len);
        let (ci, cj) = (self.c[i], self.c[j]);
        let (oi, oj) = (self.alpha[i], self.alpha[j]);
        let qij = self.cache.col(i)[j] as f64;
        let (mut ai, mut aj) = (oi, oj);
        if self.y[i] != self.y[j] {
            let quad = self.qd[i] + self.qd[j] + 2.0 * qij;
            let delta = (-self.g[i] - self.g[j]) / if quad > 0.0 { quad } else { TAU };
            let diff = ai - aj;
            ai += delta;
            aj += delta;
            if diff > 0.0 {
                if aj < 0.0 {
                    aj = 0.0;
                    ai = diff;
                }
            } else if ai < 0.0 {
                ai = 0.0;
                aj = -diff;
            }
            if diff > ci - cj {
                if ai > ci {
                    ai = ci;
                    aj = ci - diff;
                }
            } else if aj > cj {
                aj = cj;
                ai = cj + diff;
            }
        } else {
            let quad = self.qd[i] + self.qd[j] - 2.0 * qij;
            let delta = (self.g[i] - self.g[j]) / if quad > 0.0 { quad } else { TAU };
            let sum = ai + aj;
            ai -= delta;
            aj += delta;
            if sum > ci {
                if ai > ci {
                    ai = ci;
                    aj = sum - ci;
                }
            } else if aj < 0.0 {
                aj = 0.0;
                ai = sum;
            }
            if sum > cj {
                if aj > cj {
                    aj = cj;
                    ai = sum - cj;
                }
            } else if ai < 0.0 {
                ai = 0.0;
                aj = sum;
            }
        }
        self.alpha[i] = ai;
        self.alpha[j] = aj;
        let (dai, daj) = (ai - oi, aj - oj);
        let (g, qi, qj) = (&mut self.g[..len], self.cache.col(i), self.cache.col(j));
        in_avx2(|| add_two_columns(g, &qi[..len], &qj[..len], dai, daj));
        for (t, ct) in [(i, ci), (j, cj)] {
            let was_upper = self.status[t] == UPPER;
            self.set_status(t);
            let is_upper = self.status[t] == UPPER;
            if was_upper != is_upper {
                self.fill(t, self.l);
                let sign = if was_upper { -ct } else { ct };
                let q = self.cache.col(t);
                for (gb, &v) in self.g_bar.iter_mut().zip(q) {
                    *gb += sign * v as f64;
                }
            }
        }
    }

    #[allow(clippy::needless_range_loop)]
    fn reconstruct_gradient(&mut self) {
        if self.active == self.l {
            return;
        }
        let (a, l) = (self.active, self.l);
        for t in a..l {
            self.g[t] = self.g_bar[t] - 1.0;
        }
        let nr_free = (0..a).filter(|&t| self.status[t] == FREE).count();
        if nr_free * l > 2 * a * (l - a) {
            for t in a..l {
                self.fill(t, a);
                let q = self.cache.col(t);
                let mut s = 0.0;
                for u in 0..a {
                    if self.status[u] == FREE {
                        s += self.alpha[u] * q[u] as f64;
                    }
                }
                self.g[t] += s;
            }
        } else {
            for u in 0..a {
                if self.status[u] == FREE {
                    self.fill(u, l);
                    let q = self.cache.col(u);
                    let au = self.alpha[u];
                    for t in a..l {
                        self.g[t] += au * q[t] as f64;
                    }
                }
            }
        }
    }

    fn be_shrunk(&self, t: usize, gmax1: f64, gmax2: f64) -> bool {
        match self.status[t] {
            UPPER => -self.g[t] > if self.y[t] == 1 { gmax1 } else { gmax2 },
            LOWER => self.g[t] > if self.y[t] == 1 { gmax2 } else { gmax1 },
            _ => false,
        }
    }

    /// Swaps indices `i` and `j` everywhere but in the cache (the caller mirrors the swaps
    /// there, all of a shrinking pass at once).
    fn swap_index(&mut self, i: usize, j: usize) {
        self.rows.swap(i, j);
        self.y.swap(i, j);
        self.g.swap(i, j);
        self.status.swap(i, j);
        self.alpha.swap(i, j);
        self.order.swap(i, j);
        self.g_bar.swap(i, j);
        self.c.swap(i, j);
        self.qd.swap(i, j);
    }

    fn do_shrinking(&mut self) {
        let mut gmax1 = f64::NEG_INFINITY;
        let mut gmax2 = f64::NEG_INFINITY;
        for t in 0..self.active {
            let (up, low) = (self.status[t] != UPPER, self.status[t] != LOWER);
            if self.y[t] == 1 {
                if up {
                    gmax1 = gmax1.max(-self.g[t]);
                }
                if low {
                    gmax2 = gmax2.max(self.g[t]);
                }
            } else {
                if up {
                    gmax2 = gmax2.max(-self.g[t]);
                }
                if low {
                    gmax1 = gmax1.max(self.g[t]);
                }
            }
        }
        if !self.unshrink && gmax1 + gmax2 <= self.eps * 10.0 {
            self.unshrink = true;
            self.reconstruct_gradient();
            self.active = self.l;
        }
        let mut swaps = Vec::new();
        let mut t = 0;
        while t < self.active {
            if self.be_shrunk(t, gmax1, gmax2) {
                self.active -= 1;
                while self.active > t {
                    if !self.be_shrunk(self.active, gmax1, gmax2) {
                        self.swap_index(t, self.active);
                        swaps.push((t, self.active));
                        break;
                    }
                    self.active -= 1;
                }
            }
            t += 1;
        }
        self.cache.swap_indices(&swaps);
    }

    fn rho(&self) -> f64 {
        let (mut ub, mut lb) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut nr_free, mut sum_free) = (0usize, 0.0);
        for t in 0..self.active {
            let yg = self.y[t] as f64 * self.g[t];
            match self.status[t] {
                UPPER => {
                    if self.y[t] == -1 {
                        ub = ub.min(yg)
                    } else {
                        lb = lb.max(yg)
                    }
                }
                LOWER => {
                    if self.y[t] == 1 {
                        ub = ub.min(yg)
                    } else {
                        lb = lb.max(yg)
                    }
                }
                _ => {
                    nr_free += 1;
                    sum_free += yg;
                }
            }
        }
        if nr_free > 0 {
            sum_free / nr_free as f64
        } else {
            (ub + lb) / 2.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tiled_rebuild_is_a_column_by_column_one() {
        // 700 rows (several tiles at d = 37, one at d = 3), alphas free, at a bound and 0;
        // narrow rows to the bit, wide ones to the rounding of their kernel values.
        for d in [3, 7, 12, 37] {
            let l = 700;
            let x: Vec<f32> = (0..l * d)
                .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 300.0)
                .collect();
            let y: Vec<i8> = (0..l).map(|i| if i % 3 == 0 { 1 } else { -1 }).collect();
            let c = vec![1.0; l];
            let alpha: Vec<f64> = (0..l)
                .map(|i| match i % 5 {
                    0 | 1 => 0.0,
                    2 => 1.0,
                    _ => (i % 17) as f64 / 17.0,
                })
                .collect();
            let k = KernelFn::Rbf { gamma: 0.05 };
            let solve_from = |start: &[f64]| {
                let mut s = Solver::new(Rows::new(x.clone(), d), &y, &c, k, 1e-3, 1 << 20);
                s.warm_start(start);
                s
            };
            let s = solve_from(&alpha);
            // The reference: one whole column per nonzero alpha, through the cache.
            let mut r = solve_from(&vec![0.0; l]);
            r.alpha.clone_from(&s.alpha);
            r.status.clone_from(&s.status);
            for j in 0..l {
                let aj = r.alpha[j];
                if aj <= 0.0 {
                    continue;
                }
                r.fill(j, l);
                let q = r.cache.col(j).to_vec();
                for (g, &v) in r.g.iter_mut().zip(&q) {
                    *g += aj * v as f64;
                }
                if r.status[j] == UPPER {
                    for (gb, &v) in r.g_bar.iter_mut().zip(&q) {
                        *gb += r.c[j] * v as f64;
                    }
                }
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            if d < crate::learn::svm::kernel::NARROW {
                assert_eq!(bits(&s.g), bits(&r.g), "d {d}");
                assert_eq!(bits(&s.g_bar), bits(&r.g_bar), "d {d}");
            } else {
                let worst = |a: &[f64], b: &[f64]| {
                    a.iter()
                        .zip(b)
                        .map(|(x, y)| (x - y).abs())
                        .fold(0.0, f64::max)
                };
                // about 400 terms of at most 1, each kernel value within a few f32 ulps
                assert!(worst(&s.g, &r.g) < 2e-5, "d {d}: {}", worst(&s.g, &r.g));
                assert!(worst(&s.g_bar, &r.g_bar) < 2e-5, "d {d}");
            }
            assert!(s.g_bar.iter().any(|&v| v != 0.0));
            assert!(s.g.iter().any(|&v| v > 0.0) && s.g.iter().any(|&v| v < -1.0));
        }
    }
}
