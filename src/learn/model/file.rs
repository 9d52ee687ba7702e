//! The model file of `corpus-schema/model.md` on disk: [`TrainedModel::write`] lays out the
//! magic, the format version, the JSON header and the little-endian arrays, and
//! [`TrainedModel::read`] checks each of them back, naming the file and what is wrong.

use std::io::{Read, Write};
use std::path::Path;

use super::*;

impl TrainedModel {
    /// Writes the model file (atomically: a temporary file renamed when complete).
    pub fn write(&self, path: &Path) -> Result<(), ModelError> {
        let io = |e| ModelError::Io {
            path: path.to_path_buf(),
            source: e,
        };
        let mut arrays = Vec::new();
        let mut payload = Vec::new();
        let mut f64s = |name: &str, v: &[f64], payload: &mut Vec<u8>| {
            arrays.push(entry(name, "f64", v.len()));
            v.iter()
                .for_each(|x| payload.extend_from_slice(&x.to_le_bytes()));
        };
        f64s("scaler.offset", &self.scaler.offset, &mut payload);
        f64s("scaler.scale", &self.scaler.scale, &mut payload);
        match &self.fitted {
            Fitted::Svm(m) => {
                let gamma = match m.kernel {
                    KernelFn::Rbf { gamma } => gamma,
                    KernelFn::Linear => 0.0,
                };
                push_f32(&mut arrays, &mut payload, "svm.gamma", &[gamma]);
                push_f32(&mut arrays, &mut payload, "svm.support_vectors", &m.sv.x);
                let rho: Vec<f64> = m.pairs.iter().map(|p| p.rho).collect();
                arrays.push(entry("svm.rho", "f64", rho.len()));
                rho.iter()
                    .for_each(|x| payload.extend_from_slice(&x.to_le_bytes()));
                for (i, p) in m.pairs.iter().enumerate() {
                    let idx: Vec<u32> = p.coef.iter().map(|c| c.0 as u32).collect();
                    let a: Vec<f32> = p.coef.iter().map(|c| c.1).collect();
                    arrays.push(entry(&format!("svm.pair{i}.sv_index"), "u32", idx.len()));
                    idx.iter()
                        .for_each(|x| payload.extend_from_slice(&x.to_le_bytes()));
                    push_f32(&mut arrays, &mut payload, &format!("svm.pair{i}.coef"), &a);
                }
            }
            Fitted::Mlp(m) => {
                for (i, (_, _, w, b)) in m.layers().into_iter().enumerate() {
                    arrays.push(entry(&format!("mlp.layer{i}.weights"), "f64", w.len()));
                    w.iter()
                        .for_each(|x| payload.extend_from_slice(&x.to_le_bytes()));
                    arrays.push(entry(&format!("mlp.layer{i}.biases"), "f64", b.len()));
                    b.iter()
                        .for_each(|x| payload.extend_from_slice(&x.to_le_bytes()));
                }
            }
        }
        let header = ModelHeader {
            arrays,
            ..self.header.clone()
        };
        let json = serde_json::to_vec_pretty(&header).expect("header serialises");
        crate::fsio::write_atomic(path, |w| {
            w.write_all(MAGIC)?;
            w.write_all(&FORMAT_VERSION.to_le_bytes())?;
            w.write_all(&(json.len() as u64).to_le_bytes())?;
            w.write_all(&json)?;
            w.write_all(&payload)
        })
        .map_err(io)
    }

