//! `[[light]]`: directional, point and ambient lights.

use glam::Vec3;
use toml::Spanned;

use super::context::Ctx;
use crate::light::{Light, Lighting};
use crate::scene::error::SceneError;
use crate::scene::model::{LightKind, LightSpec};

pub(super) fn lighting(ctx: &Ctx, specs: &[Spanned<LightSpec>]) -> Result<Lighting, SceneError> {
    if specs.is_empty() {
        return Ok(Lighting::default());
    }
    let mut lighting = Lighting { ambient: Vec3::ZERO, lights: Vec::new() };
    for spec in specs {
        let span = spec.span();
        let spec = spec.get_ref();
        let color = spec.color.as_ref().map(|c| ctx.color(c)).transpose()?.map_or(Vec3::ONE, |c| c.rgb);
        let intensity =
            spec.intensity.as_ref().map(|i| ctx.number(i, "intensity")).transpose()?.unwrap_or(1.0);
        if intensity < 0.0 {
            let at = spec.intensity.as_ref().map_or(span.clone(), |i| i.span());
            return Err(ctx.error(at, format!("intensity must not be negative, got {intensity}")));
        }
        let color = color * intensity;
        let unwanted = |field: &Option<Spanned<[f32; 3]>>, name: &str, kind: &str| match field {
            Some(f) => Err(ctx.error(f.span(), format!("a {kind} light takes no `{name}`"))),
            None => Ok(()),
        };
        match spec.kind {
            LightKind::Directional => {
                unwanted(&spec.position, "position", "directional")?;
                let direction = spec.direction.as_ref().ok_or_else(|| {
                    ctx.error(
                        span.clone(),
                        "a directional light needs `direction = [x, y, z]`, the way its light travels",
                    )
                })?;
                let vector = ctx.vec3(direction, "the light direction")?;
                if vector == Vec3::ZERO {
                    return Err(ctx.error(direction.span(), "the light direction has zero length"));
                }
                lighting.lights.push(Light::Directional { direction: vector, color });
            }
            LightKind::Point => {
                unwanted(&spec.direction, "direction", "point")?;
                let position = spec
                    .position
                    .as_ref()
                    .ok_or_else(|| ctx.error(span.clone(), "a point light needs `position = [x, y, z]`"))?;
                lighting
                    .lights
                    .push(Light::Point { position: ctx.vec3(position, "the light position")?, color });
            }
            LightKind::Ambient => {
                unwanted(&spec.direction, "direction", "ambient")?;
                unwanted(&spec.position, "position", "ambient")?;
                lighting.ambient += color;
            }
        }
    }
    Ok(lighting)
}
