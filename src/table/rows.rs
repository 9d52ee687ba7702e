//! Parquet written row by row: rows are buffered in batches of [`BATCH_ROWS`] and encoded
//! into the file's row group as they come (compressed pages, not the rows, are what the
//! writer holds), the key-value metadata is added at the end, and the file appears under its
//! name only when complete. A table written this way is byte for byte the file
//! [`Table::write_parquet`](super::Table::write_parquet) writes for the same rows.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::{ArrayRef, Float64Array, Int64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::arrow_writer::ArrowWriterOptions;
use parquet::arrow::ArrowWriter;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;

use super::TableError;

/// Rows per encoded batch (the Arrow writer's own mini-batch size, so that pages split
/// where they split for a whole table).
pub const BATCH_ROWS: usize = 1024;

/// The type of a column of a [`ParquetRows`] file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Num,
    Int,
    Str,
}

/// One value of a row.
#[derive(Debug, Clone, PartialEq)]
pub enum Value<'a> {
    Num(f64),
    Int(i64),
    Str(&'a str),
}

enum Buf {
    Num(Vec<f64>),
    Int(Vec<i64>),
    Str(Vec<String>),
}

/// A Parquet file being written row by row (zstd, like every Parquet engage writes).
pub struct ParquetRows {
    path: PathBuf,
    schema: Arc<Schema>,
    bufs: Vec<Buf>,
    buffered: usize,
    rows: usize,
    tmp: tempfile::NamedTempFile,
    writer: ArrowWriter<std::fs::File>,
}

impl ParquetRows {
    /// Starts `path` (a temporary file beside it until [`Self::finish`]).
    pub fn create(path: &Path, columns: &[(String, Kind)]) -> Result<Self, TableError> {
        let fields: Vec<Field> = columns
            .iter()
            .map(|(n, k)| {
                let dt = match k {
                    Kind::Num => DataType::Float64,
                    Kind::Int => DataType::Int64,
                    Kind::Str => DataType::Utf8,
                };
                Field::new(n, dt, false)
            })
            .collect();
        let schema = Arc::new(Schema::new(fields));
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| io(path, e))?;
        }
        let tmp = crate::fsio::temp_beside(path).map_err(|e| io(path, e))?;
        let file = tmp.as_file().try_clone().map_err(|e| io(path, e))?;
        let options = ArrowWriterOptions::new()
            .with_properties(properties(None))
            .with_skip_arrow_metadata(true);
        let writer = ArrowWriter::try_new_with_options(file, schema.clone(), options)
            .map_err(|e| fmt(path, e.to_string()))?;
        Ok(Self {
            path: path.to_path_buf(),
            schema,
            bufs: columns
                .iter()
                .map(|(_, k)| match k {
                    Kind::Num => Buf::Num(Vec::new()),
                    Kind::Int => Buf::Int(Vec::new()),
                    Kind::Str => Buf::Str(Vec::new()),
                })
                .collect(),
            buffered: 0,
            rows: 0,
            tmp,
            writer,
        })
    }

    /// Rows written so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Appends one row; values in column order, of the columns' kinds.
    pub fn push(&mut self, row: &[Value]) -> Result<(), TableError> {
        if row.len() != self.bufs.len() {
            return Err(fmt(
                &self.path,
                format!(
                    "row of {} values for {} columns",
                    row.len(),
                    self.bufs.len()
                ),
            ));
        }
        for (b, v) in self.bufs.iter_mut().zip(row) {
            match (b, v) {
                (Buf::Num(b), Value::Num(x)) => b.push(*x),
                (Buf::Int(b), Value::Int(x)) => b.push(*x),
                (Buf::Str(b), Value::Str(x)) => b.push(x.to_string()),
                _ => return Err(fmt(&self.path, "value of the wrong type".into())),
            }
        }
        self.buffered += 1;
        self.rows += 1;
        if self.buffered == BATCH_ROWS {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), TableError> {
        if self.buffered == 0 {
            return Ok(());
        }
        let arrays: Vec<ArrayRef> = self
            .bufs
            .iter_mut()
            .map(|b| -> ArrayRef {
                match b {
                    Buf::Num(v) => Arc::new(Float64Array::from(std::mem::take(v))),
                    Buf::Int(v) => Arc::new(Int64Array::from(std::mem::take(v))),
                    Buf::Str(v) => Arc::new(StringArray::from(std::mem::take(v))),
                }
            })
            .collect();
        let batch = RecordBatch::try_new(self.schema.clone(), arrays)
            .map_err(|e| fmt(&self.path, e.to_string()))?;
        self.writer
            .write(&batch)
            .map_err(|e| fmt(&self.path, e.to_string()))?;
        self.buffered = 0;
        Ok(())
    }

    /// Writes the remaining rows and `metadata`, and renames the file into place.
    pub fn finish(mut self, metadata: &BTreeMap<String, String>) -> Result<(), TableError> {
        self.flush()?;
        if self.rows == 0 {
            // an empty table is one empty batch, as Table::write_parquet writes it
            let empty = RecordBatch::new_empty(self.schema.clone());
            self.writer
                .write(&empty)
                .map_err(|e| fmt(&self.path, e.to_string()))?;
        }
        for (k, v) in metadata {
            self.writer
                .append_key_value_metadata(KeyValue::new(k.clone(), v.clone()));
        }
        // the Arrow schema goes last, where the writer puts it after properties' metadata
        let mut with_schema = properties(None);
        parquet::arrow::add_encoded_arrow_schema_to_metadata(&self.schema, &mut with_schema);
        for kv in with_schema
            .key_value_metadata()
            .cloned()
            .unwrap_or_default()
        {
            self.writer.append_key_value_metadata(kv);
        }
        self.writer
            .close()
            .map_err(|e| fmt(&self.path, e.to_string()))?;
        crate::fsio::finish_atomic(self.tmp, &self.path).map_err(|e| io(&self.path, e))
    }
}

