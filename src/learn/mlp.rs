//! A multilayer perceptron, Weka-compatible by default (Weka's `MultilayerPerceptron`):
//! sigmoid hidden and output units, one output per class with targets 0/1, squared error,
//! per-instance backpropagation with learning rate 0.3 and momentum 0.2 for 500 epochs,
//! instances shuffled once with the seed (as Weka randomises them once before training),
//! initial weights uniform in +-0.05, one hidden layer of (attributes + classes) / 2 units,
//! and optional early stopping on a validation part (Weka's `-V` and `-E`). Options beyond
//! Weka: several hidden layers, mini-batches, Adam, reshuffling every epoch.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::mlp_sgd::SgdNet;
use super::{bad, scale::ScaleKind, LearnError};

/// Weight update rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Optimizer {
    /// Gradient steps with momentum (Weka).
    Sgd,
    /// Adam (Kingma & Ba), betas 0.9 / 0.999, epsilon 1e-8.
    Adam,
}

/// Every tunable of the MLP.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MlpParams {
    /// Hidden layer sizes; default empty = one layer of (n_features + n_classes) / 2 (Weka's `a`).
    pub hidden: Vec<usize>,
    /// Default 0.3 (Weka `-L`); used by `sgd`.
    pub learning_rate: f64,
    /// Default 0.2 (Weka `-M`).
    pub momentum: f64,
    /// Default 500 (Weka `-N`).
    pub epochs: usize,
    /// Instances per update; default 1 (per-instance, as Weka).
    pub batch_size: usize,
    /// Default `sgd`.
    pub optimizer: Optimizer,
    /// Step size of Adam; default 0.001.
    pub adam_learning_rate: f64,
    /// Initial weights uniform in +-this; default 0.05 (Weka).
    pub init_range: f64,
    /// Fraction of the training rows held out for early stopping; default 0 (off; Weka `-V` / 100).
    pub validation_fraction: f64,
    /// Epochs without a new best validation error before stopping; default 20 (Weka `-E`).
    pub patience: usize,
    /// Reshuffle the training rows every epoch; default false (Weka shuffles once).
    pub shuffle_each_epoch: bool,
    /// Seed of the shuffle and the initial weights; default 0 (Weka `-S 0`).
    pub seed: u64,
    /// Feature scaling fitted on the training rows; default `min_max` to [-1, 1] (Weka).
    pub scale: ScaleKind,
}

impl Default for MlpParams {
    fn default() -> Self {
        Self {
            hidden: Vec::new(),
            learning_rate: 0.3,
            momentum: 0.2,
            epochs: 500,
            batch_size: 1,
            optimizer: Optimizer::Sgd,
            adam_learning_rate: 0.001,
            init_range: 0.05,
            validation_fraction: 0.0,
            patience: 20,
            shuffle_each_epoch: false,
            seed: 0,
            scale: ScaleKind::MinMax,
        }
    }
}

impl MlpParams {
    // Negated comparisons so that NaN fails too.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn check(&self) -> Result<(), LearnError> {
        if !(self.learning_rate > 0.0) {
            return Err(bad(
                "mlp.learning_rate",
                self.learning_rate,
                "must be positive",
            ));
        }
        if !(0.0..1.0).contains(&self.momentum) {
            return Err(bad("mlp.momentum", self.momentum, "must be in [0, 1)"));
        }
        if self.epochs == 0 {
            return Err(bad("mlp.epochs", 0, "need at least one epoch"));
        }
        if self.batch_size == 0 {
            return Err(bad("mlp.batch_size", 0, "must be at least 1"));
        }
        if self.hidden.contains(&0) {
            return Err(bad(
                "mlp.hidden",
                format!("{:?}", self.hidden),
                "layer sizes must be at least 1",
            ));
        }
        if !(0.0..0.9).contains(&self.validation_fraction) {
            return Err(bad(
                "mlp.validation_fraction",
                self.validation_fraction,
                "must be in [0, 0.9)",
            ));
        }
        if !(self.init_range > 0.0) || !(self.adam_learning_rate > 0.0) {
            return Err(bad(
                "mlp.init_range",
                self.init_range,
                "init_range and adam_learning_rate must be positive",
            ));
        }
        Ok(())
    }
}

