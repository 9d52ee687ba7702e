//! Tables in and out: CSV, Parquet, Weka ARFF and libsvm files as named numeric or text
//! columns. Every command that takes `--input TABLE` reads through here; every Parquet
//! engage writes (frames, corpus, streams, truth) goes out through here.

mod arff;
mod cast;
mod mixed;
pub mod rows;
mod svmlight;

pub use arff::read_arff;
pub use mixed::MixedColumn;
pub use rows::{read_metadata, ParquetRows};
pub use svmlight::read_svmlight;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::{Array, ArrayRef, Float64Array, Int64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};

use cast::{arrow_cast_f64, arrow_cast_i64, arrow_cast_str};

/// A column of a [`Table`].
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Numbers; a missing value is NaN.
    Num(Vec<f64>),
    /// Integers (times, ids), kept exact.
    Int(Vec<i64>),
    Str(Vec<String>),
}

impl Column {
    pub fn len(&self) -> usize {
        match self {
            Column::Num(v) => v.len(),
            Column::Int(v) => v.len(),
            Column::Str(v) => v.len(),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Row `i` as text (numbers printed the shortest way that reads back).
    pub fn text(&self, i: usize) -> String {
        match self {
            Column::Num(v) => format!("{}", v[i]),
            Column::Int(v) => v[i].to_string(),
            Column::Str(v) => v[i].clone(),
        }
    }
}

/// A table that cannot be read or written, naming the file and where.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: {detail}")]
    Format { path: PathBuf, detail: String },
    #[error("{path}: no column {column:?} (columns: {available})")]
    MissingColumn {
        path: PathBuf,
        column: String,
        available: String,
    },
}

/// Named columns of equal length, plus key-value metadata (kept in Parquet footers).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub columns: Vec<Column>,
    pub metadata: BTreeMap<String, String>,
    /// Where the table was read from (for error messages).
    pub source: PathBuf,
}

impl Table {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn n_rows(&self) -> usize {
        self.columns.first().map_or(0, Column::len)
    }

    /// Appends a column; panics if its length differs from the others (a programming error).
    pub fn push(&mut self, name: &str, col: Column) {
        if let Some(first) = self.columns.first() {
            assert_eq!(
                first.len(),
                col.len(),
                "column {name} has a different length"
            );
        }
        self.names.push(name.to_string());
        self.columns.push(col);
    }

