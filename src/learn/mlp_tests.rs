//! Tests of the multilayer perceptron: XOR learned per instance and with Adam, a linear
//! split under Weka's defaults, minibatches and early stopping, and the parameter checks.

use super::*;

const XOR_X: [f64; 8] = [-1.0, -1.0, -1.0, 1.0, 1.0, -1.0, 1.0, 1.0];
const XOR_Y: [usize; 4] = [0, 1, 1, 0];

#[test]
fn learns_xor_per_instance_and_with_adam() {
    // From +-0.05 weights XOR sits on a plateau that some starts never leave within the
    // budget; most seeds solve it and reach a small squared error.
    let mut solved = 0;
    for seed in 0..5 {
        let p = MlpParams {
            hidden: vec![4],
            epochs: 5000,
            seed,
            ..Default::default()
        };
        let m = train(&XOR_X, 2, &XOR_Y, 2, &p).unwrap();
        let mut acts = m.buffers();
        if m.predict(&XOR_X, 4) == XOR_Y {
            assert!(m.error(&XOR_X, &XOR_Y, &[0, 1, 2, 3], &mut acts) < 0.01);
            solved += 1;
        }
    }
    assert!(solved >= 3, "{solved} of 5 seeds solved XOR");
    let p = MlpParams {
        hidden: vec![8],
        epochs: 3000,
        optimizer: Optimizer::Adam,
        adam_learning_rate: 0.02,
        ..Default::default()
    };
    let m = train(&XOR_X, 2, &XOR_Y, 2, &p).unwrap();
    assert_eq!(m.predict(&XOR_X, 4), XOR_Y);
}

#[test]
fn linear_problem_with_weka_defaults_minibatch_and_early_stopping() {
    // Two classes split by x0 + x1 > 0 over a grid; every variant must fit it.
    let mut x = Vec::new();
    let mut y = Vec::new();
    for i in 0..20 {
        for j in 0..20 {
            let (a, b) = (i as f64 / 9.5 - 1.0, j as f64 / 9.5 - 1.0);
            if (a + b).abs() > 0.1 {
                x.extend([a, b]);
                y.push(usize::from(a + b > 0.0));
            }
        }
    }
    let n = y.len();
    let acc = |m: &MlpModel| {
        m.predict(&x, n)
            .iter()
            .zip(&y)
            .filter(|(u, v)| u == v)
            .count() as f64
            / n as f64
    };
    let weka = train(
        &x,
        2,
        &y,
        2,
        &MlpParams {
            epochs: 100,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(acc(&weka) > 0.97, "{}", acc(&weka));
    assert_eq!(
        weka.layers[0].out, 2,
        "(2 attributes + 2 classes) / 2 hidden units"
    );
    let mb = train(
        &x,
        2,
        &y,
        2,
        &MlpParams {
            epochs: 300,
            batch_size: 8,
            shuffle_each_epoch: true,
            learning_rate: 1.0,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(acc(&mb) > 0.97, "{}", acc(&mb));
    // With a quarter of the labels flipped the validation error stops improving.
    let noisy: Vec<usize> = y
        .iter()
        .enumerate()
        .map(|(i, &c)| if (i * 7919) % 4 == 0 { 1 - c } else { c })
        .collect();
    let es = train(
        &x,
        2,
        &noisy,
        2,
        &MlpParams {
            hidden: vec![16],
            epochs: 5000,
            validation_fraction: 0.2,
            patience: 5,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(es.epochs_run < 5000, "stopped early at {}", es.epochs_run);
    assert!(acc(&es) > 0.8, "{}", acc(&es));
    // Same seed, same network.
    assert_eq!(
        train(
            &x,
            2,
            &y,
            2,
            &MlpParams {
                epochs: 3,
                ..Default::default()
            }
        )
        .unwrap(),
        train(
            &x,
            2,
            &y,
            2,
            &MlpParams {
                epochs: 3,
                ..Default::default()
            }
        )
        .unwrap()
    );
    let e = train(
        &x,
        2,
        &y,
        2,
        &MlpParams {
            momentum: 1.5,
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("mlp.momentum") && e.contains("1.5"), "{e}");
}
