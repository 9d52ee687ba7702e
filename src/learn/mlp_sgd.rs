//! Weka's training rule for the MLP (per-instance backpropagation with momentum) as one
//! fused pass per instance: forward sums, error terms and momentum steps. The weights are
//! kept input-major (`w[i][o]`) with each layer's units padded to a multiple of four, so
//! every inner loop runs across a layer's units in SIMD lanes; each unit's sums are still
//! taken input by input in the same order as the plain loops, and no multiply-add is
//! fused, so the trained weights are the same to the bit. Nothing is allocated per
//! instance; the training rows are copied once into the visiting order so that the epoch
//! reads memory front to back.

/// Lanes a layer's units are padded to (four f64 = one AVX register).
const LANES: usize = 4;

/// One layer, input-major, with its momentum steps and per-instance buffers.
#[derive(Debug, Clone)]
struct Wide {
    inp: usize,
    out: usize,
    /// `out` rounded up to [`LANES`].
    stride: usize,
    /// `w[i * stride + o]`; padding lanes stay 0.
    w: Vec<f64>,
    /// Momentum steps of `w`.
    s: Vec<f64>,
    b: Vec<f64>,
    sb: Vec<f64>,
    /// Outputs of the last forward pass.
    act: Vec<f64>,
    /// Error terms of the last backward pass (padding lanes 0).
    delta: Vec<f64>,
    /// Forward sums, then the scaled error terms of the update.
    scratch: Vec<f64>,
}

/// The network being trained by [`SgdNet::epoch`].
#[derive(Debug, Clone)]
pub(super) struct SgdNet {
    layers: Vec<Wide>,
}

#[inline(always)]
fn sigmoid(v: f64) -> f64 {
    // Weka clamps the same way.
    if v < -45.0 {
        0.0
    } else if v > 45.0 {
        1.0
    } else {
        1.0 / (1.0 + (-v).exp())
    }
}

