//! What can go wrong finding, rendering and writing figures.

use std::path::PathBuf;

use crate::atomic_write::WriteError;
use crate::encode::EncodeError;
use crate::scene::SceneError;

/// An error of the figure presets or the gallery; each names the file or preset concerned.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The presets folder cannot be read.
    #[error("cannot read the figure presets folder {}: {source} (run from the gimbal checkout, or give --figures DIR)", dir.display())]
    ReadDir {
        /// The folder.
        dir: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The folder holds no `*.toml` presets.
    #[error("no figure presets (*.toml) in {}", dir.display())]
    Empty {
        /// The folder.
        dir: PathBuf,
    },
    /// No preset has this name.
    #[error("no figure named `{name}`{suggestion}; `gimbal figure list` names them all")]
    UnknownName {
        /// The name asked for.
        name: String,
        /// `", did you mean `x`?"` or nothing.
        suggestion: String,
    },
    /// A preset's file name cannot be a figure name.
    #[error("{}: a figure's file name must be lowercase letters, digits and `_` (it is the name on the command line)", path.display())]
    BadName {
        /// The preset file.
        path: PathBuf,
    },
    /// A preset has no `description`, which `gimbal figure list` and the gallery show.
    #[error("{}: a figure preset needs a one-line `description = \"...\"` at the top", path.display())]
    NoDescription {
        /// The preset file.
        path: PathBuf,
    },
    /// A preset could not be read again to copy it into the gallery.
    #[error("cannot read the preset {}: {source}", path.display())]
    ReadPreset {
        /// The preset file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A preset does not load or render.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// An image could not be encoded or written.
    #[error(transparent)]
    Encode(#[from] EncodeError),
    /// A gallery file could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
    /// The gallery folder could not be made.
    #[error("cannot create the gallery folder {}: {source}", dir.display())]
    CreateDir {
        /// The folder.
        dir: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}
