//! Turning the bytes of an OBJ or MTL file into text, as exporters really write them.
//!
//! Most files are ASCII or UTF-8. Older Windows exporters write comments and names
//! in Latin-1 (a `é` as the single byte `0xE9`), and some tools write UTF-16 with a
//! byte-order mark. So:
//! - a UTF-8 byte-order mark is dropped and the rest read as UTF-8;
//! - a UTF-16 byte-order mark (`FF FE` little-endian, `FE FF` big-endian) selects
//!   UTF-16 for the whole file;
//! - a line that is not valid UTF-8 is read as Latin-1 (every byte one character,
//!   so names stay distinct and an OBJ's `usemtl` still matches its MTL's `newmtl`),
//!   with one warning per file naming the first such line.
//!
//! Only comments and names can gain anything from this: a Latin-1 or replaced
//! character inside a number or a keyword is not ASCII, so the line check still
//! rejects it with its line number.

use std::borrow::Cow;
use std::path::Path;

/// A file's text and, when it was not plain UTF-8, what was done about it.
#[derive(Debug)]
pub(crate) struct Decoded<'a> {
    /// The text, without a byte-order mark.
    pub text: Cow<'a, str>,
    /// One warning naming the file (and the first line concerned), if any.
    pub warning: Option<String>,
}

/// Decodes `bytes` read from `path` (named in the warning).
pub(crate) fn decode<'a>(bytes: &'a [u8], path: &Path) -> Decoded<'a> {
    if let Some(body) = bytes.strip_prefix(b"\xff\xfe") {
        return utf16(body, path, u16::from_le_bytes);
    }
    if let Some(body) = bytes.strip_prefix(b"\xfe\xff") {
        return utf16(body, path, u16::from_be_bytes);
    }
    let body = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    match std::str::from_utf8(body) {
        Ok(text) => Decoded { text: Cow::Borrowed(text), warning: None },
        Err(_) => latin1_lines(body, path),
    }
}

/// UTF-16 code units from byte pairs; an unpaired surrogate or an odd last byte
/// becomes U+FFFD and a warning.
fn utf16<'a>(body: &[u8], path: &Path, unit: fn([u8; 2]) -> u16) -> Decoded<'a> {
    let pairs = body.chunks_exact(2);
    let odd_byte = !pairs.remainder().is_empty();
    let units = pairs.map(|pair| unit([pair[0], pair[1]]));
    let mut text = String::with_capacity(body.len() / 2);
    let mut first_bad_line = None;
    let mut line = 1;
    for decoded in char::decode_utf16(units) {
        let c = decoded.unwrap_or_else(|_| {
            first_bad_line.get_or_insert(line);
            char::REPLACEMENT_CHARACTER
        });
        line += usize::from(c == '\n');
        text.push(c);
    }
    if odd_byte {
        first_bad_line.get_or_insert(line);
        text.push(char::REPLACEMENT_CHARACTER);
    }
    let warning = first_bad_line.map(|line| {
        format!(
            "{}:{line}: the file is UTF-16 (byte-order mark) but holds invalid UTF-16 (an unpaired \
             surrogate or an odd last byte), read as U+FFFD",
            path.display()
        )
    });
    Decoded { text: Cow::Owned(text), warning }
}

/// Each line as UTF-8 when it is valid, else as Latin-1 (ISO 8859-1: byte `b` is `U+00bb`).
fn latin1_lines<'a>(body: &[u8], path: &Path) -> Decoded<'a> {
    let mut text = String::with_capacity(body.len() + body.len() / 8);
    let mut latin1 = Vec::new();
    for (index, line) in body.split_inclusive(|&b| b == b'\n').enumerate() {
        match std::str::from_utf8(line) {
            Ok(valid) => text.push_str(valid),
            Err(_) => {
                latin1.push(index + 1);
                text.extend(line.iter().map(|&b| char::from(b)));
            }
        }
    }
    let warning = latin1.first().map(|first| {
        let others = match latin1.len() - 1 {
            0 => String::new(),
            1 => " and 1 other line".to_string(),
            n => format!(" and {n} other lines"),
        };
        format!(
            "{}:{first}: the line is not valid UTF-8; it{others} were read as Latin-1 (ISO 8859-1)",
            path.display()
        )
    });
    Decoded { text: Cow::Owned(text), warning }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decoded(bytes: &[u8]) -> (String, Option<String>) {
        let d = decode(bytes, Path::new("m.obj"));
        (d.text.into_owned(), d.warning)
    }

    #[test]
    fn utf8_is_borrowed_and_its_bom_dropped() {
        let d = decode(b"\xef\xbb\xbfv 1 2 3\n", Path::new("m.obj"));
        assert!(matches!(d.text, Cow::Borrowed("v 1 2 3\n")));
        assert!(d.warning.is_none());
    }

    #[test]
    fn latin1_lines_keep_their_characters_and_warn_once() {
        let (text, warning) = decoded(b"# caf\xe9\nv 1 2 3\no \xc9t\xe9\n");
        assert_eq!(text, "# caf\u{e9}\nv 1 2 3\no \u{c9}t\u{e9}\n");
        assert_eq!(
            warning.unwrap(),
            "m.obj:1: the line is not valid UTF-8; it and 1 other line were read as Latin-1 (ISO 8859-1)"
        );
    }

    #[test]
    fn utf16_both_byte_orders() {
        let text = "v 1 2 3\n# \u{e9}\n";
        let le: Vec<u8> =
            [0xfeff_u16].into_iter().chain(text.encode_utf16()).flat_map(u16::to_le_bytes).collect();
        let be: Vec<u8> =
            [0xfeff_u16].into_iter().chain(text.encode_utf16()).flat_map(u16::to_be_bytes).collect();
        assert_eq!(decoded(&le), (text.to_string(), None));
        assert_eq!(decoded(&be), (text.to_string(), None));
    }

    #[test]
    fn broken_utf16_warns_with_its_line() {
        // "a\n" then a lone high surrogate on line 2, then an odd byte.
        let (text, warning) = decoded(b"\xff\xfea\x00\n\x00\x00\xd8x");
        assert_eq!(text, "a\n\u{fffd}\u{fffd}");
        assert!(warning.unwrap().starts_with("m.obj:2: the file is UTF-16"));
    }
}
