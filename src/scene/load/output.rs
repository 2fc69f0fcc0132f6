//! `[output]`: image size, samples, background, culling.

use super::MAX_SIDE;
use super::context::Ctx;
use crate::color::LinearRgba;
use crate::raster::{Background, Settings, Ssaa};
use crate::scene::error::SceneError;
use crate::scene::model::OutputSpec;

pub(super) fn output(ctx: &Ctx, spec: &OutputSpec) -> Result<Settings, SceneError> {
    let [width, height] = *spec.size.get_ref();
    if !(1..=MAX_SIDE).contains(&width) || !(1..=MAX_SIDE).contains(&height) {
        let message =
            format!("image size {width}×{height} is not supported: each side must be 1..={MAX_SIDE}");
        return Err(ctx.error(spec.size.span(), message));
    }
    let ssaa = match &spec.ssaa {
        None => Ssaa::default(),
        Some(samples) => Ssaa::from_samples(*samples.get_ref()).ok_or_else(|| {
            let message = format!("ssaa must be 1, 4 or 16 samples per pixel, got {}", samples.get_ref());
            ctx.error(samples.span(), message)
        })?,
    };
    let background = match &spec.background {
        None => Background::Transparent,
        Some(text) if text.get_ref() == "transparent" => Background::Transparent,
        Some(text) => Background::Color(LinearRgba::parse_hex(text.get_ref()).map_err(|_| {
            let message = format!(
                "background must be \"transparent\", \"#rrggbb\" or \"#rrggbbaa\", got `{}`",
                text.get_ref()
            );
            ctx.error(text.span(), message)
        })?),
    };
    Ok(Settings { width, height, ssaa, background, cull: spec.cull })
}
