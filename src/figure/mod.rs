//! Slide figures: the presets under assets/scenes/figures/ (one scene file per
//! figure of the lecture, each with a one-line `description`), rendered as
//! stills, contact sheets or animations, and the gallery that shows them all.
//!
//! The CLI's `gimbal figure list`, `gimbal figure NAME -o OUT.png` and
//! `gimbal figure all -o DIR` are thin layers over this module.
//!
//! ```
//! use gimbal::figure::{FigureOptions, load_presets, render_still};
//! let presets = load_presets("assets/scenes/figures".as_ref()).unwrap();
//! let translation = presets.iter().find(|p| p.name() == "translation").unwrap();
//! assert!(!translation.description().is_empty());
//! let image = render_still(translation, &FigureOptions::sized(32, 18)).unwrap();
//! assert_eq!((image.width(), image.height()), (32, 18));
//! ```

mod error;
mod gallery;
mod html;
mod options;
mod preset;
mod render;

pub use error::FigureError;
pub use gallery::{GALLERY_INDEX, GALLERY_SCENES, GalleryEntry, gallery_kind, write_gallery};
pub use html::{escape_html, gallery_html};
pub use options::FigureOptions;
pub use preset::{DEFAULT_FIGURES_DIR, Preset, find_preset, load_presets, preset_paths};
pub use render::{FigureKind, figure_scene, render_frames, render_still, sheet, write_figure};
