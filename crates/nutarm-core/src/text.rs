//! The bytes of a model or scene file as text: bounded in size, UTF-8, a byte-order
//! mark dropped. (The core reads no files; callers hand it the bytes they read, at
//! most `MAX_TEXT_BYTES + 1` of them, so that an oversized file is refused unread.)

use crate::error::{Error, Result};

/// The largest file any reader accepts (10 MiB).
pub const MAX_TEXT_BYTES: usize = 10 * 1024 * 1024;

/// The text of a file's bytes; `kind` names the file in the size error ("a URDF
/// file"). Errors are `Parse` errors on "the document", at line 1 for the size and at
/// the line of the first byte that is not UTF-8.
///
/// ```
/// use nutarm_core::text::decode;
/// assert_eq!(decode(b"\xef\xbb\xbfa = 1\n", "a model file").unwrap(), "a = 1\n");
/// let e = decode(b"a = 1\nb = \"caf\xe9\"\n", "a model file").unwrap_err();
/// assert_eq!(e.to_string(), "line 2, the document: the file is not UTF-8 text");
/// ```
pub fn decode<'b>(bytes: &'b [u8], kind: &str) -> Result<&'b str> {
    let fail = |line, message: String| Error::Parse {
        line,
        element: "the document".into(),
        message,
    };
    if bytes.len() > MAX_TEXT_BYTES {
        return Err(fail(
            1,
            format!("the file is over the bound of {MAX_TEXT_BYTES} bytes for {kind}"),
        ));
    }
    // A byte-order mark is an encoding's signature, not part of the text.
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        fail(line, "the file is not UTF-8 text".into())
    })
}

/// One key of a file format as its documentation states it (`nutarm help FORMAT`, the
/// manual's file-format pages): where it goes, its TOML type, its units, its default
/// ("required" when it has none) and what it means. Each reader keeps the list of the
/// keys it accepts beside its schema, and a test holds the two equal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FileKey {
    /// The table it belongs in: "the file" for top-level keys, "[units]", "[[nut]]", ...
    pub table: &'static str,
    pub key: &'static str,
    /// The TOML type: "string", "number", "[x, y, z]", "table", ...
    pub kind: &'static str,
    pub units: &'static str,
    pub default: &'static str,
    pub meaning: &'static str,
}

/// One documented key, its fields in `FileKey`'s order: the schemas' tables read as rows.
pub const fn key(
    table: &'static str,
    key: &'static str,
    kind: &'static str,
    units: &'static str,
    default: &'static str,
    meaning: &'static str,
) -> FileKey {
    FileKey {
        table,
        key,
        kind,
        units,
        default,
        meaning,
    }
}
