//! What a reproduction writes: tables (Markdown, LaTeX, CSV), figures (SVG, PNG), result
//! JSON, and the sections of REPORT.md, collected as the stages run and written at the end.

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::fsio::write_bytes_atomic;
use crate::report::{svg_to_png, ReportTable};

use super::ReproduceError;

/// A figure drawn as SVG.
pub struct Figure {
    pub name: String,
    pub svg: String,
}

/// One part of REPORT.md.
pub struct Section {
    pub title: String,
    /// Markdown paragraphs, tables and figure references, in order.
    pub body: String,
}

/// Everything a run produces, written by [`Output::write`].
#[derive(Default)]
pub struct Output {
    pub tables: Vec<ReportTable>,
    pub figures: Vec<Figure>,
    pub results: Vec<(String, serde_json::Value)>,
    pub sections: Vec<Section>,
}

impl Output {
    /// Adds a table and returns its Markdown rendering with links to the other formats.
    pub fn table(&mut self, t: ReportTable) -> String {
        let md = format!(
            "{}\n*{}* — [LaTeX](tables/{n}.tex), [CSV](tables/{n}.csv)\n",
            t.to_markdown(),
            t.caption,
            n = t.name
        );
        self.tables.push(t);
        md
    }

    /// Adds a figure and returns the Markdown that shows it.
    pub fn figure(&mut self, name: &str, caption: &str, svg: String) -> String {
        self.figures.push(Figure {
            name: name.into(),
            svg,
        });
        format!("![{caption}](figures/{name}.png)\n\n*{caption}* — [SVG](figures/{name}.svg)\n")
    }

    pub fn result<T: Serialize>(&mut self, name: &str, value: &T) {
        self.results.push((
            name.into(),
            serde_json::to_value(value).expect("results serialise"),
        ));
    }

    pub fn section(&mut self, title: &str, body: String) {
        self.sections.push(Section {
            title: title.into(),
            body,
        });
    }

    /// Writes every file under `dir`; REPORT.md last, so its presence means a complete run.
    pub fn write(
        &self,
        dir: &Path,
        preamble: &str,
        appendix: &str,
    ) -> Result<PathBuf, ReproduceError> {
        let io = |p: &Path, e: std::io::Error| ReproduceError::Io {
            path: p.to_path_buf(),
            source: e,
        };
        for t in &self.tables {
            for (ext, text) in [
                ("md", t.to_markdown()),
                ("tex", t.to_latex()),
                ("csv", t.to_csv()),
            ] {
                let p = dir.join("tables").join(format!("{}.{ext}", t.name));
                write_bytes_atomic(&p, text.as_bytes()).map_err(|e| io(&p, e))?;
            }
        }
        for f in &self.figures {
            let p = dir.join("figures").join(format!("{}.svg", f.name));
            write_bytes_atomic(&p, f.svg.as_bytes()).map_err(|e| io(&p, e))?;
            let png = svg_to_png(&f.svg)?;
            let p = dir.join("figures").join(format!("{}.png", f.name));
            write_bytes_atomic(&p, &png).map_err(|e| io(&p, e))?;
        }
        for (name, v) in &self.results {
            let p = dir.join("results").join(format!("{name}.json"));
            let text = serde_json::to_string_pretty(v).expect("json");
            write_bytes_atomic(&p, text.as_bytes()).map_err(|e| io(&p, e))?;
        }
        let mut md = String::from(preamble);
        for s in &self.sections {
            md.push_str(&format!("\n## {}\n\n{}\n", s.title, s.body));
        }
        md.push_str(appendix);
        let p = dir.join("REPORT.md");
        write_bytes_atomic(&p, md.as_bytes()).map_err(|e| io(&p, e))?;
        Ok(p)
    }
}

/// Two decimals, as the paper prints its scores.
pub fn f2(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.2}")
    } else {
        "–".into()
    }
}
