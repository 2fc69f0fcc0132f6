//! The two faces text is set in, from the `typst-assets` crate (no font file in
//! this repository): New Computer Modern Math for formulas and NewCM10 Regular for
//! plain text, the look of a LaTeX slide.
//!
//! Each face is parsed twice over the same static bytes: by `ttf-parser` for
//! metrics (advances, ink boxes, the OpenType MATH constants that say where TeX
//! puts scripts and fraction bars) and by `ab_glyph` for coverage. Both are
//! found by their PostScript names, not by their place in the crate's list.

use std::sync::LazyLock;

use ab_glyph::FontRef;
use ttf_parser::Face;

use super::error::TextError;

/// PostScript name of the math face.
const MATH_NAME: &str = "NewCMMath-Regular";
/// PostScript name of the text face.
const TEXT_NAME: &str = "NewCM10-Regular";

/// Which face a glyph comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FaceId {
    /// New Computer Modern Math: math italic letters, Greek, operators, digits.
    Math,
    /// NewCM10 Regular: running text.
    Text,
}

/// One face, parsed for metrics and for coverage.
pub(crate) struct LoadedFace {
    /// Metrics and tables.
    pub(crate) face: Face<'static>,
    /// Outlines for the rasterizer.
    pub(crate) outlines: FontRef<'static>,
    /// Font units per em, > 0.
    pub(crate) units_per_em: f32,
}

/// Both faces.
pub(crate) struct Fonts {
    pub(crate) math: LoadedFace,
    pub(crate) text: LoadedFace,
}

impl Fonts {
    /// The face a glyph id belongs to.
    pub(crate) fn get(&self, id: FaceId) -> &LoadedFace {
        match id {
            FaceId::Math => &self.math,
            FaceId::Text => &self.text,
        }
    }
}

static FONTS: LazyLock<Result<Fonts, TextError>> = LazyLock::new(load);

/// The shared faces, parsed once per process.
pub(crate) fn fonts() -> Result<&'static Fonts, TextError> {
    FONTS.as_ref().map_err(Clone::clone)
}

fn load() -> Result<Fonts, TextError> {
    Ok(Fonts { math: find(MATH_NAME)?, text: find(TEXT_NAME)? })
}

/// The bundled face whose PostScript name is `name`.
fn find(name: &'static str) -> Result<LoadedFace, TextError> {
    for bytes in typst_assets::fonts() {
        let Ok(face) = Face::parse(bytes, 0) else { continue };
        if postscript_name(&face).as_deref() != Some(name) {
            continue;
        }
        let outlines = FontRef::try_from_slice(bytes).map_err(|_| TextError::Font { name })?;
        let units_per_em = f32::from(face.units_per_em());
        if units_per_em <= 0.0 {
            return Err(TextError::Font { name });
        }
        return Ok(LoadedFace { face, outlines, units_per_em });
    }
    Err(TextError::Font { name })
}

fn postscript_name(face: &Face) -> Option<String> {
    face.names()
        .into_iter()
        .filter(|n| n.name_id == ttf_parser::name_id::POST_SCRIPT_NAME)
        .find_map(|n| n.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_faces_are_bundled_and_the_math_one_has_a_math_table() {
        let fonts = fonts().unwrap();
        assert!(fonts.math.face.tables().math.is_some());
        // Mathematical italic small a, the glyph of a variable `a`.
        assert!(fonts.math.face.glyph_index('\u{1D44E}').is_some());
        assert!(fonts.text.face.glyph_index('A').is_some());
    }
}
