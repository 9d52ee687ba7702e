//! Feature selection and class-separation checks: minimum-redundancy maximum-relevance
//! ranking (Peng, Long & Ding 2005, in the MID/MIQ form of Peng's reference program and the
//! F-test/correlation FCD/FCQ form of Ding & Peng 2005), k-means clustering (k-means++
//! seeding, Hamerly-bounded Lloyd iterations) and the cluster/class separation measures
//! behind the paper's claim that `leave_interact` and `someone_around` do not separate.
//!
//! Inputs are plain columns of numbers and integer class codes, so any table works;
//! [`FeatureMatrix::from_table`] reads them from a [`Table`].
//!
//! ```
//! use engage::select::{rank, Method, MrmrParams};
//! let a = [0.0, 0.0, 1.0, 1.0, 0.0, 1.0];
//! let b = [5.0, 5.0, 5.0, 5.0, 5.0, 5.0];
//! let classes = [0, 0, 1, 1, 0, 1];
//! let r = rank(&[&a[..], &b[..]], &["a", "b"], &classes, Method::Mid, 2, &MrmrParams::discrete()).unwrap();
//! assert_eq!(r[0].name, "a");
//! assert!((r[0].relevance - 1.0).abs() < 1e-12); // one bit
//! ```

mod bitcount;
pub mod discretize;
pub mod ftest;
pub mod kmeans;
mod kmeans_seed;
pub mod mrmr;
pub mod mutual_info;
mod peng_sort;
pub mod separation;

use crate::table::{Column, Table, TableError};

pub use kmeans::{kmeans, KMeansParams, KMeansResult, Points};
pub use mrmr::{rank, Method, MrmrParams, Ranked};
pub use separation::{
    k_values, separation, separation_sweep, Measures, SeparationParams, SeparationRow,
};

/// Why a ranking or a clustering could not be computed; names the column, row or value.
#[derive(Debug, thiserror::Error)]
pub enum SelectError {
    #[error(transparent)]
    Table(#[from] TableError),
    #[error("{source_name}: column {column:?} row {row}: missing value (NaN); drop or fill missing rows first")]
    Missing {
        source_name: String,
        column: String,
        row: usize,
    },
    #[error("column {column:?} is text; only numeric columns can be features")]
    TextFeature { column: String },
    #[error("{what}: {got} values, expected {expected} (one per row)")]
    Length {
        what: String,
        got: usize,
        expected: usize,
    },
    #[error("no features given")]
    NoFeatures,
    #[error("no rows")]
    NoRows,
    #[error("{0} names for {1} feature columns")]
    Names(usize, usize),
    #[error("feature {column:?}: {states} distinct values after discretisation; at most 256 are supported (use a threshold or bin the column)")]
    TooManyStates { column: String, states: usize },
    #[error("class column {column:?}: {detail}")]
    Class { column: String, detail: String },
    #[error("k = {k} is larger than the number of distinct points ({distinct})")]
    TooFewPoints { k: usize, distinct: usize },
    #[error("invalid parameter {name} = {value}: {why}")]
    Param {
        name: &'static str,
        value: String,
        why: &'static str,
    },
}

/// Numeric feature columns, integer class codes and the class labels, read from a table.
#[derive(Debug, Clone, PartialEq)]
pub struct FeatureMatrix {
    pub names: Vec<String>,
    /// One vector per feature, all of length `classes.len()`.
    pub columns: Vec<Vec<f64>>,
    /// Class code of each row: an index into `labels`.
    pub classes: Vec<usize>,
    /// Class labels in code order: numeric labels sorted numerically, text labels sorted
    /// lexicographically.
    pub labels: Vec<String>,
}

impl FeatureMatrix {
    /// Reads `class` and the feature columns (`features`, or every numeric column except
    /// the class when `None`) from `table`. A NaN anywhere is an error naming its column
    /// and row (0-based data row).
    pub fn from_table(
        table: &Table,
        class: &str,
        features: Option<&[String]>,
    ) -> Result<Self, SelectError> {
        let class_col = table.column(class)?;
        let names: Vec<String> = match features {
            Some(f) => f.to_vec(),
            None => table
                .names
                .iter()
                .zip(&table.columns)
                .filter(|(n, c)| n.as_str() != class && !matches!(c, Column::Str(_)))
                .map(|(n, _)| n.clone())
                .collect(),
        };
        if names.is_empty() {
            return Err(SelectError::NoFeatures);
        }
        let source_name = table.source.display().to_string();
        let mut columns = Vec::with_capacity(names.len());
        for n in &names {
            if matches!(table.column(n)?, Column::Str(_)) {
                return Err(SelectError::TextFeature { column: n.clone() });
            }
            let v = table.numbers(n)?;
            if let Some(row) = v.iter().position(|x| x.is_nan()) {
                return Err(SelectError::Missing {
                    source_name,
                    column: n.clone(),
                    row,
                });
            }
            columns.push(v);
        }
        let (classes, labels) = class_codes(class_col).map_err(|detail| SelectError::Class {
            column: class.into(),
            detail,
        })?;
        Ok(Self {
            names,
            columns,
            classes,
            labels,
        })
    }