    pub fn column(&self, name: &str) -> Result<&Column, TableError> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| &self.columns[i])
            .ok_or_else(|| TableError::MissingColumn {
                path: self.source.clone(),
                column: name.to_string(),
                available: self.names.join(", "),
            })
    }

    /// A column as numbers (integers converted; text is an error).
    pub fn numbers(&self, name: &str) -> Result<Vec<f64>, TableError> {
        match self.column(name)? {
            Column::Num(v) => Ok(v.clone()),
            Column::Int(v) => Ok(v.iter().map(|&x| x as f64).collect()),
            Column::Str(_) => Err(TableError::Format {
                path: self.source.clone(),
                detail: format!("column {name:?} is text, not numbers"),
            }),
        }
    }

    /// A column as integers, exact for `Int` columns (robot-clock nanoseconds are too large
    /// for an exact f64); numbers are rounded.
    pub fn ints(&self, name: &str) -> Result<Vec<i64>, TableError> {
        match self.column(name)? {
            Column::Int(v) => Ok(v.clone()),
            _ => Ok(self
                .numbers(name)?
                .iter()
                .map(|&x| x.round() as i64)
                .collect()),
        }
    }

    /// A column as text (numbers printed).
    pub fn texts(&self, name: &str) -> Result<Vec<String>, TableError> {
        let c = self.column(name)?;
        Ok((0..c.len()).map(|i| c.text(i)).collect())
    }

    /// Reads a table: `.parquet`, `.csv`, `.tsv`, `.arff` (Weka) or `.svm`/`.libsvm`
    /// (libsvm) by extension; any other name by its content (ARFF when it opens with `%` or
    /// `@`, libsvm when its first row is `label index:value ...`, else CSV).
    pub fn read(path: &Path) -> Result<Self, TableError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        let mut t = match ext.as_str() {
            "parquet" | "pq" => read_parquet(path)?,
            "csv" | "txt" => read_csv(path, b',')?,
            "tsv" => read_csv(path, b'\t')?,
            "arff" => read_arff(path)?,
            "svm" | "libsvm" | "svmlight" => read_svmlight(path)?,
            _ => match sniff(path)? {
                Sniffed::Parquet => read_parquet(path)?,
                Sniffed::Arff => read_arff(path)?,
                Sniffed::Svmlight => read_svmlight(path)?,
                Sniffed::Csv => read_csv(path, b',')?,
            },
        };
        t.source = path.to_path_buf();
        Ok(t)
    }

    /// Writes Parquet (zstd), atomically, with the table's metadata in the footer.
    pub fn write_parquet(&self, path: &Path) -> Result<(), TableError> {
        let io = |e: std::io::Error| TableError::Io {
            path: path.to_path_buf(),
            source: e,
        };
        let fmt = |e: String| TableError::Format {
            path: path.to_path_buf(),
            detail: e,
        };
        let fields: Vec<Field> = self
            .names
            .iter()
            .zip(&self.columns)
            .map(|(n, c)| {
                let dt = match c {
                    Column::Num(_) => DataType::Float64,
                    Column::Int(_) => DataType::Int64,
                    Column::Str(_) => DataType::Utf8,
                };
                Field::new(n, dt, false)
            })
            .collect();
        let schema = Arc::new(Schema::new(fields));
        let arrays: Vec<ArrayRef> = self
            .columns
            .iter()
            .map(|c| -> ArrayRef {
                match c {
                    Column::Num(v) => Arc::new(Float64Array::from(v.clone())),
                    Column::Int(v) => Arc::new(Int64Array::from(v.clone())),
                    Column::Str(v) => Arc::new(StringArray::from(v.clone())),
                }
            })
            .collect();
        let batch = if arrays.is_empty() {
            RecordBatch::new_empty(schema.clone())
        } else {
            RecordBatch::try_new(schema.clone(), arrays).map_err(|e| fmt(e.to_string()))?
        };
        let kv: Vec<parquet::file::metadata::KeyValue> = self
            .metadata
            .iter()
            .map(|(k, v)| parquet::file::metadata::KeyValue::new(k.clone(), v.clone()))
            .collect();
        let props = rows::properties(Some(kv));
        let tmp = crate::fsio::temp_beside(path).map_err(io)?;
        {
            let file = tmp.as_file().try_clone().map_err(io)?;
            let mut w = parquet::arrow::ArrowWriter::try_new(file, schema, Some(props))
                .map_err(|e| fmt(e.to_string()))?;
            w.write(&batch).map_err(|e| fmt(e.to_string()))?;
            w.close().map_err(|e| fmt(e.to_string()))?;
        }
        crate::fsio::finish_atomic(tmp, path).map_err(io)
    }

    /// Writes CSV, atomically.
    pub fn write_csv(&self, path: &Path) -> Result<(), TableError> {
        let mut w = csv::Writer::from_writer(Vec::new());
        let err = |e: csv::Error| TableError::Format {
            path: path.to_path_buf(),
            detail: e.to_string(),
        };
        w.write_record(&self.names).map_err(err)?;
        for i in 0..self.n_rows() {
            w.write_record(self.columns.iter().map(|c| c.text(i)))
                .map_err(err)?;
        }
        let bytes = w.into_inner().map_err(|e| TableError::Format {
            path: path.to_path_buf(),
            detail: e.to_string(),
        })?;
        crate::fsio::write_bytes_atomic(path, &bytes).map_err(|e| TableError::Io {
            path: path.to_path_buf(),
            source: e,
        })
    }
}

enum Sniffed {
    Parquet,
    Arff,
    Svmlight,
    Csv,
}