/// One dense layer: `w` is `out x inp` row-major, `b` the biases.
#[derive(Debug, Clone, PartialEq)]
struct Layer {
    inp: usize,
    out: usize,
    w: Vec<f64>,
    b: Vec<f64>,
}

/// A trained network.
#[derive(Debug, Clone, PartialEq)]
pub struct MlpModel {
    layers: Vec<Layer>,
    /// Epochs actually run (fewer than asked when early stopping fired).
    pub epochs_run: usize,
}

#[inline]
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

impl MlpModel {
    /// Activations of every layer for one row (`acts[0]` is the input).
    fn forward(&self, row: &[f64], acts: &mut [Vec<f64>]) {
        acts[0].copy_from_slice(row);
        for (li, l) in self.layers.iter().enumerate() {
            let (prev, next) = acts.split_at_mut(li + 1);
            let a = &prev[li];
            for ((out, w), b) in next[0].iter_mut().zip(l.w.chunks_exact(l.inp)).zip(&l.b) {
                *out = sigmoid(b + w.iter().zip(a).map(|(u, v)| u * v).sum::<f64>());
            }
        }
    }

    fn buffers(&self) -> Vec<Vec<f64>> {
        std::iter::once(self.layers[0].inp)
            .chain(self.layers.iter().map(|l| l.out))
            .map(|n| vec![0.0; n])
            .collect()
    }

    /// Class with the largest output (the lower index on ties).
    pub fn predict(&self, x: &[f64], n_rows: usize) -> Vec<usize> {
        let d = self.layers[0].inp;
        let mut acts = self.buffers();
        (0..n_rows)
            .map(|i| {
                self.forward(&x[i * d..(i + 1) * d], &mut acts);
                let out = acts.last().unwrap();
                let mut best = 0;
                for c in 1..out.len() {
                    if out[c] > out[best] {
                        best = c;
                    }
                }
                best
            })
            .collect()
    }

    /// Mean squared error over rows `idx`.
    fn error(&self, x: &[f64], y: &[usize], idx: &[usize], acts: &mut [Vec<f64>]) -> f64 {
        let d = self.layers[0].inp;
        let mut e = 0.0;
        for &i in idx {
            self.forward(&x[i * d..(i + 1) * d], acts);
            for (c, o) in acts.last().unwrap().iter().enumerate() {
                let t = if c == y[i] { 1.0 } else { 0.0 };
                e += (t - o).powi(2);
            }
        }
        e / idx.len().max(1) as f64
    }
}

