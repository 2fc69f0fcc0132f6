//! Scene errors: every one names the file and, where it has one, the line and
//! column of the offending value.

use std::fmt;
use std::path::{Path, PathBuf};

/// A place in a scene file: the file, and the 1-based line and column of a value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The scene file, as the user named it.
    pub file: PathBuf,
    /// 1-based line, 0 when the place is the whole file.
    pub line: usize,
    /// 1-based column (in characters), 0 when the place is the whole file.
    pub column: usize,
}

impl Location {
    /// The whole file (no line or column).
    pub fn file(file: &Path) -> Self {
        Self { file: file.to_path_buf(), line: 0, column: 0 }
    }

    /// The line and column of byte offset `offset` in `source`.
    ///
    /// ```
    /// use gimbal::scene::Location;
    /// let at = Location::at(std::path::Path::new("s.toml"), "a = 1\nbb = 2\n", 8);
    /// assert_eq!((at.line, at.column), (2, 3));
    /// ```
    pub fn at(file: &Path, source: &str, offset: usize) -> Self {
        let offset = floor_char_boundary(source, offset.min(source.len()));
        let before = &source[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Self { file: file.to_path_buf(), line, column }
    }
}

/// The largest char boundary not after `offset` (spans are byte offsets).
fn floor_char_boundary(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.file.display())
        } else {
            write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
        }
    }
}

/// A scene could not be loaded, validated or turned into a frame.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The scene file could not be read.
    #[error("cannot read scene {}: {source}", path.display())]
    Read {
        /// The scene file.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// Bad content at a place in the file: TOML syntax, an unknown key, a bad op,
    /// a missing mesh, a parent cycle...
    #[error("{location}: {message}")]
    Invalid {
        /// Where.
        location: Location,
        /// What was wrong and what was expected.
        message: String,
    },
    /// The rasterizer refused the frame.
    #[error("frame {frame}: {source}")]
    Render {
        /// The frame being rendered.
        frame: u32,
        /// What the rasterizer said.
        #[source]
        source: crate::raster::RenderError,
    },
    /// A wireframe overlay could not be drawn.
    #[error("frame {frame}: wireframe: {source}")]
    Overlay {
        /// The frame being rendered.
        frame: u32,
        /// What the overlay said.
        #[source]
        source: crate::overlay::OverlayError,
    },
    /// A label or caption could not be drawn.
    #[error("frame {frame}: text: {source}")]
    Text {
        /// The frame being rendered.
        frame: u32,
        /// What the text module said.
        #[source]
        source: crate::text::TextError,
    },
    /// A figure overlay (`[[axes]]`, `[[arrow]]`, `[grid]`, `[[path]]`) could not be drawn.
    #[error("frame {frame}: figure overlay: {source}")]
    FigureOverlay {
        /// The frame being rendered.
        frame: u32,
        /// What the overlay said.
        #[source]
        source: crate::overlay::OverlayError,
    },
    /// A `--range` outside the animation.
    #[error(transparent)]
    Range(#[from] super::range::RangeError),
    /// A frame index outside the animation.
    #[error("frame {frame} is out of range: the scene has {count} frame(s), 0..{count}")]
    FrameOutOfRange {
        /// The requested frame.
        frame: u32,
        /// How many frames the scene has.
        count: u32,
    },
}

impl SceneError {
    /// An [`SceneError::Invalid`] at `location`.
    pub fn invalid(location: Location, message: impl Into<String>) -> Self {
        Self::Invalid { location, message: message.into() }
    }
}
