//! Why a mesh file could not be loaded, always with the file and, where there is
//! one, the 1-based line.

use std::fmt;
use std::path::PathBuf;

/// An OBJ or MTL file could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file is missing or unreadable (a folder, no permission...).
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file that was being read.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// A line of the file is malformed or refers to something that does not exist.
    #[error("{}:{line}: {problem}", path.display())]
    Line {
        /// The OBJ or MTL file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What was wrong with it.
        problem: LineProblem,
    },
    /// The file parsed but holds no triangle (no `f` line with three or more vertices).
    #[error("{}: the mesh is empty: no face with three or more vertices", path.display())]
    Empty {
        /// The OBJ file.
        path: PathBuf,
    },
    /// More vertices than 32-bit indices can address.
    #[error("{}: more than 2^32 vertices", path.display())]
    TooManyVertices {
        /// The OBJ file.
        path: PathBuf,
    },
    /// tobj rejected the file for a reason the line scan did not foresee.
    #[error("{}: {source} (reported by tobj, which gives no line number)", path.display())]
    Tobj {
        /// The OBJ file.
        path: PathBuf,
        /// tobj's error.
        #[source]
        source: tobj::LoadError,
    },
}

impl MeshError {
    /// The 1-based line the error points at, if it points at one.
    pub fn line(&self) -> Option<usize> {
        match self {
            MeshError::Line { line, .. } => Some(*line),
            _ => None,
        }
    }
}

/// What was wrong with one line of an OBJ or MTL file.
#[derive(Debug, Clone, PartialEq)]
pub enum LineProblem {
    /// The line is not valid UTF-8.
    NotUtf8,
    /// A statement has the wrong number of values.
    WrongCount {
        /// The statement keyword (`v`, `vt`, `Kd`...).
        keyword: String,
        /// What it needs, in words ("3, 4 or 6").
        expected: &'static str,
        /// How many values the line has.
        found: usize,
    },
    /// A value is not a number.
    NotANumber {
        /// The statement keyword.
        keyword: String,
        /// The offending text.
        text: String,
    },
    /// A number parsed but is NaN or infinite (Rust's parser accepts `nan` and `inf`),
    /// or became infinite after dividing by `w`.
    NotFinite {
        /// The statement keyword.
        keyword: String,
        /// The offending text.
        text: String,
    },
    /// A finite decimal too large for `f32` (`1e39`), which would become infinite.
    OutOfF32Range {
        /// The statement keyword.
        keyword: String,
        /// The offending text.
        text: String,
    },
    /// A face index too large for the loader's 32-bit indices.
    IndexTooLarge {
        /// `vertex`, `texture coordinate` or `normal`.
        element: &'static str,
        /// The index as written.
        text: String,
    },
    /// `v x y z w` with `w = 0`.
    ZeroW,
    /// A number outside the range the statement allows (negative `Ns`, `d` above 1...).
    OutOfRange {
        /// The statement keyword.
        keyword: String,
        /// The offending value.
        value: f32,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// A face vertex is not `v`, `v/vt`, `v//vn` or `v/vt/vn`.
    BadFaceVertex {
        /// The offending text.
        text: String,
    },
    /// A face with fewer than three vertices.
    TooFewFaceVertices {
        /// How many it has.
        found: usize,
    },
    /// An `l` with fewer than two vertices or a `p` with none.
    TooFewElementVertices {
        /// `l` or `p`.
        keyword: String,
        /// 2 for `l`, 1 for `p`.
        needed: usize,
        /// How many it has.
        found: usize,
    },
    /// Index 0: OBJ indices start at 1 (negative ones count back from the last element).
    ZeroIndex {
        /// "vertex", "texture coordinate" or "normal".
        element: &'static str,
    },
    /// An index (absolute or negative-relative) that names no element defined so far.
    IndexOutOfRange {
        /// "vertex", "texture coordinate" or "normal".
        element: &'static str,
        /// The index as written.
        index: i64,
        /// How many such elements precede the line.
        defined: usize,
    },
    /// Some face vertices carry a `vt` (or `vn`) and others do not, which would leave
    /// vertices without that attribute.
    MixedAttributes {
        /// "texture coordinate" or "normal".
        element: &'static str,
        /// The line of the first face vertex, which set the file's layout.
        first_line: usize,
    },
    /// A statement that needs a name or file name has none.
    MissingName {
        /// The statement keyword.
        keyword: String,
    },
    /// A value ends in `\`: OBJ line continuations are not supported by tobj.
    LineContinuation,
}

impl fmt::Display for LineProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LineProblem::NotUtf8 => write!(f, "the line is not valid UTF-8"),
            LineProblem::WrongCount { keyword, expected, found } => {
                write!(f, "`{keyword}` needs {expected} numbers, found {found}")
            }
            LineProblem::NotANumber { keyword, text } => {
                write!(f, "`{keyword}` expects numbers, found `{text}`")
            }
            LineProblem::NotFinite { keyword, text } => {
                write!(f, "`{keyword}` value `{text}` is not a finite number")
            }
            LineProblem::OutOfF32Range { keyword, text } => {
                write!(f, "`{keyword}` value `{text}` is out of range for f32 (at most ±3.4e38)")
            }
            LineProblem::IndexTooLarge { element, text } => {
                write!(f, "{element} index `{text}` is too large: indices are 32-bit, at most {}", u32::MAX)
            }
            LineProblem::ZeroW => write!(f, "`v` has w = 0, which would divide by zero"),
            LineProblem::OutOfRange { keyword, value, allowed } => {
                write!(f, "`{keyword}` is {value}, expected {allowed}")
            }
            LineProblem::BadFaceVertex { text } => {
                write!(f, "face vertex `{text}` is not v, v/vt, v//vn or v/vt/vn with integer indices")
            }
            LineProblem::TooFewFaceVertices { found } => {
                write!(f, "a face needs at least 3 vertices, found {found}")
            }
            LineProblem::TooFewElementVertices { keyword, needed, found } => {
                write!(f, "`{keyword}` needs at least {needed} vertices, found {found}")
            }
            LineProblem::ZeroIndex { element } => {
                write!(f, "{element} index 0: OBJ indices start at 1 (or count back from -1)")
            }
            LineProblem::IndexOutOfRange { element, index, defined } => write!(
                f,
                "{element} index {index} is out of range: the file defines {defined} before this line"
            ),
            LineProblem::MixedAttributes { element, first_line } => write!(
                f,
                "this face vertex has no {element} index but the first face vertex (line {first_line}) has one, \
                 or the other way round: every face vertex needs one, or none"
            ),
            LineProblem::MissingName { keyword } => write!(f, "`{keyword}` needs a name"),
            LineProblem::LineContinuation => {
                write!(f, "line continuations (`\\` at the end of a line) are not supported")
            }
        }
    }
}
