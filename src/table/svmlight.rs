//! The sparse text format of libsvm and SVMlight (`label index:value ...`, indices from 1),
//! so that a data set prepared for `svm-train` goes to `engage cv` as it is. The class is
//! the text column `label` (the label read as a number, so `+1` and `1` are one class); feature `i` is the number column `f{i}`, 0 where a row does
//! not list it, up to the largest index in the file. A `qid:` pair and `#` comments are
//! ignored. Errors name the file and line.

use std::path::Path;

use super::{Column, Table, TableError};

/// Reads a libsvm/SVMlight file.
pub fn read_svmlight(path: &Path) -> Result<Table, TableError> {
    let text = std::fs::read_to_string(path).map_err(|e| TableError::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    let bad = |line: usize, detail: String| TableError::Format {
        path: path.to_path_buf(),
        detail: format!("line {line}: {detail}"),
    };
    let mut labels = Vec::new();
    let mut rows: Vec<Vec<(usize, f64)>> = Vec::new();
    let mut width = 0;
    let mut lowest = usize::MAX;
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut parts = line.split_whitespace();
        let label = parts.next().unwrap_or_default();
        // libsvm reads labels as numbers: `+1`, `1` and `1.0` are one class
        let label = label
            .parse::<f64>()
            .map_err(|_| bad(n, format!("label {label:?} is not a number")))?;
        let mut row = Vec::new();
        let mut last = 0;
        for p in parts {
            let (k, v) = p
                .split_once(':')
                .ok_or_else(|| bad(n, format!("{p:?} is not index:value")))?;
            if k == "qid" {
                continue;
            }
            let idx: usize = k
                .parse()
                .map_err(|_| bad(n, format!("index {k:?} is not a non-negative integer")))?;
            if !row.is_empty() && idx <= last {
                return Err(bad(
                    n,
                    format!("index {idx} after {last}: indices must increase"),
                ));
            }
            last = idx;
            let v: f64 = v
                .parse()
                .map_err(|_| bad(n, format!("value {v:?} of index {idx} is not a number")))?;
            row.push((idx, v));
            width = width.max(idx + 1);
            lowest = lowest.min(idx);
        }
        labels.push(format!("{label}"));
        rows.push(row);
    }
    if rows.is_empty() {
        return Err(TableError::Format {
            path: path.to_path_buf(),
            detail: "no rows".into(),
        });
    }
    let first = if lowest == 0 { 0 } else { 1 };
    let mut cols = vec![vec![0.0; rows.len()]; width.saturating_sub(first)];
    for (r, row) in rows.iter().enumerate() {
        for &(idx, v) in row {
            cols[idx - first][r] = v;
        }
    }
    let mut t = Table::new();
    t.push("label", Column::Str(labels));
    for (i, c) in cols.into_iter().enumerate() {
        t.push(&format!("f{}", i + first), Column::Num(c));
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sparse_rows_fill_with_zero_and_errors_name_the_line() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("heart_scale");
        std::fs::write(
            &p,
            "+1 1:0.7 3:-1 # first\n-1 qid:3 2:0.5\n\n+1 1:1e-2 2:2 3:3\n",
        )
        .unwrap();
        let t = read_svmlight(&p).unwrap();
        assert_eq!(t.names, ["label", "f1", "f2", "f3"]);
        assert_eq!(t.texts("label").unwrap(), ["1", "-1", "1"]);
        assert_eq!(t.numbers("f1").unwrap(), [0.7, 0.0, 0.01]);
        assert_eq!(t.numbers("f3").unwrap(), [-1.0, 0.0, 3.0]);
        std::fs::write(&p, "1 1:0.5\n2 2:0.1 1:0.3\n").unwrap();
        let e = read_svmlight(&p).unwrap_err().to_string();
        assert!(
            e.contains("heart_scale") && e.contains("line 2") && e.contains("must increase"),
            "{e}"
        );
    }
}
