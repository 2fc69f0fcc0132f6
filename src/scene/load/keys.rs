//! Animation keys: the one value each key sets, checked against its track.

use std::ops::Range;

use glam::Vec3;
use toml::Spanned;

use super::context::Ctx;
use crate::scene::animation::{Key, RotationKey};
use crate::scene::error::SceneError;
use crate::scene::model::KeySpec;
use crate::scene::units::parse_angle;
use crate::transform::TransformError;
use crate::transform::euler::{Euler, Order, RotationAxes};
use crate::transform::quaternion::{Quaternion, ROTATION_TOLERANCE};

/// The names of the value fields a key sets, with their spans.
fn key_fields(key: &KeySpec) -> Vec<(&'static str, Range<usize>)> {
    let mut fields = Vec::new();
    let mut add = |name, span: Option<Range<usize>>| {
        if let Some(span) = span {
            fields.push((name, span));
        }
    };
    add("value", key.value.as_ref().map(Spanned::span));
    add("uniform", key.uniform.as_ref().map(Spanned::span));
    add("quat", key.quat.as_ref().map(Spanned::span));
    add("axis", key.axis.as_ref().map(Spanned::span));
    add("angle", key.angle.as_ref().map(Spanned::span));
    add("euler", key.euler.as_ref().map(Spanned::span));
    fields
}

/// Rejects value fields outside `allowed`, naming what the track takes instead.
fn only_fields(ctx: &Ctx, key: &Spanned<KeySpec>, allowed: &[&str], takes: &str) -> Result<(), SceneError> {
    let fields = key_fields(key.get_ref());
    if let Some((name, span)) = fields.iter().find(|(name, _)| !allowed.contains(name)) {
        return Err(ctx.error(span.clone(), format!("`{name}` does not belong in this key: {takes}")));
    }
    if fields.is_empty() {
        return Err(ctx.error(key.span(), format!("the key has no value: {takes}")));
    }
    Ok(())
}

pub(super) fn vector_keys(
    ctx: &Ctx,
    keys: &[Spanned<KeySpec>],
    scale: bool,
) -> Result<Vec<Key<Vec3>>, SceneError> {
    let (allowed, takes): (&[&str], &str) = if scale {
        (&["value", "uniform"], "a scale key takes `value = [x, y, z]` or `uniform = s`")
    } else {
        (&["value"], "a translation key takes `value = [x, y, z]`")
    };
    keys.iter()
        .map(|key| {
            only_fields(ctx, key, allowed, takes)?;
            let spec = key.get_ref();
            let value = match (&spec.value, &spec.uniform) {
                (Some(_), Some(uniform)) => {
                    return Err(
                        ctx.error(uniform.span(), format!("give `value` or `uniform`, not both: {takes}"))
                    );
                }
                (Some(value), None) => ctx.vec3(value, "the key value")?,
                (None, Some(uniform)) => Vec3::splat(ctx.number(uniform, "the uniform scale")?),
                (None, None) => return Err(ctx.error(key.span(), format!("the key has no value: {takes}"))),
            };
            Ok(Key { frame: *spec.frame.get_ref(), value })
        })
        .collect()
}

const ROTATION_TAKES: &str = "a rotation key takes one of `quat = [x, y, z, w]`, `axis = [x, y, z]` with `angle = \"30deg\"`, or `euler = \"zyx 10deg 20deg 30deg [extrinsic|intrinsic]\"`";

