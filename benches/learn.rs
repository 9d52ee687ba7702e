//! `cargo bench --bench learn`: wall time of engage's SVM and MLP cross-validation on a
//! synthetic 5-class, 32-feature overlapping mixture (the peers are compared by
//! `benches/compare_sklearn.py` and `benches/compare_weka.sh`).

use std::time::Instant;

use engage::learn::{cross_validate, Dataset, FoldKind, FoldSpec, MlpParams, ModelSpec, SvmParams};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

fn mixture(n: usize, d: usize, seed: u64) -> Dataset {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let shares = [0.34, 0.26, 0.18, 0.13, 0.09];
    let centres: Vec<f64> = (0..5 * 2 * d)
        .map(|_| 0.55 * rng.sample::<f64, _>(StandardNormal))
        .collect();
    let mut x = Vec::with_capacity(n * d);
    let mut labels = Vec::with_capacity(n);
    for _ in 0..n {
        let u: f64 = rng.gen();
        let mut c = 0;
        let mut acc = shares[0];
        while u > acc && c < 4 {
            c += 1;
            acc += shares[c];
        }
        let s = rng.gen_range(0..2);
        for j in 0..d {
            x.push(centres[(c * 2 + s) * d + j] + rng.sample::<f64, _>(StandardNormal));
        }
        labels.push(format!("c{c}"));
    }
    Dataset::new(
        x,
        d,
        &labels,
        (0..d).map(|j| format!("f{j}")).collect(),
        None,
    )
    .expect("valid data")
}

fn main() {
    let spec = FoldSpec {
        kind: FoldKind::Stratified,
        k: 10,
        max_train: 0,
    };
    for n in [5_000, 20_000] {
        let data = mixture(n, 32, 0);
        let t = Instant::now();
        let r = cross_validate(
            &data,
            &ModelSpec::Svm(SvmParams::default()),
            &spec,
            0,
            &|_| {},
        )
        .expect("cv");
        println!(
            "svm 10-fold  {n:>6} x 32: accuracy {:.4}, {:.2} s",
            r.accuracy,
            t.elapsed().as_secs_f64()
        );
    }
    let data = mixture(5_000, 32, 1);
    let t = Instant::now();
    let r = cross_validate(
        &data,
        &ModelSpec::Mlp(MlpParams {
            epochs: 100,
            ..Default::default()
        }),
        &spec,
        0,
        &|_| {},
    )
    .expect("cv");
    println!(
        "mlp 10-fold   5000 x 32, 100 epochs: accuracy {:.4}, {:.2} s",
        r.accuracy,
        t.elapsed().as_secs_f64()
    );
}
