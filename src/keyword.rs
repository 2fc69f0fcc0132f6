//! Enums spelled as words: one table per enum feeds parsing (scene files and
//! the command line), printing, and the error that lists the choices.
//!
//! Each enum that a user names by a keyword (`shading = "phong"`,
//! `--cull none`, `hidden = "dashed"`) lists its words once with
//! [`keywords!`](crate::keywords), which implements [`Keyword`],
//! [`FromStr`](std::str::FromStr), [`Display`](std::fmt::Display) and serde's
//! `Deserialize` from that one table. The domain types stay free of derive
//! attributes; the scene model and clap take them as they are.
//!
//! ```
//! use gimbal::raster::Shading;
//!
//! assert_eq!("gouraud".parse::<Shading>(), Ok(Shading::Gouraud));
//! assert_eq!(Shading::Normals.to_string(), "normals");
//! let error = "phon".parse::<Shading>().unwrap_err();
//! assert_eq!(
//!     error.to_string(),
//!     "unknown shading `phon`; did you mean `phong`? expected one of unlit, flat, gouraud, phong, normals"
//! );
//! ```

/// An enum named by keywords: its table of (word, value).
pub trait Keyword: Copy + PartialEq + 'static {
    /// What a value is, for error messages (`"shading"`).
    const WHAT: &'static str;
    /// Every value with its word, in the order error messages list them.
    const KEYWORDS: &'static [(&'static str, Self)];

    /// The word for this value.
    fn keyword(self) -> &'static str {
        // Every value is in the table (the macro lists each variant once).
        Self::KEYWORDS.iter().find(|(_, value)| *value == self).map_or("?", |(word, _)| word)
    }
}

/// A word that is none of an enum's keywords.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} `{word}`; {hint}expected one of {choices}")]
pub struct KeywordError {
    /// What was being named (`"shading"`).
    pub what: &'static str,
    /// The word given.
    pub word: String,
    /// `did you mean `x`? ` or nothing.
    hint: String,
    /// The keywords, comma separated.
    choices: String,
}

/// Parses `word` as one of `T`'s keywords (exact, case-sensitive, as in scene files).
pub fn parse<T: Keyword>(word: &str) -> Result<T, KeywordError> {
    if let Some((_, value)) = T::KEYWORDS.iter().find(|(name, _)| *name == word) {
        return Ok(*value);
    }
    let names: Vec<&str> = T::KEYWORDS.iter().map(|(name, _)| *name).collect();
    let nearest = names.iter().copied().min_by_key(|name| strsim::levenshtein(word, name));
    // Only suggest a word that is close: two edits or fewer.
    let hint = nearest
        .filter(|name| strsim::levenshtein(word, name) <= 2)
        .map(|name| format!("did you mean `{name}`? "))
        .unwrap_or_default();
    Err(KeywordError { what: T::WHAT, word: word.to_string(), hint, choices: names.join(", ") })
}

/// Implements [`Keyword`], `FromStr`, `Display` and serde's `Deserialize` for
/// an enum from one table of words.
///
/// ```
/// #[derive(Debug, Clone, Copy, PartialEq)]
/// enum Side { Left, Right }
/// gimbal::keywords!(Side, "side", { "left" => Side::Left, "right" => Side::Right });
///
/// assert_eq!("right".parse::<Side>(), Ok(Side::Right));
/// assert_eq!(Side::Left.to_string(), "left");
/// ```
#[macro_export]
macro_rules! keywords {
    ($ty:ty, $what:literal, { $($word:literal => $value:expr),+ $(,)? }) => {
        impl $crate::keyword::Keyword for $ty {
            const WHAT: &'static str = $what;
            const KEYWORDS: &'static [(&'static str, Self)] = &[$(($word, $value)),+];
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::keyword::KeywordError;

            fn from_str(word: &str) -> ::std::result::Result<Self, Self::Err> {
                $crate::keyword::parse(word)
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str($crate::keyword::Keyword::keyword(*self))
            }
        }

        impl<'de> $crate::keyword::serde::Deserialize<'de> for $ty {
            fn deserialize<D>(deserializer: D) -> ::std::result::Result<Self, D::Error>
            where
                D: $crate::keyword::serde::Deserializer<'de>,
            {
                let word: ::std::string::String =
                    $crate::keyword::serde::Deserialize::deserialize(deserializer)?;
                word.parse().map_err(<D::Error as $crate::keyword::serde::de::Error>::custom)
            }
        }
    };
}

#[doc(hidden)]
pub use serde;