    /// Reads a model file; a newer format version, a bad magic or a payload that does not
    /// match its header are errors naming the file.
    pub fn read(path: &Path) -> Result<Self, ModelError> {
        let mut bytes = Vec::new();
        std::fs::File::open(path)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .map_err(|e| ModelError::Io {
                path: path.to_path_buf(),
                source: e,
            })?;
        let bad = |detail: String| ModelError::Format {
            path: path.to_path_buf(),
            detail,
        };
        if bytes.len() < 20 || &bytes[..8] != MAGIC {
            return Err(bad("it does not start with ENGMODEL".into()));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version > FORMAT_VERSION {
            return Err(ModelError::NewerFormat {
                path: path.to_path_buf(),
                found: version,
                supported: FORMAT_VERSION,
                engage: env!("CARGO_PKG_VERSION"),
            });
        }
        let hlen = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes")) as usize;
        let body = bytes
            .get(20..20usize.saturating_add(hlen))
            .ok_or_else(|| bad(format!("the header of {hlen} bytes is cut short")))?;
        let header: ModelHeader =
            serde_json::from_slice(body).map_err(|e| bad(format!("header: {e}")))?;
        let mut p = Payload {
            data: &bytes[20 + hlen..],
            pos: 0,
            arrays: &header.arrays,
            next: 0,
        };
        let scaler = Scaler {
            offset: p.f64s("scaler.offset").map_err(&bad)?,
            scale: p.f64s("scaler.scale").map_err(&bad)?,
        };
        let d = header.features.len();
        if scaler.offset.len() != d || scaler.scale.len() != d {
            return Err(bad(format!(
                "the scaler has {} columns for {d} features",
                scaler.offset.len()
            )));
        }
        let fitted = match &header.shape {
            Shape::Svm { kernel, pairs, .. } => {
                read_svm(&mut p, kernel, pairs, d, header.classes.len()).map_err(&bad)?
            }
            Shape::Mlp { layers, epochs_run } => {
                let mut ls = Vec::new();
                for (i, &(inp, out)) in layers.iter().enumerate() {
                    let w = p.f64s(&format!("mlp.layer{i}.weights")).map_err(&bad)?;
                    let b = p.f64s(&format!("mlp.layer{i}.biases")).map_err(&bad)?;
                    ls.push((inp, out, w, b));
                }
                Fitted::Mlp(MlpModel::from_layers(ls, *epochs_run).map_err(|e| bad(e.to_string()))?)
            }
        };
        if p.pos != p.data.len() {
            return Err(bad(format!(
                "{} bytes after the last array",
                p.data.len() - p.pos
            )));
        }
        Ok(Self {
            header,
            scaler,
            fitted,
        })
    }
}

fn entry(name: &str, dtype: &str, len: usize) -> ArrayEntry {
    ArrayEntry {
        name: name.into(),
        dtype: dtype.into(),
        len,
    }
}

fn push_f32(arrays: &mut Vec<ArrayEntry>, payload: &mut Vec<u8>, name: &str, v: &[f32]) {
    arrays.push(entry(name, "f32", v.len()));
    v.iter()
        .for_each(|x| payload.extend_from_slice(&x.to_le_bytes()));
}

fn read_svm(
    p: &mut Payload,
    kernel: &str,
    pairs: &[(usize, usize, usize)],
    d: usize,
    n_classes: usize,
) -> Result<Fitted, String> {
    let gamma = p.f32s("svm.gamma")?;
    let kernel = match (kernel, gamma.as_slice()) {
        ("rbf", [g]) => KernelFn::Rbf { gamma: *g },
        ("linear", _) => KernelFn::Linear,
        (k, _) => return Err(format!("unknown kernel {k:?}")),
    };
    let sv = p.f32s("svm.support_vectors")?;
    if d == 0 || sv.len() % d != 0 {
        return Err(format!(
            "{} support-vector values are not rows of {d}",
            sv.len()
        ));
    }
    let n_sv = sv.len() / d;
    let rho = p.f64s("svm.rho")?;
    if rho.len() != pairs.len() {
        return Err(format!(
            "{} rho values for {} pairs",
            rho.len(),
            pairs.len()
        ));
    }
    let mut out = Vec::with_capacity(pairs.len());
    for (i, &(first, second, _)) in pairs.iter().enumerate() {
        let idx = p.u32s(&format!("svm.pair{i}.sv_index"))?;
        let a = p.f32s(&format!("svm.pair{i}.coef"))?;
        if idx.len() != a.len()
            || idx.iter().any(|&s| s as usize >= n_sv)
            || first >= n_classes
            || second >= n_classes
        {
            return Err(format!(
                "pair {i} refers to support vectors or classes it does not have"
            ));
        }
        out.push(PairModel {
            first,
            second,
            coef: idx.iter().map(|&s| s as usize).zip(a).collect(),
            rho: rho[i],
            iterations: 0,
        });
    }
    Ok(Fitted::Svm(SvmModel {
        n_classes,
        kernel,
        sv: Rows::new(sv, d),
        pairs: out,
    }))
}

/// The payload, read array by array in header order.
struct Payload<'a> {
    data: &'a [u8],
    pos: usize,
    arrays: &'a [ArrayEntry],
    next: usize,
}

impl Payload<'_> {
    fn take(&mut self, name: &str, dtype: &str, width: usize) -> Result<&[u8], String> {
        let e = self
            .arrays
            .get(self.next)
            .ok_or_else(|| format!("array {name} is missing"))?;
        if e.name != name || e.dtype != dtype {
            return Err(format!(
                "expected array {name} ({dtype}), found {} ({})",
                e.name, e.dtype
            ));
        }
        self.next += 1;
        let n = e.len.checked_mul(width).ok_or("array too long")?;
        let s = self
            .data
            .get(self.pos..self.pos + n)
            .ok_or_else(|| format!("array {name} is cut short"))?;
        self.pos += n;
        Ok(s)
    }
    fn f64s(&mut self, name: &str) -> Result<Vec<f64>, String> {
        Ok(self
            .take(name, "f64", 8)?
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }
    fn f32s(&mut self, name: &str) -> Result<Vec<f32>, String> {
        Ok(self
            .take(name, "f32", 4)?
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().expect("4 bytes")))
            .collect())
    }
    fn u32s(&mut self, name: &str) -> Result<Vec<u32>, String> {
        Ok(self
            .take(name, "u32", 4)?
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes(c.try_into().expect("4 bytes")))
            .collect())
    }
}
