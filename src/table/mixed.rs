//! Text columns that should have been numbers: a column of numbers with a few cells that
//! are not (a hand edit, a damaged export) is read as text, and a command taking "every
//! numeric column" would silently leave it out. These are found so that the commands can
//! refuse them by row and column, or skip them out loud.

use super::{Column, Table};

/// A text column whose cells are mostly numbers, with its first cell that is not one.
#[derive(Debug, Clone, PartialEq)]
pub struct MixedColumn {
    pub column: String,
    /// 1-based data row (the CSV line is one more, after the header).
    pub row: usize,
    pub cell: String,
}

fn missing(s: &str) -> bool {
    let t = s.trim();
    t.is_empty() || t == "?" || t.eq_ignore_ascii_case("nan") || t.eq_ignore_ascii_case("na")
}

impl Table {
    /// The text columns (other than `except`) in which more cells are numbers than not.
    pub fn mixed_columns(&self, except: &[&str]) -> Vec<MixedColumn> {
        let mut out = Vec::new();
        for (name, col) in self.names.iter().zip(&self.columns) {
            let Column::Str(cells) = col else { continue };
            if except.contains(&name.as_str()) {
                continue;
            }
            let is_num = |s: &String| s.trim().parse::<f64>().is_ok();
            let numbers = cells.iter().filter(|s| is_num(s)).count();
            let texts: Vec<usize> = (0..cells.len())
                .filter(|&i| !missing(&cells[i]) && !is_num(&cells[i]))
                .collect();
            if numbers > texts.len() && !texts.is_empty() {
                out.push(MixedColumn {
                    column: name.clone(),
                    row: texts[0] + 1,
                    cell: cells[texts[0]].clone(),
                });
            }
        }
        out
    }

    /// Without `skip`, an error naming the first non-numeric cell of a mixed column (see
    /// [`Table::mixed_columns`]); with it, the table without those columns and a warning
    /// line for each.
    pub fn numbers_only(
        &self,
        except: &[&str],
        skip: bool,
    ) -> Result<(Table, Vec<String>), String> {
        let mixed = self.mixed_columns(except);
        let describe = |m: &MixedColumn| {
            format!(
                "{}: column {}, row {} (line {}): {:?} is not a number",
                self.source.display(),
                m.column,
                m.row,
                m.row + 1,
                m.cell
            )
        };
        if let (Some(m), false) = (mixed.first(), skip) {
            return Err(format!(
                "{} (give --skip-text-columns to leave such columns out)",
                describe(m)
            ));
        }
        let mut t = self.clone();
        let mut warnings = Vec::new();
        for m in &mixed {
            let i = t
                .names
                .iter()
                .position(|n| *n == m.column)
                .expect("found above");
            t.names.remove(i);
            t.columns.remove(i);
            warnings.push(format!("{}; column left out", describe(m)));
        }
        Ok((t, warnings))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_column_of_numbers_with_a_word_is_named_by_row_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.csv");
        std::fs::write(
            &p,
            "session,x,y,label\ns01,1.5,2,a\ns01,2.5,oops,b\ns02,,4,a\n",
        )
        .unwrap();
        let t = Table::read(&p).unwrap();
        let e = t.numbers_only(&["label"], false).unwrap_err();
        assert!(e.contains("column y, row 2 (line 3): \"oops\""), "{e}");
        let (kept, warnings) = t.numbers_only(&["label"], true).unwrap();
        assert_eq!(kept.names, ["session", "x", "label"]);
        assert_eq!(warnings.len(), 1);
    }
}
