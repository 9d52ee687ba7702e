//! A classification dataset: a dense row-major feature matrix, class indices, class and
//! feature names, optional group ids (session or participant), built from a [`Table`]
//! with errors that name the column and row.

use std::collections::BTreeMap;

use crate::table::{Column, Table};

use super::LearnError;

/// Rows of features with one class each.
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    /// Row-major `n_rows x n_cols`.
    pub x: Vec<f64>,
    pub n_rows: usize,
    pub n_cols: usize,
    /// Class index of each row, into `classes`.
    pub y: Vec<usize>,
    /// Class names, sorted (as scikit-learn's label encoder orders them).
    pub classes: Vec<String>,
    /// Feature names, in column order.
    pub features: Vec<String>,
    /// Group of each row (session or participant), for grouped folds.
    pub groups: Option<Vec<String>>,
}

impl Dataset {
    /// Builds a dataset from `table`. Without `feature_columns`, every floating-point column
    /// except the class and group columns is a feature (integer columns hold ids and times).
    /// Errors: a missing column, a text feature, a NaN or infinite value (naming column and
    /// row), an empty feature set, no rows, a single class.
    pub fn from_table(
        table: &Table,
        class_column: &str,
        feature_columns: Option<&[String]>,
        group_column: Option<&str>,
    ) -> Result<Self, LearnError> {
        let labels = table.texts(class_column)?;
        let names: Vec<String> = match feature_columns {
            Some(f) => f.to_vec(),
            None => table
                .names
                .iter()
                .zip(&table.columns)
                .filter(|(n, c)| {
                    matches!(c, Column::Num(_))
                        && n.as_str() != class_column
                        && Some(n.as_str()) != group_column
                })
                .map(|(n, _)| n.clone())
                .collect(),
        };
        if names.is_empty() {
            return Err(LearnError::EmptyFeatures);
        }
        let n_rows = table.n_rows();
        if n_rows == 0 {
            return Err(LearnError::NoRows);
        }
        let n_cols = names.len();
        let mut x = vec![0.0; n_rows * n_cols];
        for (j, name) in names.iter().enumerate() {
            let col = match table.column(name)? {
                Column::Str(_) => {
                    return Err(LearnError::TextFeature {
                        source_path: table.source.clone(),
                        column: name.clone(),
                    })
                }
                _ => table.numbers(name)?,
            };
            for (i, v) in col.into_iter().enumerate() {
                if !v.is_finite() {
                    return Err(LearnError::NonFinite {
                        source_path: table.source.clone(),
                        column: name.clone(),
                        row: i,
                        value: v,
                    });
                }
                x[i * n_cols + j] = v;
            }
        }
        let groups = group_column.map(|g| table.texts(g)).transpose()?;
        let (classes, y) = encode(&labels);
        let d = Dataset {
            x,
            n_rows,
            n_cols,
            y,
            classes,
            features: names,
            groups,
        };
        d.check_classes()?;
        Ok(d)
    }

    /// Builds a dataset from parts, checking shapes and values.
    pub fn new(
        x: Vec<f64>,
        n_cols: usize,
        labels: &[String],
        features: Vec<String>,
        groups: Option<Vec<String>>,
    ) -> Result<Self, LearnError> {
        if n_cols == 0 || features.len() != n_cols {
            return Err(LearnError::EmptyFeatures);
        }
        let n_rows = labels.len();
        if n_rows == 0 {
            return Err(LearnError::NoRows);
        }
        if x.len() != n_rows * n_cols {
            return Err(super::bad(
                "x",
                x.len(),
                format!("expected {n_rows} x {n_cols} values"),
            ));
        }
        if let Some(p) = x.iter().position(|v| !v.is_finite()) {
            return Err(LearnError::NonFinite {
                source_path: Default::default(),
                column: features[p % n_cols].clone(),
                row: p / n_cols,
                value: x[p],
            });
        }
        let (classes, y) = encode(labels);
        let d = Dataset {
            x,
            n_rows,
            n_cols,
            y,
            classes,
            features,
            groups,
        };
        d.check_classes()?;
        Ok(d)
    }

    fn check_classes(&self) -> Result<(), LearnError> {
        if self.classes.len() < 2 {
            return Err(LearnError::SingleClass {
                class: self.classes.first().cloned().unwrap_or_default(),
            });
        }
        Ok(())
    }

    /// Errors when a class has fewer rows than `k` folds.
    pub fn check_folds(&self, k: usize) -> Result<(), LearnError> {
        // The smallest class names the problem.
        let counts = self.class_counts();
        match (0..counts.len()).min_by_key(|&c| counts[c]) {
            Some(c) if counts[c] < k => Err(LearnError::TooFewFrames {
                class: self.classes[c].clone(),
                count: counts[c],
                folds: k,
            }),
            _ => Ok(()),
        }
    }

    pub fn row(&self, i: usize) -> &[f64] {
        &self.x[i * self.n_cols..(i + 1) * self.n_cols]
    }

    pub fn n_classes(&self) -> usize {
        self.classes.len()
    }

    /// Rows per class, in class order.
    pub fn class_counts(&self) -> Vec<usize> {
        let mut c = vec![0; self.classes.len()];
        for &y in &self.y {
            c[y] += 1;
        }
        c
    }

