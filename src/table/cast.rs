//! Columns of an Arrow batch as engage's column types: text, exact integers, numbers.

use arrow_array::{Array, ArrayRef, StringArray};
use arrow_schema::DataType;

pub(super) fn arrow_cast_str(a: &ArrayRef) -> Option<Vec<String>> {
    use arrow_array::cast::AsArray;
    // pandas and polars write Utf8, LargeUtf8 or Utf8View depending on their version
    let get = |n: usize, null: &dyn Fn(usize) -> bool, val: &dyn Fn(usize) -> String| {
        (0..n)
            .map(|i| if null(i) { String::new() } else { val(i) })
            .collect()
    };
    match a.data_type() {
        DataType::Utf8 => {
            let s = a.as_any().downcast_ref::<StringArray>()?;
            Some(get(s.len(), &|i| s.is_null(i), &|i| s.value(i).to_string()))
        }
        DataType::LargeUtf8 => {
            let s = a.as_string::<i64>();
            Some(get(s.len(), &|i| s.is_null(i), &|i| s.value(i).to_string()))
        }
        DataType::Utf8View => {
            let s = a.as_string_view();
            Some(get(s.len(), &|i| s.is_null(i), &|i| s.value(i).to_string()))
        }
        _ => None,
    }
}

/// The integers of `a`; `Err(Some(row))` at a null, `Err(None)` for a type that is not an
/// integer type.
pub(super) fn arrow_cast_i64(a: &ArrayRef) -> Result<Vec<i64>, Option<usize>> {
    use arrow_array::cast::AsArray;
    use arrow_array::types::*;
    macro_rules! prim {
        ($t:ty) => {{
            let p = a.as_primitive::<$t>();
            (0..p.len())
                .map(|i| match p.is_null(i) {
                    true => Err(Some(i)),
                    false => Ok(p.value(i) as i64),
                })
                .collect()
        }};
    }
    match a.data_type() {
        DataType::Int64 => prim!(Int64Type),
        DataType::Int32 => prim!(Int32Type),
        DataType::Int16 => prim!(Int16Type),
        DataType::Int8 => prim!(Int8Type),
        DataType::UInt32 => prim!(UInt32Type),
        DataType::UInt16 => prim!(UInt16Type),
        DataType::UInt8 => prim!(UInt8Type),
        _ => Err(None),
    }
}

pub(super) fn arrow_cast_f64(a: &ArrayRef) -> Option<Vec<f64>> {
    use arrow_array::cast::AsArray;
    use arrow_array::types::*;
    macro_rules! prim {
        ($t:ty) => {{
            let p = a.as_primitive::<$t>();
            Some(
                (0..p.len())
                    .map(|i| {
                        if p.is_null(i) {
                            f64::NAN
                        } else {
                            p.value(i) as f64
                        }
                    })
                    .collect(),
            )
        }};
    }
    match a.data_type() {
        DataType::Float64 => prim!(Float64Type),
        DataType::Float32 => prim!(Float32Type),
        DataType::Int64 => prim!(Int64Type),
        DataType::Int32 => prim!(Int32Type),
        DataType::Int16 => prim!(Int16Type),
        DataType::Int8 => prim!(Int8Type),
        DataType::UInt32 => prim!(UInt32Type),
        DataType::UInt16 => prim!(UInt16Type),
        DataType::UInt8 => prim!(UInt8Type),
        DataType::UInt64 => prim!(UInt64Type),
        DataType::Boolean => {
            let b = a.as_boolean();
            Some(
                (0..b.len())
                    .map(|i| {
                        if b.is_null(i) {
                            f64::NAN
                        } else if b.value(i) {
                            1.0
                        } else {
                            0.0
                        }
                    })
                    .collect(),
            )
        }
        _ => None,
    }
}