/// Trains on row-major `x` (already scaled), `d` wide, classes `y` in `0..n_classes`.
pub fn train(
    x: &[f64],
    d: usize,
    y: &[usize],
    n_classes: usize,
    p: &MlpParams,
) -> Result<MlpModel, LearnError> {
    p.check()?;
    let n = y.len();
    let hidden = if p.hidden.is_empty() {
        vec![((d + n_classes) / 2).max(1)]
    } else {
        p.hidden.clone()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(p.seed);
    let mut order: Vec<usize> = (0..n).collect();
    order.shuffle(&mut rng);
    let sizes: Vec<usize> = std::iter::once(d)
        .chain(hidden.iter().copied())
        .chain(std::iter::once(n_classes))
        .collect();
    let r = p.init_range;
    let layers: Vec<Layer> = sizes
        .windows(2)
        .map(|s| Layer {
            inp: s[0],
            out: s[1],
            w: (0..s[0] * s[1]).map(|_| rng.gen_range(-r..r)).collect(),
            b: (0..s[1]).map(|_| rng.gen_range(-r..r)).collect(),
        })
        .collect();
    let mut model = MlpModel {
        layers,
        epochs_run: 0,
    };
    // Weka takes the validation rows from the front of the shuffled data.
    let n_val = if p.validation_fraction > 0.0 {
        ((p.validation_fraction * n as f64) as usize).clamp(1, n - 1)
    } else {
        0
    };
    let val: Vec<usize> = order[..n_val].to_vec();
    let mut train_idx: Vec<usize> = order[n_val..].to_vec();
    // Steps (momentum or Adam moments) and accumulated gradients, shaped like the weights.
    let zeros = |m: &MlpModel| -> Vec<(Vec<f64>, Vec<f64>)> {
        m.layers
            .iter()
            .map(|l| (vec![0.0; l.w.len()], vec![0.0; l.b.len()]))
            .collect()
    };
    let mut step = zeros(&model);
    let mut second = zeros(&model);
    let mut grad = zeros(&model);
    let mut acts = model.buffers();
    let mut deltas: Vec<Vec<f64>> = model.layers.iter().map(|l| vec![0.0; l.out]).collect();
    let mut best = (f64::INFINITY, model.layers.clone());
    let (mut last, mut drift) = (f64::INFINITY, 0usize);
    let mut adam_t = 0i32;
    // Weka's rule (per instance, momentum): the fused kernel, over the training rows copied
    // in visiting order.
    let weka_rule = p.batch_size == 1 && p.optimizer == Optimizer::Sgd;
    let mut fast = weka_rule.then(|| {
        SgdNet::new(
            model
                .layers
                .iter()
                .map(|l| (l.inp, l.out, l.w.as_slice(), l.b.as_slice())),
        )
    });
    let gather = |idx: &[usize]| -> (Vec<f64>, Vec<usize>) {
        (
            idx.iter()
                .flat_map(|&i| x[i * d..(i + 1) * d].iter().copied())
                .collect(),
            idx.iter().map(|&i| y[i]).collect(),
        )
    };
    let (mut visit, mut visit_y) = if weka_rule {
        gather(&train_idx)
    } else {
        (Vec::new(), Vec::new())
    };
    for epoch in 0..p.epochs {
        if p.shuffle_each_epoch && epoch > 0 {
            train_idx.shuffle(&mut rng);
            if weka_rule {
                (visit, visit_y) = gather(&train_idx);
            }
        }
        if let Some(net) = fast.as_mut() {
            net.epoch(&visit, d, &visit_y, p.learning_rate, p.momentum);
            for (li, l) in model.layers.iter_mut().enumerate() {
                net.store(li, &mut l.w, &mut l.b);
            }
        }
        for batch in train_idx.chunks(p.batch_size).filter(|_| !weka_rule) {
            for &i in batch {
                model.forward(&x[i * d..(i + 1) * d], &mut acts);
                backward(&model, &acts, y[i], &mut deltas);
                for (li, l) in model.layers.iter().enumerate() {
                    let (gw, gb) = &mut grad[li];
                    let a = &acts[li];
                    for o in 0..l.out {
                        let dl = deltas[li][o];
                        gb[o] += dl;
                        for (g, &v) in gw[o * l.inp..(o + 1) * l.inp].iter_mut().zip(a) {
                            *g += dl * v;
                        }
                    }
                }
            }
            let scale = 1.0 / batch.len() as f64;
            adam_t += 1;
            for (li, l) in model.layers.iter_mut().enumerate() {
                let (gw, gb) = &mut grad[li];
                let (sw, sb) = &mut step[li];
                let (vw, vb) = &mut second[li];
                for (w, g, s, v) in [(&mut l.w, gw, sw, vw), (&mut l.b, gb, sb, vb)] {
                    match p.optimizer {
                        Optimizer::Sgd => {
                            for k in 0..w.len() {
                                s[k] = p.learning_rate * g[k] * scale + p.momentum * s[k];
                                w[k] += s[k];
                                g[k] = 0.0;
                            }
                        }
                        Optimizer::Adam => {
                            let (b1, b2) = (0.9f64, 0.999f64);
                            let c1 = 1.0 - b1.powi(adam_t);
                            let c2 = 1.0 - b2.powi(adam_t);
                            for k in 0..w.len() {
                                // g is the ascent direction of -error.
                                let gk = g[k] * scale;
                                s[k] = b1 * s[k] + (1.0 - b1) * gk;
                                v[k] = b2 * v[k] + (1.0 - b2) * gk * gk;
                                w[k] += p.adam_learning_rate * (s[k] / c1)
                                    / ((v[k] / c2).sqrt() + 1e-8);
                                g[k] = 0.0;
                            }
                        }
                    }
                }
            }
        }
        model.epochs_run = epoch + 1;
        if n_val > 0 {
            let e = model.error(x, y, &val, &mut acts);
            if e < last {
                if e < best.0 {
                    best = (e, model.layers.clone());
                    drift = 0;
                }
            } else {
                drift += 1;
            }
            last = e;
            if drift > p.patience {
                break;
            }
        }
    }
    if n_val > 0 {
        model.layers = best.1;
    }
    Ok(model)
}

#[allow(clippy::needless_range_loop)]
/// Error terms `(t - o) o (1 - o)` at the outputs, propagated back through the layers.
fn backward(m: &MlpModel, acts: &[Vec<f64>], class: usize, deltas: &mut [Vec<f64>]) {
    let last = m.layers.len() - 1;
    for (c, &o) in acts[last + 1].iter().enumerate() {
        let t = if c == class { 1.0 } else { 0.0 };
        deltas[last][c] = (t - o) * o * (1.0 - o);
    }
    for li in (0..last).rev() {
        let next = &m.layers[li + 1];
        let (lo, hi) = deltas.split_at_mut(li + 1);
        let (cur, nd) = (&mut lo[li], &hi[0]);
        for (h, dh) in cur.iter_mut().enumerate() {
            let a = acts[li + 1][h];
            let s: f64 = (0..next.out)
                .map(|o| next.w[o * next.inp + h] * nd[o])
                .sum();
            *dh = a * (1.0 - a) * s;
        }
    }
}

/// The fitted weights, for saving a model and reading it back (`learn::model`).
impl MlpModel {
    /// Each layer as (inputs, outputs, weights `outputs x inputs` row-major, biases).
    pub fn layers(&self) -> Vec<(usize, usize, &[f64], &[f64])> {
        self.layers
            .iter()
            .map(|l| (l.inp, l.out, l.w.as_slice(), l.b.as_slice()))
            .collect()
    }

    /// A network from layers as [`MlpModel::layers`] gives them; errors on shapes that do
    /// not chain.
    pub fn from_layers(
        layers: Vec<(usize, usize, Vec<f64>, Vec<f64>)>,
        epochs_run: usize,
    ) -> Result<Self, LearnError> {
        if layers.is_empty() {
            return Err(bad("mlp.layers", 0, "a network has at least one layer"));
        }
        for (i, (inp, out, w, b)) in layers.iter().enumerate() {
            if w.len() != inp * out || b.len() != *out || *inp == 0 || *out == 0 {
                return Err(bad(
                    "mlp.layers",
                    i,
                    "weights and biases do not match the layer size",
                ));
            }
            if i > 0 && layers[i - 1].1 != *inp {
                return Err(bad(
                    "mlp.layers",
                    i,
                    "inputs differ from the previous layer's outputs",
                ));
            }
        }
        Ok(Self {
            layers: layers
                .into_iter()
                .map(|(inp, out, w, b)| Layer { inp, out, w, b })
                .collect(),
            epochs_run,
        })
    }

    /// The output units (one per class, in [0, 1]) for one scaled row.
    pub fn outputs(&self, row: &[f64]) -> Vec<f64> {
        let mut acts = self.buffers();
        self.forward(row, &mut acts);
        acts.pop().unwrap_or_default()
    }
}

#[cfg(test)]
#[path = "mlp_tests.rs"]
mod tests;

#[cfg(test)]
#[path = "mlp_regression.rs"]
mod regression;
