//! A report table rendered three ways: Markdown for REPORT.md, LaTeX in the paper's layout
//! (the `will_interact` row highlighted with `\cellcolor{yellow}`), CSV for other tools.

/// A table of text cells with an optional highlighted row set.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReportTable {
    /// Short name, used for file names (`svm_5class`).
    pub name: String,
    pub caption: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    /// Row indices drawn highlighted (LaTeX `\cellcolor{yellow}`, Markdown bold).
    pub highlight: Vec<usize>,
    /// Optional group header spanning all columns above a row index (LaTeX `\multicolumn`).
    pub groups: Vec<(usize, String)>,
}

fn latex_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '_' | '%' | '&' | '#' | '$' | '{' | '}' => {
                o.push('\\');
                o.push(c);
            }
            '\\' => o.push_str("\\textbackslash{}"),
            '~' => o.push_str("\\textasciitilde{}"),
            '^' => o.push_str("\\textasciicircum{}"),
            '±' => o.push_str("$\\pm$"),
            '≥' => o.push_str("$\\geq$"),
            '≤' => o.push_str("$\\leq$"),
            '×' => o.push_str("$\\times$"),
            '→' => o.push_str("$\\rightarrow$"),
            '…' => o.push_str("\\ldots{}"),
            '–' => o.push_str("--"),
            '—' => o.push_str("---"),
            'κ' => o.push_str("$\\kappa$"),
            _ => o.push(c),
        }
    }
    o
}

impl ReportTable {
    pub fn new(name: &str, caption: &str, header: &[&str]) -> Self {
        Self {
            name: name.into(),
            caption: caption.into(),
            header: header.iter().map(|s| s.to_string()).collect(),
            ..Default::default()
        }
    }

    pub fn push_row(&mut self, cells: Vec<String>) {
        debug_assert_eq!(cells.len(), self.header.len());
        self.rows.push(cells);
    }

    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        s.push_str(&format!("| {} |\n", self.header.join(" | ")));
        s.push_str(&format!(
            "|{}\n",
            self.header.iter().map(|_| "---|").collect::<String>()
        ));
        for (i, r) in self.rows.iter().enumerate() {
            if let Some((_, g)) = self.groups.iter().find(|(at, _)| *at == i) {
                s.push_str(&format!(
                    "| *{}* |{}\n",
                    g,
                    " |".repeat(self.header.len() - 1)
                ));
            }
            let cells: Vec<String> = if self.highlight.contains(&i) {
                r.iter().map(|c| format!("**{c}**")).collect()
            } else {
                r.clone()
            };
            s.push_str(&format!("| {} |\n", cells.join(" | ")));
        }
        s
    }

    /// A `table` float with a `tabular`; needs `\usepackage[table]{xcolor}`.
    pub fn to_latex(&self) -> String {
        let ncol = self.header.len();
        let mut s = String::new();
        s.push_str("% requires \\usepackage[table]{xcolor}\n");
        s.push_str("\\begin{table}[htbp]\n\\centering\n");
        s.push_str(&format!("\\caption{{{}}}\n", latex_escape(&self.caption)));
        s.push_str(&format!(
            "\\label{{tab:{}}}\n",
            latex_escape(&self.name).replace('\\', "")
        ));
        s.push_str(&format!(
            "\\begin{{tabular}}{{{}}}\n\\hline\n",
            vec!["c"; ncol].join(" ")
        ));
        let head: Vec<String> = self.header.iter().map(|h| latex_escape(h)).collect();
        s.push_str(&format!("{} \\\\ \\hline\n", head.join(" & ")));
        for (i, r) in self.rows.iter().enumerate() {
            if let Some((_, g)) = self.groups.iter().find(|(at, _)| *at == i) {
                s.push_str(&format!(
                    "\\multicolumn{{{ncol}}}{{c}}{{\\textbf{{{}}}}} \\\\ \\hline\n",
                    latex_escape(g)
                ));
            }
            let cells: Vec<String> = r
                .iter()
                .map(|c| {
                    let e = latex_escape(c);
                    if self.highlight.contains(&i) {
                        format!("\\cellcolor{{yellow}}{e}")
                    } else {
                        e
                    }
                })
                .collect();
            s.push_str(&format!("{} \\\\\n", cells.join(" & ")));
        }
        s.push_str("\\hline\n\\end{tabular}\n\\end{table}\n");
        s
    }

    pub fn to_csv(&self) -> String {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&self.header).expect("in-memory csv");
        for r in &self.rows {
            w.write_record(r).expect("in-memory csv");
        }
        String::from_utf8(w.into_inner().expect("in-memory csv")).expect("utf-8")
    }
}

/// A structural problem of LaTeX text ([`check_latex`]); lines count from 1.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LatexError {
    #[error("unbalanced '}}' at character {at}")]
    UnbalancedClose { at: usize },
    #[error("{count} unclosed '{{'")]
    Unclosed { count: i64 },
    #[error("line {line}: unterminated \\{command}")]
    Unterminated { line: usize, command: &'static str },
    #[error("line {line}: \\end{{{env}}} closes {open:?}")]
    Mismatched {
        line: usize,
        env: String,
        open: Option<String>,
    },
    #[error("line {line}: {cells} cells, the tabular has {columns} columns")]
    Cells {
        line: usize,
        cells: usize,
        columns: usize,
    },
    #[error("\\begin{{{env}}} is never closed")]
    NeverClosed { env: String },
}