/// The format of a table file without a known extension, from its first bytes.
fn sniff(path: &Path) -> Result<Sniffed, TableError> {
    use std::io::Read;
    let mut head = vec![0u8; 4096];
    let n = std::fs::File::open(path)
        .and_then(|mut f| f.read(&mut head))
        .map_err(|e| TableError::Io {
            path: path.to_path_buf(),
            source: e,
        })?;
    head.truncate(n);
    if head.starts_with(b"PAR1") {
        return Ok(Sniffed::Parquet);
    }
    let text = String::from_utf8_lossy(&head);
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or("");
    if first.starts_with('%') || first.starts_with('@') {
        return Ok(Sniffed::Arff);
    }
    let mut parts = first.split_whitespace();
    let svm = parts.next().is_some_and(|l| l.parse::<f64>().is_ok())
        && parts.next().is_some_and(|p| p.contains(':'));
    Ok(if svm { Sniffed::Svmlight } else { Sniffed::Csv })
}

fn read_csv(path: &Path, delimiter: u8) -> Result<Table, TableError> {
    let mut r = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .from_path(path)
        .map_err(|e| TableError::Format {
            path: path.to_path_buf(),
            detail: e.to_string(),
        })?;
    let names: Vec<String> = r
        .headers()
        .map_err(|e| TableError::Format {
            path: path.to_path_buf(),
            detail: format!("header: {e}"),
        })?
        .iter()
        .map(|s| s.trim().to_string())
        .collect();
    let mut raw: Vec<Vec<String>> = vec![Vec::new(); names.len()];
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| TableError::Format {
            path: path.to_path_buf(),
            detail: format!("line {}: {e}", i + 2),
        })?;
        if rec.len() != names.len() {
            return Err(TableError::Format {
                path: path.to_path_buf(),
                detail: format!(
                    "line {}: {} fields, header has {}",
                    i + 2,
                    rec.len(),
                    names.len()
                ),
            });
        }
        for (c, v) in rec.iter().enumerate() {
            raw[c].push(v.trim().to_string());
        }
    }
    let is_missing = |s: &str| {
        s.is_empty() || s.eq_ignore_ascii_case("nan") || s == "?" || s.eq_ignore_ascii_case("na")
    };
    let columns = raw
        .into_iter()
        .map(|vals| {
            let numeric = vals
                .iter()
                .all(|s| is_missing(s) || s.parse::<f64>().is_ok())
                && vals.iter().any(|s| !is_missing(s));
            if numeric {
                Column::Num(
                    vals.iter()
                        .map(|s| {
                            if is_missing(s) {
                                f64::NAN
                            } else {
                                s.parse().unwrap()
                            }
                        })
                        .collect(),
                )
            } else {
                Column::Str(vals)
            }
        })
        .collect();
    Ok(Table {
        names,
        columns,
        metadata: BTreeMap::new(),
        source: path.to_path_buf(),
    })
}