/// The writer properties of every Parquet engage writes.
pub(super) fn properties(kv: Option<Vec<KeyValue>>) -> WriterProperties {
    WriterProperties::builder()
        .set_compression(parquet::basic::Compression::ZSTD(Default::default()))
        .set_key_value_metadata(kv)
        .set_created_by(concat!("engage ", env!("CARGO_PKG_VERSION")).to_string())
        .build()
}

fn io(path: &Path, source: std::io::Error) -> TableError {
    TableError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn fmt(path: &Path, detail: String) -> TableError {
    TableError::Format {
        path: path.to_path_buf(),
        detail,
    }
}

/// The key-value metadata of a Parquet file (without reading its rows).
pub fn read_metadata(path: &Path) -> Result<BTreeMap<String, String>, TableError> {
    let file = std::fs::File::open(path).map_err(|e| io(path, e))?;
    let reader = parquet::file::reader::SerializedFileReader::new(file)
        .map_err(|e| fmt(path, format!("not a readable Parquet file: {e}")))?;
    use parquet::file::reader::FileReader;
    let mut out = BTreeMap::new();
    if let Some(kv) = reader.metadata().file_metadata().key_value_metadata() {
        for e in kv.iter().filter(|e| e.key != "ARROW:schema") {
            out.insert(e.key.clone(), e.value.clone().unwrap_or_default());
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Column, Table};

    #[test]
    fn rows_written_one_by_one_give_the_whole_table_file() {
        let dir = tempfile::tempdir().unwrap();
        let n = 2 * BATCH_ROWS + 300;
        let mut t = Table::new();
        t.push("session", Column::Str(vec!["p01".into(); n]));
        t.push(
            "time_nanos",
            Column::Int((0..n as i64).map(|i| i * 80).collect()),
        );
        for c in 0..5 {
            let v = (0..n).map(|i| ((i * (c + 3)) % 17) as f64 * 0.25).collect();
            t.push(&format!("f{c}"), Column::Num(v));
        }
        t.metadata.insert("session".into(), "p01".into());
        t.metadata.insert("skipped.laser".into(), "3".into());
        let whole = dir.path().join("whole.parquet");
        t.write_parquet(&whole).unwrap();
        let mut cols = vec![
            ("session".to_string(), Kind::Str),
            ("time_nanos".to_string(), Kind::Int),
        ];
        cols.extend((0..5).map(|c| (format!("f{c}"), Kind::Num)));
        let by_row = dir.path().join("rows.parquet");
        let mut w = ParquetRows::create(&by_row, &cols).unwrap();
        assert!(!by_row.exists(), "the file appears only when complete");
        for i in 0..n {
            let mut row = vec![Value::Str("p01"), Value::Int(i as i64 * 80)];
            for c in 0..5 {
                row.push(Value::Num(((i * (c + 3)) % 17) as f64 * 0.25));
            }
            w.push(&row).unwrap();
        }
        assert_eq!(w.rows(), n);
        w.finish(&t.metadata).unwrap();
        assert_eq!(
            std::fs::read(&whole).unwrap(),
            std::fs::read(&by_row).unwrap()
        );
        assert_eq!(read_metadata(&by_row).unwrap(), t.metadata);
    }
}
