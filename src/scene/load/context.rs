//! The file being read: byte spans to line:column, and typed checks that point at their value.

use std::ops::Range;
use std::path::Path;

use glam::Vec3;
use toml::Spanned;

use crate::color::LinearRgba;
use crate::scene::error::{Location, SceneError};
use crate::scene::units::parse_angle;

/// The file being read, to turn byte spans into line:column.
pub(super) struct Ctx<'a> {
    pub(super) file: &'a Path,
    pub(super) source: &'a str,
}

impl Ctx<'_> {
    /// The place of `span`; the empty span at 0 marks a default value, which
    /// has no place in the file, so the error names the file alone.
    pub(super) fn at(&self, span: Range<usize>) -> Location {
        if span == (0..0) {
            return Location::file(self.file);
        }
        Location::at(self.file, self.source, span.start)
    }

    pub(super) fn error(&self, span: Range<usize>, message: impl Into<String>) -> SceneError {
        SceneError::invalid(self.at(span), message)
    }

    pub(super) fn toml_error(&self, error: &toml::de::Error) -> SceneError {
        let location = error.span().map_or_else(|| Location::file(self.file), |span| self.at(span));
        SceneError::invalid(location, error.message().trim_end().to_string())
    }

    /// A finite vector, or an error naming it.
    pub(super) fn vec3(&self, value: &Spanned<[f32; 3]>, what: &str) -> Result<Vec3, SceneError> {
        let v = Vec3::from_array(*value.get_ref());
        if v.is_finite() { Ok(v) } else { Err(self.non_finite(value.span(), what, &v.to_string())) }
    }

    /// A finite number, or an error naming it.
    pub(super) fn number(&self, value: &Spanned<f32>, what: &str) -> Result<f32, SceneError> {
        let x = *value.get_ref();
        if x.is_finite() { Ok(x) } else { Err(self.non_finite(value.span(), what, &x.to_string())) }
    }

    /// A value that became NaN or infinite: written as such (`inf`, `nan`), or a
    /// decimal too large for f32 (`1e308`), which TOML reads as a finite f64.
    fn non_finite(&self, span: Range<usize>, what: &str, shown: &str) -> SceneError {
        let written = self.source.get(span.clone()).unwrap_or_default();
        if crate::number::non_finite_problem(written) == crate::number::NumberProblem::OutOfRange {
            let written = written.trim();
            return self
                .error(span, format!("{what}: `{written}` is out of range for f32 (at most ±3.4e38)"));
        }
        self.error(span, format!("{what} must be finite, got {shown}"))
    }

    pub(super) fn color(&self, value: &Spanned<String>) -> Result<LinearRgba, SceneError> {
        LinearRgba::parse_hex(value.get_ref()).map_err(|e| self.error(value.span(), e.to_string()))
    }

    pub(super) fn angle(&self, value: &Spanned<String>) -> Result<f32, SceneError> {
        parse_angle(value.get_ref()).map_err(|e| self.error(value.span(), e))
    }
}

/// `", did you mean `x`?"` when a candidate is close to `word`, else nothing.
pub(super) fn suggestion<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(word, c), c))
        .filter(|&(distance, c)| distance <= (c.len() / 3).max(2))
        .min()
        .map_or_else(String::new, |(_, c)| format!(", did you mean `{c}`?"))
}
