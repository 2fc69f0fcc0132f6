//! `[animation]` and its tracks, with every frame sampled once as a check.

use std::collections::HashMap;

use toml::Spanned;

use super::MAX_FRAMES;
use super::context::{Ctx, suggestion};
use super::keys::{check_euler_keys, rotation_keys, vector_keys};
use crate::camera::Camera;
use crate::scene::animation::{Animation, Channel, Interpolation, Target, Track};
use crate::scene::camera_pose::posed;
use crate::scene::error::SceneError;
use crate::scene::model::{AnimationSpec, PropertySpec, TrackSpec};
use crate::scene::object::SceneObject;

pub(super) fn animation(
    ctx: &Ctx,
    spec: &Spanned<AnimationSpec>,
    objects: &[SceneObject],
) -> Result<Animation, SceneError> {
    let animation = spec.get_ref();
    let frames = *animation.frames.get_ref();
    if !(1..=MAX_FRAMES).contains(&frames) {
        return Err(
            ctx.error(animation.frames.span(), format!("frames must be 1..={MAX_FRAMES}, got {frames}"))
        );
    }
    let fps = ctx.number(&animation.fps, "fps")?;
    if !(fps > 0.0 && fps <= 1000.0) {
        return Err(ctx.error(animation.fps.span(), format!("fps must be in (0, 1000], got {fps}")));
    }
    let mut tracks: Vec<Track> = Vec::with_capacity(animation.tracks.len());
    let mut seen: HashMap<(Target, u8), usize> = HashMap::new();
    for track_spec in &animation.tracks {
        let track = track(ctx, track_spec, frames, objects)?;
        let property = track_spec.get_ref().property as u8;
        if let Some(line) = seen.insert((track.target, property), ctx.at(track_spec.span()).line) {
            let spec = track_spec.get_ref();
            let message = format!(
                "a second {} track for `{}` (the first is on line {line})",
                property_name(spec.property),
                spec.target.get_ref()
            );
            return Err(ctx.error(spec.target.span(), message));
        }
        tracks.push(track);
    }
    Ok(Animation { frames, fps, tracks })
}

/// Samples every track at every frame, so that what only goes wrong between
/// keys (LERP through zero between opposite quaternions, a camera orbiting
/// onto its up vector) is caught by `gimbal check`, not half way through a render.
pub(super) fn check_every_frame(
    ctx: &Ctx,
    spec: &AnimationSpec,
    animation: &Animation,
    camera: &Camera,
    aspect: f32,
) -> Result<(), SceneError> {
    for (track, track_spec) in animation.tracks.iter().zip(&spec.tracks) {
        let at = track_spec.get_ref().target.span();
        for frame in 0..animation.frames {
            track.sample(frame).map_err(|e| ctx.error(at.clone(), format!("at frame {frame}: {e}")))?;
        }
    }
    // The camera's tracks together: the orbit applies to the animated eye.
    let Some(first) = spec.tracks.iter().find(|t| t.get_ref().target.get_ref() == "camera") else {
        return Ok(());
    };
    for frame in 0..animation.frames {
        let pose =
            animation.pose(Target::Camera, frame).map_err(|e| ctx.error(first.span(), e.to_string()))?;
        let moved = posed(camera, &pose);
        moved.view().and_then(|_| moved.projection_matrix(aspect)).map_err(|e| {
            let message = format!("at frame {frame} the animated camera fails: {e}");
            ctx.error(first.get_ref().target.span(), message)
        })?;
    }
    Ok(())
}

/// The key word of a property, as written in the file.
fn property_name(property: PropertySpec) -> &'static str {
    match property {
        PropertySpec::Translation => "translation",
        PropertySpec::Rotation => "rotation",
        PropertySpec::Scale => "scale",
    }
}

fn track(
    ctx: &Ctx,
    spec: &Spanned<TrackSpec>,
    frames: u32,
    objects: &[SceneObject],
) -> Result<Track, SceneError> {
    let track = spec.get_ref();
    let target = track_target(ctx, track, objects)?;
    check_property(ctx, track, target)?;
    if track.keys.is_empty() {
        return Err(ctx.error(spec.span(), "a track needs at least one key"));
    }
    check_key_frames(ctx, track, frames)?;
    let channel = match track.property {
        PropertySpec::Translation => Channel::Translation(vector_keys(ctx, &track.keys, false)?),
        PropertySpec::Scale => Channel::Scale(vector_keys(ctx, &track.keys, true)?),
        PropertySpec::Rotation => {
            let interpolation = track.interpolation.as_ref().map(|i| *i.get_ref()).unwrap_or_default();
            let keys = rotation_keys(ctx, &track.keys)?;
            if interpolation == Interpolation::Euler {
                check_euler_keys(ctx, &track.keys, &keys)?;
            }
            Channel::Rotation(keys, interpolation)
        }
    };
    Ok(Track { target, channel, timing: track.timing })
}

/// `target = "camera"` or the name of an object, with a suggestion when misspelt.
fn track_target(ctx: &Ctx, track: &TrackSpec, objects: &[SceneObject]) -> Result<Target, SceneError> {
    let wanted = track.target.get_ref().as_str();
    if wanted == "camera" {
        return Ok(Target::Camera);
    }
    let index = objects.iter().position(|o| o.name == wanted).ok_or_else(|| {
        let hint = suggestion(wanted, objects.iter().map(|o| o.name.as_str()).chain(["camera"]));
        ctx.error(track.target.span(), format!("no object named `{wanted}` to animate{hint}"))
    })?;
    Ok(Target::Object(index))
}

/// What the property allows: the camera has no scale; only rotations interpolate.
fn check_property(ctx: &Ctx, track: &TrackSpec, target: Target) -> Result<(), SceneError> {
    if target == Target::Camera && track.property == PropertySpec::Scale {
        return Err(ctx.error(track.target.span(), "the camera has no scale: animate its translation (the eye) or rotation (an orbit about the target)"));
    }
    if let (Some(interpolation), false) = (&track.interpolation, track.property == PropertySpec::Rotation) {
        return Err(ctx.error(interpolation.span(), "`interpolation` applies to rotation tracks only"));
    }
    Ok(())
}

/// Key frames lie inside the animation and strictly increase.
fn check_key_frames(ctx: &Ctx, track: &TrackSpec, frames: u32) -> Result<(), SceneError> {
    let mut previous: Option<u32> = None;
    for key in &track.keys {
        let frame = *key.get_ref().frame.get_ref();
        let span = key.get_ref().frame.span();
        if frame >= frames {
            return Err(
                ctx.error(span, format!("key frame {frame} is outside the animation's frames 0..{frames}"))
            );
        }
        if let Some(previous) = previous.filter(|&p| frame <= p) {
            return Err(ctx.error(span, format!("key frames must increase: {frame} comes after {previous}")));
        }
        previous = Some(frame);
    }
    Ok(())
}