pub(super) fn rotation_keys(
    ctx: &Ctx,
    keys: &[Spanned<KeySpec>],
) -> Result<Vec<Key<RotationKey>>, SceneError> {
    keys.iter()
        .map(|key| {
            only_fields(ctx, key, &["quat", "axis", "angle", "euler"], ROTATION_TAKES)?;
            let spec = key.get_ref();
            let value = match (&spec.quat, &spec.axis, &spec.angle, &spec.euler) {
                (Some(quat), None, None, None) => RotationKey::Quaternion(
                    unit_quaternion(*quat.get_ref())
                        .map_err(|e| ctx.error(quat.span(), format!("in the rotation key: {e}")))?,
                ),
                (None, Some(axis), Some(angle), None) => {
                    let direction = ctx.vec3(axis, "the rotation axis")?;
                    let radians = ctx.angle(angle)?;
                    RotationKey::Quaternion(
                        Quaternion::from_axis_angle(direction, radians)
                            .map_err(|e| ctx.error(axis.span(), format!("in the rotation key: {e}")))?,
                    )
                }
                (None, None, None, Some(euler)) => {
                    let angles = parse_euler(euler.get_ref()).map_err(|e| ctx.error(euler.span(), e))?;
                    let quaternion = Quaternion::from_mat3(angles.to_mat3())
                        .map_err(|e| ctx.error(euler.span(), format!("in the rotation key: {e}")))?;
                    RotationKey::Euler(angles, quaternion)
                }
                _ => return Err(ctx.error(key.span(), ROTATION_TAKES)),
            };
            Ok(Key { frame: *spec.frame.get_ref(), value })
        })
        .collect()
}

/// `[x, y, z, w]` that must be a unit quaternion (within the rotation tolerance).
fn unit_quaternion([x, y, z, w]: [f32; 4]) -> Result<Quaternion, TransformError> {
    let q = Quaternion::new(x, y, z, w);
    let norm = q.norm();
    if !norm.is_finite() {
        return Err(TransformError::NotFinite { what: "the quaternion" });
    }
    if norm == 0.0 {
        return Err(TransformError::ZeroQuaternion);
    }
    if (norm - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(TransformError::NonUnitQuaternion { norm });
    }
    q.normalize()
}

/// `"ORDER A1 A2 A3 [extrinsic|intrinsic]"`, the arguments of the `euler` op.
fn parse_euler(text: &str) -> Result<Euler, String> {
    let words: Vec<&str> = text.split_whitespace().collect();
    let expected = "expected `ORDER A1 A2 A3 [extrinsic|intrinsic]`, as `zyx 30deg 0deg 10deg`";
    if !(4..=5).contains(&words.len()) {
        return Err(format!("in `{text}`: {expected}"));
    }
    let order: Order = words[0].parse().map_err(|e| format!("in `{text}`: {e}"))?;
    let mut angles = [0.0; 3];
    for (angle, word) in angles.iter_mut().zip(&words[1..4]) {
        *angle = parse_angle(word).map_err(|e| format!("in `{text}`: {e}"))?;
    }
    let axes: RotationAxes = words
        .get(4)
        .map_or(Ok(RotationAxes::Extrinsic), |w| w.parse())
        .map_err(|e| format!("in `{text}`: {e}"))?;
    Euler::new(order, axes, angles).map_err(|e| format!("in `{text}`: {e}"))
}

/// Per-angle interpolation needs every key to be Euler angles of one order and axes.
pub(super) fn check_euler_keys(
    ctx: &Ctx,
    specs: &[Spanned<KeySpec>],
    keys: &[Key<RotationKey>],
) -> Result<(), SceneError> {
    let mut first: Option<&Euler> = None;
    for (spec, key) in specs.iter().zip(keys) {
        let RotationKey::Euler(euler, _) = &key.value else {
            return Err(
                ctx.error(spec.span(), "interpolation = \"euler\" needs every key to be an `euler` triple")
            );
        };
        match first {
            None => first = Some(euler),
            Some(f) if f.order != euler.order || f.axes != euler.axes => {
                let at = spec.get_ref().euler.as_ref().map_or(spec.span(), |e| e.span());
                return Err(
                    ctx.error(at, "interpolation = \"euler\" needs every key in the same order and axes")
                );
            }
            Some(_) => {}
        }
    }
    Ok(())
}
