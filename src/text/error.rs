//! What can go wrong with a piece of text: bad notation, a missing glyph.

/// Text that cannot be set. Byte positions count from the start of the label's string.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TextError {
    /// A construct the notation does not have (`\iint`, `&`, an environment).
    #[error(
        "unsupported `{construct}` at byte {position} of the text (supported: letters, digits, operators, ^ _ {{}} ' and the commands listed in docs/scene-format.md)"
    )]
    Unsupported {
        /// The construct as written.
        construct: String,
        /// Its byte offset in the string.
        position: usize,
    },
    /// Something malformed: an unclosed `$` or `{`, a `^` with nothing after it.
    #[error("{message} at byte {position} of the text")]
    Malformed {
        /// What is wrong.
        message: String,
        /// Byte offset in the string.
        position: usize,
    },
    /// Neither bundled face has this character.
    #[error("no glyph for `{character}` (U+{code:04X}) at byte {position} of the text")]
    MissingGlyph {
        /// The character.
        character: char,
        /// Its code point.
        code: u32,
        /// Byte offset in the string.
        position: usize,
    },
    /// A bundled font is missing or unreadable (a broken build).
    #[error("the bundled font {name} could not be loaded")]
    Font {
        /// Its PostScript name.
        name: &'static str,
    },
    /// A size that is not finite and positive, or absurdly large.
    #[error("a text size must be finite and within 0..={max} pixels, got {size}")]
    BadSize {
        /// The size asked for.
        size: f32,
        /// The largest allowed.
        max: f32,
    },
}
