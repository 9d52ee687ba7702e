//! Weka's ARFF tables (`.arff`), dense and sparse, so that a data set prepared for Weka goes
//! to `engage cv`, `mrmr` and `kmeans` as it is. `numeric`, `real` and `integer` attributes
//! become number columns, nominal (`{a,b,c}`), `string` and `date` attributes text columns;
//! `?` is a missing value (NaN, or empty text). Sparse rows (`{index value, ...}`) leave the
//! unlisted numeric attributes at 0, as Weka does. Errors name the file and line.

use std::collections::BTreeMap;
use std::path::Path;

use super::{Column, Table, TableError};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Number,
    Text,
}

/// Splits on commas (or whitespace inside `{}` sparse pairs) outside quotes, unquoting.
fn fields(line: &str, sep: fn(char) -> bool) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quote: Option<char> = None;
    let mut chars = line.chars().peekable();
    let mut had_quote = false;
    while let Some(c) = chars.next() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) if c == '\\' => {
                if let Some(n) = chars.next() {
                    cur.push(n);
                }
            }
            Some(_) => cur.push(c),
            None if c == '\'' || c == '"' => {
                quote = Some(c);
                had_quote = true;
            }
            None if sep(c) => {
                if had_quote || !cur.trim().is_empty() {
                    out.push(if had_quote {
                        cur.clone()
                    } else {
                        cur.trim().to_string()
                    });
                }
                cur.clear();
                had_quote = false;
            }
            None => cur.push(c),
        }
    }
    if quote.is_some() {
        return Err("unclosed quote".into());
    }
    if had_quote || !cur.trim().is_empty() {
        out.push(if had_quote {
            cur
        } else {
            cur.trim().to_string()
        });
    }
    Ok(out)
}

/// The attribute name and the rest of an `@attribute` line.
fn attribute(rest: &str) -> Result<(String, String), String> {
    let rest = rest.trim();
    let (name, tail) = match rest.chars().next() {
        Some(q @ ('\'' | '"')) => {
            let end = rest[1..]
                .find(q)
                .ok_or_else(|| "unclosed quote in the attribute name".to_string())?;
            (rest[1..1 + end].to_string(), &rest[end + 2..])
        }
        _ => {
            let end = rest
                .find(|c: char| c.is_whitespace() || c == '{')
                .ok_or_else(|| "an attribute needs a name and a type".to_string())?;
            (rest[..end].to_string(), &rest[end..])
        }
    };
    Ok((name, tail.trim().to_string()))
}