fn read_parquet(path: &Path) -> Result<Table, TableError> {
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
    let fmt = |e: String| TableError::Format {
        path: path.to_path_buf(),
        detail: e,
    };
    let file = std::fs::File::open(path).map_err(|e| TableError::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .map_err(|e| fmt(format!("not a readable Parquet file: {e}")))?;
    let mut metadata = BTreeMap::new();
    if let Some(kv) = builder.metadata().file_metadata().key_value_metadata() {
        for e in kv {
            if e.key != "ARROW:schema" {
                metadata.insert(e.key.clone(), e.value.clone().unwrap_or_default());
            }
        }
    }
    let schema = builder.schema().clone();
    let names: Vec<String> = schema.fields().iter().map(|f| f.name().clone()).collect();
    let mut columns: Vec<Column> = schema
        .fields()
        .iter()
        .map(|f| match f.data_type() {
            DataType::Utf8 | DataType::LargeUtf8 | DataType::Utf8View => Column::Str(Vec::new()),
            DataType::Int64
            | DataType::Int32
            | DataType::Int16
            | DataType::Int8
            | DataType::UInt32
            | DataType::UInt16
            | DataType::UInt8 => Column::Int(Vec::new()),
            _ => Column::Num(Vec::new()),
        })
        .collect();
    let reader = builder.build().map_err(|e| fmt(e.to_string()))?;
    for batch in reader {
        let batch = batch.map_err(|e| fmt(e.to_string()))?;
        for (c, col) in columns.iter_mut().enumerate() {
            let a = batch.column(c);
            let name = &names[c];
            match col {
                Column::Str(v) => {
                    let s = arrow_cast_str(a)
                        .ok_or_else(|| fmt(format!("column {name:?}: unsupported text type")))?;
                    v.extend(s);
                }
                Column::Int(v) => {
                    // read as integers: nanosecond times near 1.4e18 do not survive an f64
                    let row0 = v.len();
                    let x = arrow_cast_i64(a).map_err(|r| match r {
                        Some(r) => fmt(format!(
                            "column {name:?} row {}: missing value in a column of integers",
                            row0 + r + 1
                        )),
                        None => fmt(format!(
                            "column {name:?}: unsupported type {}",
                            a.data_type()
                        )),
                    })?;
                    v.extend(x);
                }
                Column::Num(v) => {
                    let x = arrow_cast_f64(a).ok_or_else(|| {
                        fmt(format!(
                            "column {name:?}: unsupported type {}",
                            a.data_type()
                        ))
                    })?;
                    v.extend(x);
                }
            }
        }
    }
    Ok(Table {
        names,
        columns,
        metadata,
        source: path.to_path_buf(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parquet_and_csv_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let mut t = Table::new();
        // robot-clock nanoseconds are kept to the nanosecond (an f64 holds them to 256 ns)
        t.push(
            "time",
            Column::Int(vec![
                1,
                1_400_032_400_019_750_112,
                1_400_032_400_053_083_445,
            ]),
        );
        t.push("x", Column::Num(vec![0.5, -1.25, 3.0]));
        t.push(
            "label",
            Column::Str(vec!["a".into(), "b".into(), "a".into()]),
        );
        t.metadata.insert("engage_version".into(), "0.1.0".into());
        let p = dir.path().join("t.parquet");
        t.write_parquet(&p).unwrap();
        let back = Table::read(&p).unwrap();
        assert_eq!(back.names, t.names);
        assert_eq!(back.columns, t.columns);
        assert_eq!(back.metadata.get("engage_version").unwrap(), "0.1.0");
        let c = dir.path().join("t.csv");
        t.write_csv(&c).unwrap();
        let back = Table::read(&c).unwrap();
        assert_eq!(back.numbers("x").unwrap(), vec![0.5, -1.25, 3.0]);
        assert_eq!(back.texts("label").unwrap(), vec!["a", "b", "a"]);
        let e = back.column("nope").unwrap_err().to_string();
        assert!(e.contains("t.csv") && e.contains("nope"), "{e}");
    }

    #[test]
    fn csv_errors_name_the_line() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.csv");
        std::fs::write(&p, "a,b\n1,2\n3\n").unwrap();
        let e = Table::read(&p).unwrap_err().to_string();
        assert!(e.contains("bad.csv") && e.contains("line 3"), "{e}");
    }
}

#[cfg(test)]
mod format_tests {
    use super::*;

    #[test]
    fn files_without_a_known_extension_are_read_by_content() {
        let dir = tempfile::tempdir().unwrap();
        let svm = dir.path().join("heart_scale");
        std::fs::write(&svm, "+1 1:0.7 2:1\n-1 2:-0.5\n").unwrap();
        let arff = dir.path().join("weather.data");
        std::fs::write(
            &arff,
            "@relation w\n@attribute t numeric\n@attribute play {yes,no}\n@data\n85,no\n",
        )
        .unwrap();
        let csv = dir.path().join("table.dat");
        std::fs::write(&csv, "a,label\n1,x\n2,y\n").unwrap();
        assert_eq!(Table::read(&svm).unwrap().names, ["label", "f1", "f2"]);
        assert_eq!(Table::read(&arff).unwrap().names, ["t", "play"]);
        let t = Table::read(&csv).unwrap();
        assert_eq!(t.numbers("a").unwrap(), [1.0, 2.0]);
        let mut p = Table::new();
        p.push("v", Column::Num(vec![0.5]));
        let pq = dir.path().join("frames.bin");
        p.write_parquet(&pq).unwrap();
        assert_eq!(Table::read(&pq).unwrap().numbers("v").unwrap(), [0.5]);
    }
}