    /// Borrowed column slices, in the shape [`rank`] takes.
    pub fn column_refs(&self) -> Vec<&[f64]> {
        self.columns.iter().map(Vec::as_slice).collect()
    }

    /// Keeps only the rows whose class label is in `keep`, renumbering the classes in the
    /// order of `keep`. An unknown label is an error listing the known ones.
    pub fn only_classes(&self, keep: &[String]) -> Result<Self, SelectError> {
        let mut map = vec![usize::MAX; self.labels.len()];
        for (new, l) in keep.iter().enumerate() {
            let old =
                self.labels
                    .iter()
                    .position(|x| x == l)
                    .ok_or_else(|| SelectError::Class {
                        column: l.clone(),
                        detail: format!("no class {l:?} (classes: {})", self.labels.join(", ")),
                    })?;
            map[old] = new;
        }
        let rows: Vec<usize> = (0..self.classes.len())
            .filter(|&r| map[self.classes[r]] != usize::MAX)
            .collect();
        Ok(Self {
            names: self.names.clone(),
            columns: self
                .columns
                .iter()
                .map(|c| rows.iter().map(|&r| c[r]).collect())
                .collect(),
            classes: rows.iter().map(|&r| map[self.classes[r]]).collect(),
            labels: keep.to_vec(),
        })
    }
}

/// Class codes for a column: distinct values sorted (numerically for numbers).
fn class_codes(col: &Column) -> Result<(Vec<usize>, Vec<String>), String> {
    match col {
        Column::Str(v) => {
            if let Some(r) = v.iter().position(|s| s.is_empty()) {
                return Err(format!("row {r}: missing label"));
            }
            let mut labels: Vec<String> = v.to_vec();
            labels.sort();
            labels.dedup();
            let codes = v
                .iter()
                .map(|s| labels.binary_search(s).expect("label present"))
                .collect();
            Ok((codes, labels))
        }
        Column::Int(v) => {
            let mut d: Vec<i64> = v.clone();
            d.sort_unstable();
            d.dedup();
            Ok((
                v.iter()
                    .map(|x| d.binary_search(x).expect("present"))
                    .collect(),
                d.iter().map(i64::to_string).collect(),
            ))
        }
        Column::Num(v) => {
            if let Some(r) = v.iter().position(|x| x.is_nan()) {
                return Err(format!("row {r}: missing value (NaN)"));
            }
            let mut d: Vec<f64> = v.clone();
            d.sort_by(f64::total_cmp);
            d.dedup();
            let codes = v
                .iter()
                .map(|x| d.binary_search_by(|p| p.total_cmp(x)).expect("present"))
                .collect();
            Ok((codes, d.iter().map(|x| format!("{x}")).collect()))
        }
    }
}

/// Checks that every column has `n` rows and no NaN; used by the library entry points.
pub(crate) fn check_columns(
    columns: &[&[f64]],
    names: &[String],
    n: usize,
) -> Result<(), SelectError> {
    if columns.is_empty() {
        return Err(SelectError::NoFeatures);
    }
    if n == 0 {
        return Err(SelectError::NoRows);
    }
    if names.len() != columns.len() {
        return Err(SelectError::Names(names.len(), columns.len()));
    }
    for (c, name) in columns.iter().zip(names) {
        if c.len() != n {
            return Err(SelectError::Length {
                what: format!("feature {name:?}"),
                got: c.len(),
                expected: n,
            });
        }
        if let Some(row) = c.iter().position(|x| x.is_nan()) {
            return Err(SelectError::Missing {
                source_name: "input".into(),
                column: name.clone(),
                row,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod reference_tests;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_features_and_classes_from_a_table() {
        let mut t = Table::new();
        t.push("x", Column::Num(vec![1.0, 2.0, 3.0]));
        t.push("n", Column::Int(vec![4, 5, 6]));
        t.push(
            "label",
            Column::Str(vec!["b".into(), "a".into(), "b".into()]),
        );
        let m = FeatureMatrix::from_table(&t, "label", None).unwrap();
        assert_eq!(m.names, vec!["x", "n"]);
        assert_eq!(m.classes, vec![1, 0, 1]);
        assert_eq!(m.labels, vec!["a", "b"]);
        let only = m.only_classes(&["b".to_string()]).unwrap();
        assert_eq!(only.columns[0], vec![1.0, 3.0]);
        assert_eq!(only.classes, vec![0, 0]);
        assert!(m
            .only_classes(&["zz".to_string()])
            .unwrap_err()
            .to_string()
            .contains("zz"));
    }

    #[test]
    fn missing_values_and_columns_are_named() {
        let mut t = Table::new();
        t.source = "corpus.csv".into();
        t.push("x", Column::Num(vec![1.0, f64::NAN, 3.0]));
        t.push("label", Column::Int(vec![0, 1, 0]));
        let e = FeatureMatrix::from_table(&t, "label", None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("\"x\"") && e.contains("row 1") && e.contains("corpus.csv"),
            "{e}"
        );
        let e = FeatureMatrix::from_table(&t, "class", None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("class") && e.contains("label"), "{e}");
    }
}
