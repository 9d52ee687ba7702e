//! `cargo bench --bench select`: MRMR ranking of a paper-scale table (158,200 rows × 99
//! features, 5 classes) with each criterion, and k-means on 124,282 × 7 points at k = 100
//! (and k = 1500 with `ENGAGE_BENCH_K1500=1`). Prints wall times; the data is synthetic
//! and seeded, so runs are comparable.

use std::time::Instant;

use engage::select::{kmeans, rank, KMeansParams, Method, MrmrParams, Points};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

fn table(n: usize, nf: usize, classes: usize, rng: &mut ChaCha8Rng) -> (Vec<Vec<f64>>, Vec<usize>) {
    let normal = Normal::new(0.0, 1.0).expect("valid normal");
    let y: Vec<usize> = (0..n).map(|_| rng.gen_range(0..classes)).collect();
    let shift: Vec<Vec<f64>> = (0..classes)
        .map(|_| {
            (0..nf)
                .map(|j| if j % 2 == 0 { normal.sample(rng) } else { 0.0 })
                .collect()
        })
        .collect();
    let mut cols: Vec<Vec<f64>> = (0..nf)
        .map(|j| {
            (0..n)
                .map(|i| normal.sample(rng) + shift[y[i]][j])
                .collect()
        })
        .collect();
    for j in (3..nf).step_by(4) {
        let (before, after) = cols.split_at_mut(j);
        for (v, prev) in after[0].iter_mut().zip(&before[j - 1]) {
            *v = 0.8 * prev + 0.2 * normal.sample(rng);
        }
    }
    (cols, y)
}

fn main() {
    let mut rng = ChaCha8Rng::seed_from_u64(2005);
    let (cols, y) = table(158_200, 99, 5, &mut rng);
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    let names: Vec<String> = (0..99).map(|j| format!("f{j}")).collect();
    println!("mrmr: 158200 rows x 99 features, 5 classes, k = 99");
    for method in [Method::Mid, Method::Miq, Method::Fcd, Method::Fcq] {
        let best = (0..3)
            .map(|_| {
                let t = Instant::now();
                let r =
                    rank(&refs, &names, &y, method, 99, &MrmrParams::default()).expect("ranking");
                assert!(!r.is_empty());
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min);
        println!("  {method}: {best:.3} s (best of 3)");
    }

    let (pts, _) = table(124_282, 7, 40, &mut rng);
    let prefs: Vec<&[f64]> = pts.iter().map(Vec::as_slice).collect();
    let points = Points::from_columns(&prefs, &names[..7]).expect("points");
    let mut ks = vec![100];
    if std::env::var_os("ENGAGE_BENCH_K1500").is_some() {
        ks.push(1500);
    }
    println!("kmeans: 124282 x 7");
    for k in ks {
        let t = Instant::now();
        let r = kmeans(&points, k, &KMeansParams::default()).expect("kmeans");
        println!(
            "  k = {k}: {:.3} s, inertia {:.6e}, {} iterations",
            t.elapsed().as_secs_f64(),
            r.inertia,
            r.iterations
        );
    }
}
