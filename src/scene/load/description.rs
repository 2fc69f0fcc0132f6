//! The scene's `description`: one line of text that says what the scene shows.

use toml::Spanned;

use super::context::Ctx;
use crate::scene::error::SceneError;

/// The longest description accepted, in characters: a one-line summary, not a document.
pub const MAX_DESCRIPTION_CHARS: usize = 200;

/// The description, trimmed; an error when it is empty, spans lines or is too long.
pub(super) fn description(ctx: &Ctx<'_>, value: &Spanned<String>) -> Result<String, SceneError> {
    let text = value.get_ref().trim();
    if text.is_empty() {
        return Err(ctx.error(value.span(), "the description is empty; say in one line what the scene shows"));
    }
    if text.contains(['\n', '\r']) {
        return Err(
            ctx.error(value.span(), "the description must be one line (lists print one line per scene)")
        );
    }
    let chars = text.chars().count();
    if chars > MAX_DESCRIPTION_CHARS {
        return Err(ctx.error(
            value.span(),
            format!(
                "the description has {chars} characters; at most {MAX_DESCRIPTION_CHARS} fit on one line"
            ),
        ));
    }
    Ok(text.to_string())
}