impl SgdNet {
    /// From output-major weights `(inp, out, w[o * inp + i], b)`, momentum steps at zero.
    pub(super) fn new<'a>(
        layers: impl Iterator<Item = (usize, usize, &'a [f64], &'a [f64])>,
    ) -> Self {
        let layers = layers
            .map(|(inp, out, w, b)| {
                let stride = out.div_ceil(LANES) * LANES;
                let mut wide = vec![0.0; inp * stride];
                for o in 0..out {
                    for i in 0..inp {
                        wide[i * stride + o] = w[o * inp + i];
                    }
                }
                let mut bias = vec![0.0; stride];
                bias[..out].copy_from_slice(b);
                Wide {
                    inp,
                    out,
                    stride,
                    s: vec![0.0; wide.len()],
                    w: wide,
                    b: bias,
                    sb: vec![0.0; stride],
                    act: vec![0.0; stride],
                    delta: vec![0.0; stride],
                    scratch: vec![0.0; stride],
                }
            })
            .collect();
        Self { layers }
    }

    /// Writes layer `li`'s weights back output-major into `w` and `b`.
    pub(super) fn store(&self, li: usize, w: &mut [f64], b: &mut [f64]) {
        let l = &self.layers[li];
        for o in 0..l.out {
            for i in 0..l.inp {
                w[o * l.inp + i] = l.w[i * l.stride + o];
            }
        }
        b.copy_from_slice(&l.b[..l.out]);
    }

    /// One epoch over `rows` (row-major, `d` wide, in visiting order) with classes `y`.
    pub(super) fn epoch(&mut self, rows: &[f64], d: usize, y: &[usize], lr: f64, momentum: f64) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { self.epoch_avx2(rows, d, y, lr, momentum) };
            return;
        }
        self.epoch_any(rows, d, y, lr, momentum);
    }

    /// The same code compiled for 256-bit registers (no FMA: products and sums round as
    /// in the portable build).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn epoch_avx2(&mut self, rows: &[f64], d: usize, y: &[usize], lr: f64, momentum: f64) {
        self.epoch_any(rows, d, y, lr, momentum);
    }

    #[inline(always)]
    fn epoch_any(&mut self, rows: &[f64], d: usize, y: &[usize], lr: f64, momentum: f64) {
        for (row, &class) in rows.chunks_exact(d).zip(y) {
            self.forward(row);
            self.backward(class);
            self.update(row, lr, momentum);
        }
    }

    #[inline(always)]
    fn forward(&mut self, row: &[f64]) {
        for li in 0..self.layers.len() {
            let (prev, rest) = self.layers.split_at_mut(li);
            let l = &mut rest[0];
            let a = match prev.last() {
                Some(p) => &p.act[..p.out],
                None => row,
            };
            let acc = &mut l.scratch;
            acc.fill(-0.0);
            for (&v, w) in a.iter().zip(l.w.chunks_exact(l.stride)) {
                for (c, &u) in acc.iter_mut().zip(w) {
                    *c += u * v;
                }
            }
            for o in 0..l.out {
                l.act[o] = sigmoid(l.b[o] + acc[o]);
            }
        }
    }

    /// Error terms `(t - o) o (1 - o)` at the outputs, propagated back with the weights
    /// before this instance's update.
    #[inline(always)]
    fn backward(&mut self, class: usize) {
        let last = self.layers.len() - 1;
        let top = &mut self.layers[last];
        for c in 0..top.out {
            let o = top.act[c];
            let t = if c == class { 1.0 } else { 0.0 };
            top.delta[c] = (t - o) * o * (1.0 - o);
        }
        for li in (0..last).rev() {
            let (lo, hi) = self.layers.split_at_mut(li + 1);
            let (cur, next) = (&mut lo[li], &hi[0]);
            for h in 0..cur.out {
                let a = cur.act[h];
                let w = &next.w[h * next.stride..h * next.stride + next.out];
                let mut s = -0.0;
                for (&u, &nd) in w.iter().zip(&next.delta) {
                    s += u * nd;
                }
                cur.delta[h] = a * (1.0 - a) * s;
            }
        }
    }

    /// Each weight's momentum step `s = lr delta a + momentum s`, then `w += s`.
    #[inline(always)]
    fn update(&mut self, row: &[f64], lr: f64, momentum: f64) {
        for li in 0..self.layers.len() {
            let (prev, rest) = self.layers.split_at_mut(li);
            let l = &mut rest[0];
            let a = match prev.last() {
                Some(p) => &p.act[..p.out],
                None => row,
            };
            let g = &mut l.scratch;
            for (g, &dl) in g.iter_mut().zip(&l.delta) {
                *g = lr * dl;
            }
            for ((b, sb), &g) in l.b.iter_mut().zip(l.sb.iter_mut()).zip(g.iter()) {
                *sb = g + momentum * *sb;
                *b += *sb;
            }
            for ((&v, w), s) in a
                .iter()
                .zip(l.w.chunks_exact_mut(l.stride))
                .zip(l.s.chunks_exact_mut(l.stride))
            {
                for ((w, s), &g) in w.iter_mut().zip(s.iter_mut()).zip(g.iter()) {
                    *s = g * v + momentum * *s;
                    *w += *s;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Output-major layer of the plain loops.
    struct Plain {
        inp: usize,
        out: usize,
        w: Vec<f64>,
        b: Vec<f64>,
        sw: Vec<f64>,
        sb: Vec<f64>,
    }

    /// The straightforward per-instance loop the kernel must match bit for bit: forward
    /// dot products, error terms, then each weight's momentum step.
    fn plain_epoch(net: &mut [Plain], x: &[f64], d: usize, y: &[usize], lr: f64, m: f64) {
        for (row, &class) in x.chunks_exact(d).zip(y) {
            let mut acts = vec![row.to_vec()];
            for l in net.iter() {
                let a = acts.last().unwrap();
                let next =
                    l.w.chunks_exact(l.inp)
                        .zip(&l.b)
                        .map(|(w, b)| sigmoid(b + w.iter().zip(a).map(|(u, v)| u * v).sum::<f64>()))
                        .collect();
                acts.push(next);
            }
            let last = net.len() - 1;
            let mut deltas = vec![Vec::new(); net.len()];
            deltas[last] = acts[last + 1]
                .iter()
                .enumerate()
                .map(|(c, &o)| ((if c == class { 1.0 } else { 0.0 }) - o) * o * (1.0 - o))
                .collect();
            for li in (0..last).rev() {
                let next = &net[li + 1];
                deltas[li] = (0..net[li].out)
                    .map(|h| {
                        let a = acts[li + 1][h];
                        let s: f64 = (0..next.out)
                            .map(|o| next.w[o * next.inp + h] * deltas[li + 1][o])
                            .sum();
                        a * (1.0 - a) * s
                    })
                    .collect();
            }
            for (li, l) in net.iter_mut().enumerate() {
                for (o, &dl) in deltas[li].iter().enumerate() {
                    let g = lr * dl;
                    l.sb[o] = g + m * l.sb[o];
                    l.b[o] += l.sb[o];
                    for i in 0..l.inp {
                        let k = o * l.inp + i;
                        l.sw[k] = g * acts[li][i] + m * l.sw[k];
                        l.w[k] += l.sw[k];
                    }
                }
            }
        }
    }

    #[test]
    fn fused_kernel_equals_the_plain_loops_to_the_bit() {
        // Weka's 32-17-5 shape, a narrow net and two hidden layers, unit counts off the lanes.
        for (d, hidden, classes) in [(32, vec![18], 5), (5, vec![4], 3), (7, vec![6, 5], 2)] {
            let mut rng = ChaCha8Rng::seed_from_u64(d as u64);
            let n = 300;
            let x: Vec<f64> = (0..n * d).map(|_| rng.gen_range(-1.0..1.0)).collect();
            let y: Vec<usize> = (0..n).map(|i| (i * 7 + i / 3) % classes).collect();
            let sizes: Vec<usize> = std::iter::once(d)
                .chain(hidden.iter().copied())
                .chain([classes])
                .collect();
            let mut plain: Vec<Plain> = sizes
                .windows(2)
                .map(|s| Plain {
                    inp: s[0],
                    out: s[1],
                    w: (0..s[0] * s[1])
                        .map(|_| rng.gen_range(-0.05..0.05))
                        .collect(),
                    b: (0..s[1]).map(|_| rng.gen_range(-0.05..0.05)).collect(),
                    sw: vec![0.0; s[0] * s[1]],
                    sb: vec![0.0; s[1]],
                })
                .collect();
            let mut net = SgdNet::new(
                plain
                    .iter()
                    .map(|l| (l.inp, l.out, l.w.as_slice(), l.b.as_slice())),
            );
            for _ in 0..20 {
                plain_epoch(&mut plain, &x, d, &y, 0.3, 0.2);
                net.epoch(&x, d, &y, 0.3, 0.2);
            }
            let mut moved = 0.0f64;
            for (li, l) in plain.iter().enumerate() {
                let (mut w, mut b) = (vec![0.0; l.w.len()], vec![0.0; l.b.len()]);
                net.store(li, &mut w, &mut b);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&w), bits(&l.w), "layer {li} of {sizes:?}");
                assert_eq!(bits(&b), bits(&l.b), "layer {li} of {sizes:?}");
                moved = moved.max(l.w.iter().map(|v| v.abs()).fold(0.0, f64::max));
            }
            // The weights did train away from the +-0.05 start.
            assert!(moved > 0.2, "{sizes:?}: largest weight {moved}");
        }
    }
}
