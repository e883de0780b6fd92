//! Model, scene and mesh files from Python: read whole with a size bound (the core's
//! UTF-8 rules for text), and their parse errors as `ParseError` with `source`, `line`,
//! `element` and `key`.

use std::io::Read;
use std::path::Path;

use pyo3::prelude::*;

use nutarm_core::text::{decode, MAX_TEXT_BYTES};
use nutarm_core::Error;

use crate::errors::{parse_error_in, to_py};

/// A `ParseError` "{source}: line N, element: message" with those and the key as
/// attributes; any other error as its own exception.
pub fn parse_error(py: Python<'_>, source: &str, e: Error) -> PyErr {
    // The key comes first in the element ("radius in [[obstacle]] \"pipe\""); a TOML
    // syntax error has none.
    let key = match &e {
        Error::Parse { element, .. } => element
            .split_once(" in ")
            .map_or("", |(k, _)| k)
            .to_string(),
        _ => return parse_error_in(source, e),
    };
    let err = parse_error_in(source, e);
    // Setting an attribute on a fresh exception cannot fail in practice; if it did,
    // the message still carries everything.
    let _ = err.value(py).setattr("key", key);
    err
}

/// The core's `File` error for a failed read of `path`: its errno and the C
/// library's text (which `to_py` makes the matching `OSError` subclass).
pub fn file_error(path: &Path, e: &std::io::Error) -> Error {
    let text = e.to_string();
    let errno = e.raw_os_error();
    // The C library's text without Rust's " (os error N)" suffix.
    let message = match errno {
        Some(n) => text
            .strip_suffix(&format!(" (os error {n})"))
            .unwrap_or(&text),
        None => &text,
    };
    Error::File {
        path: path.display().to_string(),
        errno,
        message: message.to_string(),
    }
}

fn os_error(path: &Path, e: &std::io::Error) -> PyErr {
    to_py(file_error(path, e))
}

/// The text of the file at `path` (`kind` names it in the size error: "a URDF file"),
/// refusing files over the bound before reading them whole.
pub fn read_text(py: Python<'_>, path: &Path, kind: &str) -> PyResult<String> {
    let file = std::fs::File::open(path).map_err(|e| os_error(path, &e))?;
    let mut bytes = Vec::new();
    file.take(MAX_TEXT_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| os_error(path, &e))?;
    decode(&bytes, kind)
        .map(str::to_string)
        .map_err(|e| parse_error(py, &path.display().to_string(), e))
}

/// The largest scene or mesh file read: 64 MiB.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Reads a file whole, refusing files over the bound.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, Error> {
    read_bounded(path, MAX_FILE_BYTES)
}

/// Reads a file whole, refusing one over `limit` bytes before holding more of it.
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, Error> {
    let file = std::fs::File::open(path).map_err(|e| file_error(path, &e))?;
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| file_error(path, &e))?;
    if bytes.len() as u64 > limit {
        return Err(Error::FileTooLarge {
            path: path.display().to_string(),
            limit,
        });
    }
    Ok(bytes)
}