/// Reads an ARFF file.
pub fn read_arff(path: &Path) -> Result<Table, TableError> {
    let text = std::fs::read_to_string(path).map_err(|e| TableError::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    let bad = |line: usize, detail: String| TableError::Format {
        path: path.to_path_buf(),
        detail: format!("line {line}: {detail}"),
    };
    let mut names = Vec::new();
    let mut kinds = Vec::new();
    let mut in_data = false;
    let mut nums: Vec<Vec<f64>> = Vec::new();
    let mut texts: Vec<Vec<String>> = Vec::new();
    let mut relation = String::new();
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') {
            continue;
        }
        if !in_data {
            let lower = line.to_ascii_lowercase();
            if lower.starts_with("@relation") {
                relation = line[9..].trim().trim_matches(['\'', '"']).to_string();
            } else if lower.starts_with("@attribute") {
                let (name, ty) = attribute(&line[10..]).map_err(|e| bad(n, e))?;
                let t = ty.to_ascii_lowercase();
                let kind = if ["numeric", "real", "integer"].contains(&t.as_str()) {
                    Kind::Number
                } else if t.starts_with('{') || t == "string" || t.starts_with("date") {
                    Kind::Text
                } else if t.starts_with("relational") {
                    return Err(bad(n, "relational attributes are not supported".into()));
                } else {
                    return Err(bad(n, format!("unknown attribute type {ty:?}")));
                };
                names.push(name);
                kinds.push(kind);
            } else if lower.starts_with("@data") {
                if names.is_empty() {
                    return Err(bad(n, "@data before any @attribute".into()));
                }
                in_data = true;
                nums = kinds.iter().map(|_| Vec::new()).collect();
                texts = kinds.iter().map(|_| Vec::new()).collect();
            } else {
                return Err(bad(
                    n,
                    format!("expected @relation, @attribute or @data, found {line:?}"),
                ));
            }
            continue;
        }
        // a row: dense `v1,v2,...` or sparse `{i v, j w}`, optionally `,{weight}` after it
        let mut values: Vec<Option<String>> = vec![None; names.len()];
        if line.starts_with('{') {
            let end = line
                .find('}')
                .ok_or_else(|| bad(n, "sparse row without '}'".into()))?;
            let pairs = fields(&line[1..end], |c| c == ',').map_err(|e| bad(n, e))?;
            for p in pairs {
                let kv = fields(&p, char::is_whitespace).map_err(|e| bad(n, e))?;
                if kv.len() != 2 {
                    return Err(bad(n, format!("sparse pair {p:?} is not `index value`")));
                }
                let idx: usize = kv[0]
                    .parse()
                    .map_err(|_| bad(n, format!("sparse index {:?} is not a number", kv[0])))?;
                if idx >= names.len() {
                    return Err(bad(
                        n,
                        format!("sparse index {idx} past the {} attributes", names.len()),
                    ));
                }
                values[idx] = Some(kv[1].clone());
            }
            for (v, k) in values.iter_mut().zip(&kinds) {
                if v.is_none() && *k == Kind::Number {
                    *v = Some("0".into());
                }
            }
        } else {
            let mut f = fields(line, |c| c == ',').map_err(|e| bad(n, e))?;
            if f.len() == names.len() + 1 && f.last().is_some_and(|w| w.starts_with('{')) {
                f.pop(); // instance weight
            }
            if f.len() != names.len() {
                return Err(bad(
                    n,
                    format!("{} values, {} attributes", f.len(), names.len()),
                ));
            }
            values = f.into_iter().map(Some).collect();
        }
        for (c, v) in values.into_iter().enumerate() {
            let v = v.unwrap_or_else(|| "?".into());
            match kinds[c] {
                Kind::Number => nums[c].push(if v == "?" {
                    f64::NAN
                } else {
                    v.parse().map_err(|_| {
                        bad(
                            n,
                            format!("attribute {:?}: {v:?} is not a number", names[c]),
                        )
                    })?
                }),
                Kind::Text => texts[c].push(if v == "?" { String::new() } else { v }),
            }
        }
    }
    if !in_data {
        return Err(TableError::Format {
            path: path.to_path_buf(),
            detail: "no @data section".into(),
        });
    }
    let mut t = Table::new();
    for (c, name) in names.iter().enumerate() {
        let col = match kinds[c] {
            Kind::Number => Column::Num(std::mem::take(&mut nums[c])),
            Kind::Text => Column::Str(std::mem::take(&mut texts[c])),
        };
        t.push(name, col);
    }
    let mut metadata = BTreeMap::new();
    if !relation.is_empty() {
        metadata.insert("arff_relation".to_string(), relation);
    }
    t.metadata = metadata;
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dense_sparse_quoted_and_missing_values() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("iris.arff");
        std::fs::write(
            &p,
            "% a comment\n@RELATION 'tiny iris'\n\n@ATTRIBUTE sepallength NUMERIC\n@attribute 'petal width' real\n@attribute n integer\n@ATTRIBUTE class {Iris-setosa,'Iris versicolor'}\n@DATA\n5.1,0.2,3,Iris-setosa\n?,1.3,4,'Iris versicolor'\n{0 4.9, 3 Iris-setosa}\n6.0, 1.5 , 2 ,'Iris versicolor',{2}\n",
        )
        .unwrap();
        let t = read_arff(&p).unwrap();
        assert_eq!(t.names, ["sepallength", "petal width", "n", "class"]);
        assert_eq!(t.n_rows(), 4);
        let s = t.numbers("sepallength").unwrap();
        assert!(s[1].is_nan());
        assert_eq!([s[0], s[2], s[3]], [5.1, 4.9, 6.0]);
        assert_eq!(t.numbers("petal width").unwrap()[2], 0.0);
        assert_eq!(
            t.texts("class").unwrap(),
            [
                "Iris-setosa",
                "Iris versicolor",
                "Iris-setosa",
                "Iris versicolor"
            ]
        );
        assert_eq!(t.metadata["arff_relation"], "tiny iris");
    }

    #[test]
    fn errors_name_the_line() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.arff");
        std::fs::write(
            &p,
            "@relation r\n@attribute a numeric\n@attribute c {x,y}\n@data\n1,x\nabc,y\n",
        )
        .unwrap();
        let e = read_arff(&p).unwrap_err().to_string();
        assert!(
            e.contains("bad.arff") && e.contains("line 6") && e.contains("\"abc\""),
            "{e}"
        );
        std::fs::write(&p, "@relation r\n@attribute a numeric\n@data\n1,2\n").unwrap();
        let e = read_arff(&p).unwrap_err().to_string();
        assert!(
            e.contains("line 4") && e.contains("2 values, 1 attributes"),
            "{e}"
        );
    }
}