/// Checks that LaTeX text is structurally sound: balanced braces (ignoring escaped ones),
/// matching `\begin{..}`/`\end{..}`, and in each `tabular` every row has as many cells as
/// the column specification. Returns the first problem found.
pub fn check_latex(text: &str) -> Result<(), LatexError> {
    let mut depth: i64 = 0;
    let mut prev = '\0';
    for (i, c) in text.chars().enumerate() {
        if prev != '\\' {
            if c == '{' {
                depth += 1;
            } else if c == '}' {
                depth -= 1;
                if depth < 0 {
                    return Err(LatexError::UnbalancedClose { at: i });
                }
            }
        }
        prev = if prev == '\\' && c == '\\' { '\0' } else { c };
    }
    if depth != 0 {
        return Err(LatexError::Unclosed { count: depth });
    }
    let mut stack: Vec<String> = Vec::new();
    let mut ncols: Option<usize> = None;
    for (ln, line) in text.lines().enumerate() {
        let line = line.split('%').next().unwrap_or("");
        let mut rest = line;
        while let Some(p) = rest.find("\\begin{") {
            let after = &rest[p + 7..];
            let end = after.find('}').ok_or(LatexError::Unterminated {
                line: ln + 1,
                command: "begin",
            })?;
            let env = &after[..end];
            if env == "tabular" {
                let spec = after[end + 1..].trim_start_matches('{');
                let spec = spec.split('}').next().unwrap_or("");
                ncols = Some(
                    spec.chars()
                        .filter(|c| matches!(c, 'c' | 'l' | 'r' | 'p'))
                        .count(),
                );
            }
            stack.push(env.to_string());
            rest = &after[end..];
        }
        let mut rest = line;
        while let Some(p) = rest.find("\\end{") {
            let after = &rest[p + 5..];
            let end = after.find('}').ok_or(LatexError::Unterminated {
                line: ln + 1,
                command: "end",
            })?;
            let env = &after[..end];
            match stack.pop() {
                Some(open) if open == env => {}
                open => {
                    return Err(LatexError::Mismatched {
                        line: ln + 1,
                        env: env.to_string(),
                        open,
                    })
                }
            }
            if env == "tabular" {
                ncols = None;
            }
            rest = &after[end..];
        }
        if let Some(n) = ncols {
            if line.trim_end().ends_with("\\\\") || line.contains("\\\\ ") {
                if line.contains("\\multicolumn") {
                    continue;
                }
                let body = line.split("\\\\").next().unwrap_or("");
                let cells = body.replace("\\&", "").matches('&').count() + 1;
                if cells != n {
                    return Err(LatexError::Cells {
                        line: ln + 1,
                        cells,
                        columns: n,
                    });
                }
            }
        }
    }
    if let Some(open) = stack.pop() {
        return Err(LatexError::NeverClosed { env: open });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> ReportTable {
        let mut t = ReportTable::new(
            "svm_5class",
            "Results of SVM 5-class classification",
            &["Class", "Precision", "Recall"],
        );
        t.groups.push((0, "Telemeters condition".into()));
        t.push_row(vec!["no_one".into(), "0.95".into(), "1.00".into()]);
        t.push_row(vec!["will_interact".into(), "0.91".into(), "0.77".into()]);
        t.highlight.push(1);
        t
    }

    #[test]
    fn latex_has_the_papers_layout_and_parses() {
        let l = sample().to_latex();
        assert!(
            l.contains("\\cellcolor{yellow}will\\_interact & \\cellcolor{yellow}0.91"),
            "{l}"
        );
        check_latex(&l).unwrap();
        let e = check_latex("\\begin{tabular}{c c}\na & b & c \\\\\n\\end{tabular}").unwrap_err();
        assert_eq!(
            e,
            LatexError::Cells {
                line: 2,
                cells: 3,
                columns: 2
            }
        );
        assert_eq!(e.to_string(), "line 2: 3 cells, the tabular has 2 columns");
        assert_eq!(
            check_latex("\\begin{table}{"),
            Err(LatexError::Unclosed { count: 1 })
        );
        assert_eq!(
            check_latex("\\begin{table}\n\\end{tabular}")
                .unwrap_err()
                .to_string(),
            "line 2: \\end{tabular} closes Some(\"table\")"
        );
    }

    #[test]
    fn latex_escapes_what_pdflatex_cannot_read() {
        let mut t = ReportTable::new("k", "k ≥ 2 … 1500 – κ", &["a"]);
        t.push_row(vec!["0.5 ± 0.1 → 20 × 3".into()]);
        let l = t.to_latex();
        assert!(l.contains("k $\\geq$ 2 \\ldots{} 1500 -- $\\kappa$"), "{l}");
        assert!(
            l.contains("0.5 $\\pm$ 0.1 $\\rightarrow$ 20 $\\times$ 3"),
            "{l}"
        );
        assert!(l.is_ascii(), "{l}");
    }

    #[test]
    fn markdown_and_csv() {
        let t = sample();
        let md = t.to_markdown();
        assert!(
            md.contains("| **will_interact** | **0.91** | **0.77** |"),
            "{md}"
        );
        assert_eq!(t.to_csv().lines().count(), 3);
    }
}
