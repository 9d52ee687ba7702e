//! Reports: the paper's tables (Markdown, LaTeX, CSV) and figures (SVG, PNG).
//!
//! Figures are drawn once as SVG and rasterised to PNG with the DejaVu Sans font compiled
//! into engage, so a machine without fonts renders the same pictures.

pub mod cv;
pub mod figure;
pub mod kmeans;
pub mod table;

pub use figure::{svg_to_png, BarChart, LineChart, Series};
pub use table::ReportTable;

/// Why a report could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("{path}: {source}")]
    Io {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
    #[error("figure {name}: {detail}")]
    Figure { name: String, detail: String },
}
