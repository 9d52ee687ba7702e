use super::*;
use crate::learn::{MlpParams, SvmParams};

/// Three noisy Gaussian classes in four dimensions, deterministic.
fn data() -> Dataset {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut x = Vec::new();
    let mut labels = Vec::new();
    for i in 0..150 {
        let c = i % 3;
        for j in 0..4 {
            let centre = if j == c { 2.0 } else { 0.0 };
            x.push(centre + rng.gen_range(-1.5..1.5) + 10.0 * j as f64);
        }
        labels.push(["a", "b", "c"][c].to_string());
    }
    let names = (0..4).map(|j| format!("f{j}")).collect();
    Dataset::new(x, 4, &labels, names, None).unwrap()
}

fn round_trip(spec: ModelSpec) {
    let d = data();
    let m = fit(&d, &spec, TrainingInfo::default()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.engage-model");
    m.write(&path).unwrap();
    let back = TrainedModel::read(&path).unwrap();
    let (c0, s0) = m.predict(&d.x, d.n_rows);
    let (c1, s1) = back.predict(&d.x, d.n_rows);
    assert_eq!(c0, c1);
    // bit for bit, not approximately
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&s0), bits(&s1));
    assert_eq!(back.header.features, d.features);
    assert_eq!(back.header.classes, ["a", "b", "c"]);
    assert_eq!(back.header.training.rows, 150);
    // the model learned something: training accuracy well above chance (1/3)
    let acc = c0.iter().zip(&d.y).filter(|(a, b)| a == b).count() as f64 / 150.0;
    assert!(acc > 0.8, "training accuracy {acc}");
    // the scores rank the predicted class first
    for (i, &c) in c0.iter().enumerate() {
        let row = &s0[i * 3..i * 3 + 3];
        let best = (0..3).fold(0, |b, k| if row[k] > row[b] { k } else { b });
        assert_eq!(best, c, "row {i} scores {row:?}");
    }
}

#[test]
fn svm_written_and_read_back_predicts_the_same_bits() {
    round_trip(ModelSpec::Svm(SvmParams::default()));
}

#[test]
fn mlp_written_and_read_back_predicts_the_same_bits() {
    round_trip(ModelSpec::Mlp(MlpParams {
        epochs: 50,
        ..MlpParams::default()
    }));
}

#[test]
fn a_newer_format_or_another_file_is_a_clear_error() {
    let d = data();
    let m = fit(
        &d,
        &ModelSpec::Svm(SvmParams::default()),
        TrainingInfo::default(),
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.engage-model");
    m.write(&path).unwrap();
    let mut bytes = std::fs::read(&path).unwrap();
    bytes[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    std::fs::write(&path, &bytes).unwrap();
    let e = TrainedModel::read(&path).unwrap_err().to_string();
    assert!(
        e.contains("format version 2") && e.contains("m.engage-model"),
        "{e}"
    );
    std::fs::write(&path, b"name,value\n").unwrap();
    let e = TrainedModel::read(&path).unwrap_err().to_string();
    assert!(e.contains("not an engage model"), "{e}");
    // a cut payload
    bytes[8..12].copy_from_slice(&FORMAT_VERSION.to_le_bytes());
    std::fs::write(&path, &bytes[..bytes.len() - 3]).unwrap();
    let e = TrainedModel::read(&path).unwrap_err().to_string();
    assert!(e.contains("cut short"), "{e}");
}

#[test]
fn tables_without_a_feature_or_from_another_catalogue_are_refused() {
    use crate::table::{Column, Table};
    let d = data();
    let m = fit(
        &d,
        &ModelSpec::Svm(SvmParams::default()),
        TrainingInfo::default(),
    )
    .unwrap();
    let mut t = Table::new();
    for j in 0..3 {
        t.push(&format!("f{j}"), Column::Num(vec![0.0; 2]));
    }
    t.source = "frames.parquet".into();
    let e = m.table_matrix(&t).unwrap_err().to_string();
    assert!(e.contains("\"f3\"") && e.contains("frames.parquet"), "{e}");
    t.push("f3", Column::Num(vec![1.0, 2.0]));
    assert_eq!(m.table_matrix(&t).unwrap().len(), 8);
    t.metadata.insert("catalogue_hash".into(), "0123".into());
    let e = m.table_matrix(&t).unwrap_err().to_string();
    assert!(e.contains("catalogue 0123"), "{e}");
}
