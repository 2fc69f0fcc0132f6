//! Why a vector figure could not be made.

use crate::overlay::OverlayError;
use crate::raster::RenderError;
use crate::scene::SceneError;

/// Why a vector figure could not be made or written.
#[derive(Debug, thiserror::Error)]
pub enum VectorError {
    /// More faces than exact visibility is allowed to take on.
    #[error(
        "more than {max} faces after culling: too many for a vector figure (exact visibility would take \
         too long and the file would be huge); render a PNG instead (-o fig.png)"
    )]
    TooManyFaces {
        /// The limit, [`MAX_FACES`](super::MAX_FACES).
        max: usize,
    },
    /// The scene uses something the vector writer does not draw yet; drawing
    /// the rest would silently leave it out.
    #[error("{what} cannot be drawn in a vector figure; render a PNG instead (-o fig.png)")]
    Unsupported {
        /// What, in scene-file terms (`[[label]]`, `dash = "dotted"`...).
        what: &'static str,
    },
    /// The frame itself is invalid (image size, mesh).
    #[error(transparent)]
    Render(#[from] RenderError),
    /// An overlay is invalid (width, color, grid, matrix).
    #[error(transparent)]
    Overlay(#[from] OverlayError),
    /// A text could not be set (its font, its size).
    #[error(transparent)]
    Text(#[from] crate::text::TextError),
    /// The scene could not build the frame.
    #[error(transparent)]
    Scene(#[from] Box<SceneError>),
}
