//! `[output] raster`: which surface algorithm draws the scene, or several side by side.

use toml::Spanned;

use super::context::Ctx;
use crate::passes::Raster;
use crate::scene::error::SceneError;

/// At most this many panels side by side: a comparison, not a mosaic.
pub const MAX_RASTER_PANELS: usize = 4;

fn algorithm(ctx: &Ctx<'_>, span: std::ops::Range<usize>, value: &toml::Value) -> Result<Raster, SceneError> {
    match value.as_str() {
        Some("zbuffer") => Ok(Raster::ZBuffer),
        Some("painter") => Ok(Raster::Painter),
        _ => Err(ctx.error(
            span,
            format!("raster must be \"zbuffer\" or \"painter\" (or an array of them), got {value}"),
        )),
    }
}

/// The panels, left to right: one for a string, one per entry for an array.
pub(super) fn raster(ctx: &Ctx<'_>, value: &Spanned<toml::Value>) -> Result<Vec<Raster>, SceneError> {
    let span = value.span();
    let panels = match value.get_ref() {
        toml::Value::Array(items) => {
            items.iter().map(|item| algorithm(ctx, span.clone(), item)).collect::<Result<Vec<_>, _>>()?
        }
        single => vec![algorithm(ctx, span.clone(), single)?],
    };
    if !(1..=MAX_RASTER_PANELS).contains(&panels.len()) {
        let message = format!("raster lists {} algorithms; give 1 to {MAX_RASTER_PANELS}", panels.len());
        return Err(ctx.error(span, message));
    }
    Ok(panels)
}