    /// The rows `idx` as a matrix (class names kept, so indices stay comparable).
    pub fn take_x(&self, idx: &[usize]) -> Vec<f64> {
        let mut out = Vec::with_capacity(idx.len() * self.n_cols);
        for &i in idx {
            out.extend_from_slice(self.row(i));
        }
        out
    }

    pub fn take_y(&self, idx: &[usize]) -> Vec<usize> {
        idx.iter().map(|&i| self.y[i]).collect()
    }

    /// Relabels rows by class name; rows mapped to `None` are dropped. Classes are
    /// re-encoded (sorted); errors when fewer than two remain.
    pub fn relabel(&self, map: impl Fn(&str) -> Option<String>) -> Result<Self, LearnError> {
        let mut keep = Vec::new();
        let mut labels = Vec::new();
        for i in 0..self.n_rows {
            if let Some(l) = map(&self.classes[self.y[i]]) {
                keep.push(i);
                labels.push(l);
            }
        }
        if keep.is_empty() {
            return Err(LearnError::NoRows);
        }
        let groups = self
            .groups
            .as_ref()
            .map(|g| keep.iter().map(|&i| g[i].clone()).collect());
        Dataset::new(
            self.take_x(&keep),
            self.n_cols,
            &labels,
            self.features.clone(),
            groups,
        )
    }
}

/// Sorted class names and each label's index.
fn encode(labels: &[String]) -> (Vec<String>, Vec<usize>) {
    let mut index: BTreeMap<&str, usize> = labels.iter().map(|l| (l.as_str(), 0)).collect();
    for (i, v) in index.values_mut().enumerate() {
        *v = i;
    }
    let classes = index.keys().map(|s| s.to_string()).collect();
    let y = labels.iter().map(|l| index[l.as_str()]).collect();
    (classes, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> Table {
        let mut t = Table::new();
        t.push("a", Column::Num(vec![1.0, 2.0, 3.0, 4.0]));
        t.push("b", Column::Num(vec![0.5, 0.5, 0.5, 0.5]));
        t.push("time_nanos", Column::Int(vec![0, 1, 2, 3]));
        t.push(
            "label",
            Column::Str(vec!["z".into(), "y".into(), "z".into(), "y".into()]),
        );
        t.push(
            "session",
            Column::Str(vec!["s1".into(), "s1".into(), "s2".into(), "s2".into()]),
        );
        t.source = "t.csv".into();
        t
    }

    #[test]
    fn builds_with_sorted_classes_and_default_features() {
        let d = Dataset::from_table(&table(), "label", None, Some("session")).unwrap();
        assert_eq!(d.features, ["a", "b"]);
        assert_eq!(d.classes, ["y", "z"]);
        assert_eq!(d.y, [1, 0, 1, 0]);
        assert_eq!(d.row(2), [3.0, 0.5]);
        assert_eq!(d.groups.as_ref().unwrap()[2], "s2");
        assert_eq!(d.class_counts(), [2, 2]);
    }

    #[test]
    fn bad_inputs_are_clear_errors() {
        let mut t = table();
        let e = Dataset::from_table(&t, "nope", None, None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("nope"), "{e}");
        let e = Dataset::from_table(&t, "label", Some(&["a".into(), "zz".into()]), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("zz"), "{e}");
        let e = Dataset::from_table(&t, "label", Some(&[]), None).unwrap_err();
        assert!(matches!(e, LearnError::EmptyFeatures));
        let e = Dataset::from_table(&t, "label", Some(&["session".into()]), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("session") && e.contains("text"), "{e}");
        t.columns[1] = Column::Num(vec![0.5, f64::NAN, 0.5, 0.5]);
        let e = Dataset::from_table(&t, "label", None, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("\"b\"") && e.contains("row 1") && e.contains("NaN"),
            "{e}"
        );
        t.columns[1] = Column::Num(vec![0.5, 0.5, f64::INFINITY, 0.5]);
        let e = Dataset::from_table(&t, "label", None, None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("row 2") && e.contains("inf"), "{e}");
        t.columns[3] = Column::Str(vec!["z".into(); 4]);
        t.columns[1] = Column::Num(vec![0.5; 4]);
        let e = Dataset::from_table(&t, "label", None, None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("only one class") && e.contains("\"z\""), "{e}");
        let d = Dataset::from_table(&table(), "label", None, None).unwrap();
        let e = d.check_folds(3).unwrap_err().to_string();
        assert!(
            e.contains("\"y\"") && e.contains("2 frames") && e.contains("3 folds"),
            "{e}"
        );
    }

    #[test]
    fn relabel_drops_and_merges() {
        let d = Dataset::from_table(&table(), "label", None, Some("session")).unwrap();
        let e = d
            .relabel(|c| (c == "z").then(|| c.to_string()))
            .unwrap_err();
        assert!(matches!(e, LearnError::SingleClass { .. }));
        let r = d
            .relabel(|c| Some(if c == "z" { "a".into() } else { c.to_string() }))
            .unwrap();
        assert_eq!(r.classes, ["a", "y"]);
        assert_eq!(r.y, [0, 1, 0, 1]);
    }
}
