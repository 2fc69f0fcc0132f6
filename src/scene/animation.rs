//! Keyframe animation: translation, scale and rotation tracks sampled at whole
//! frames. Between two keys the local parameter `u` runs from 0 to 1 (reshaped
//! by the track's timing); rotations then move by SLERP, NLERP, the lecture's
//! LERP, or per-angle Euler interpolation, so the constant-speed, LERP-speed
//! and gimbal-lock effects can all be shown. Before the first key a track holds
//! the first key's value, after the last key the last one's.

use glam::{Mat4, Vec3};

use crate::transform::TransformError;
use crate::transform::euler::Euler;
use crate::transform::quaternion::{self, Quaternion};

/// How a rotation moves between two keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Spherical linear interpolation: equal angles in equal times.
    #[default]
    Slerp,
    /// Normalized LERP along the shorter arc.
    Nlerp,
    /// The lecture's normalized LERP (no shortest-arc flip): fast in the middle.
    Lerp,
    /// Each Euler angle interpolated linearly; both keys must be Euler triples
    /// of the same order and frame.
    Euler,
}

crate::keywords!(Interpolation, "interpolation", {
    "slerp" => Interpolation::Slerp,
    "nlerp" => Interpolation::Nlerp,
    "lerp" => Interpolation::Lerp,
    "euler" => Interpolation::Euler,
});

/// How time runs between two keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Timing {
    /// `u` unchanged.
    #[default]
    Linear,
    /// Smoothstep `u²(3 − 2u)`: zero speed at both keys, symmetric about `u = ½`.
    EaseInOut,
}

crate::keywords!(Timing, "timing", { "linear" => Timing::Linear, "ease-in-out" => Timing::EaseInOut });

impl Timing {
    /// Reshapes the local parameter `u ∈ [0, 1]`; 0 and 1 map to themselves exactly.
    ///
    /// ```
    /// use gimbal::scene::animation::Timing;
    /// assert_eq!(Timing::EaseInOut.apply(0.5), 0.5);
    /// assert_eq!(Timing::EaseInOut.apply(1.0), 1.0);
    /// assert!(Timing::EaseInOut.apply(0.1) < 0.1);
    /// ```
    pub fn apply(self, u: f32) -> f32 {
        match self {
            Timing::Linear => u,
            Timing::EaseInOut => u * u * (3.0 - 2.0 * u),
        }
    }
}

/// One rotation key value.
#[derive(Debug, Clone, PartialEq)]
pub enum RotationKey {
    /// A unit quaternion (from `quat` or from `axis` + `angle`).
    Quaternion(Quaternion),
    /// Euler angles, with the rotation they build as a quaternion (for SLERP and friends).
    Euler(Euler, Quaternion),
}

impl RotationKey {
    /// The key as a unit quaternion.
    pub fn quaternion(&self) -> Quaternion {
        match self {
            RotationKey::Quaternion(q) | RotationKey::Euler(_, q) => *q,
        }
    }
}

/// A value at a frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Key<T> {
    /// The frame it sits on.
    pub frame: u32,
    /// The value there.
    pub value: T,
}

/// The keys of one property.
#[derive(Debug, Clone, PartialEq)]
pub enum Channel {
    /// Translations, interpolated linearly.
    Translation(Vec<Key<Vec3>>),
    /// Per-axis scales, interpolated linearly.
    Scale(Vec<Key<Vec3>>),
    /// Rotations, interpolated as the track says.
    Rotation(Vec<Key<RotationKey>>, Interpolation),
}

/// What a track animates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Target {
    /// The object with this index in the scene.
    Object(usize),
    /// The camera.
    Camera,
}

/// The keys of one property of one target.
///
/// # Guarantees
/// At least one key; key frames strictly increase; Euler interpolation only
/// between Euler keys of one order and frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// What it animates.
    pub target: Target,
    /// The keys.
    pub channel: Channel,
    /// How time runs between keys.
    pub timing: Timing,
}

/// A target's animated properties at one frame; `None` where no track sets them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Translation.
    pub translation: Option<Vec3>,
    /// Rotation matrix.
    pub rotation: Option<Mat4>,
    /// Per-axis scale.
    pub scale: Option<Vec3>,
}

impl Pose {
    /// `T · R · S`: scale first, then rotate, then translate.
    pub fn matrix(&self) -> Mat4 {
        let t = self.translation.map_or(Mat4::IDENTITY, Mat4::from_translation);
        let r = self.rotation.unwrap_or(Mat4::IDENTITY);
        let s = self.scale.map_or(Mat4::IDENTITY, Mat4::from_scale);
        t * r * s
    }
}

/// A validated `[animation]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// Frame count; frames are numbered `0..frames`.
    pub frames: u32,
    /// Frames per second.
    pub fps: f32,
    /// The tracks; at most one per target and property.
    pub tracks: Vec<Track>,
}

impl Track {
    /// This track's property at `frame`; the other properties are `None`.
    pub fn sample(&self, frame: u32) -> Result<Pose, TransformError> {
        let mut pose = Pose::default();
        match &self.channel {
            Channel::Translation(keys) => pose.translation = sample_vec3(keys, frame, self.timing),
            Channel::Scale(keys) => pose.scale = sample_vec3(keys, frame, self.timing),
            Channel::Rotation(keys, interpolation) => {
                pose.rotation = sample_rotation(keys, frame, *interpolation, self.timing)?;
            }
        }
        Ok(pose)
    }
}

impl Animation {
    /// The pose of `target` at `frame`: every track of the target, sampled.
    pub fn pose(&self, target: Target, frame: u32) -> Result<Pose, TransformError> {
        let mut pose = Pose::default();
        for track in self.tracks.iter().filter(|t| t.target == target) {
            let sampled = track.sample(frame)?;
            pose.translation = sampled.translation.or(pose.translation);
            pose.rotation = sampled.rotation.or(pose.rotation);
            pose.scale = sampled.scale.or(pose.scale);
        }
        Ok(pose)
    }
}

/// The keys around `frame` and the (timed) parameter between them; `None`
/// for no keys. Validated tracks have increasing key frames; the arithmetic
/// saturates so that hand-built, unsorted tracks give some value, not a panic.
fn segment<T>(keys: &[Key<T>], frame: u32, timing: Timing) -> Option<(&T, &T, f32)> {
    let first = keys.first()?;
    let after = keys.partition_point(|k| k.frame <= frame);
    let Some(before) = after.checked_sub(1).and_then(|i| keys.get(i)) else {
        return Some((&first.value, &first.value, 0.0));
    };
    let Some(next) = keys.get(after) else {
        return Some((&before.value, &before.value, 0.0));
    };
    // before.frame <= frame < next.frame when sorted, so span ≥ 1 and u ∈ [0, 1).
    let span = next.frame.saturating_sub(before.frame).max(1);
    let u = (frame.saturating_sub(before.frame) as f32 / span as f32).min(1.0);
    Some((&before.value, &next.value, timing.apply(u)))
}

/// A translation or scale at `frame`: `(1 − u)·a + u·b`, exactly `a` and `b`
/// at the keys; `None` for a track without keys.
fn sample_vec3(keys: &[Key<Vec3>], frame: u32, timing: Timing) -> Option<Vec3> {
    let (a, b, u) = segment(keys, frame, timing)?;
    Some(*a * (1.0 - u) + *b * u)
}

/// A rotation at `frame`; `None` for a track without keys.
fn sample_rotation(
    keys: &[Key<RotationKey>],
    frame: u32,
    interpolation: Interpolation,
    timing: Timing,
) -> Result<Option<Mat4>, TransformError> {
    let Some((a, b, u)) = segment(keys, frame, timing) else { return Ok(None) };
    if let (Interpolation::Euler, RotationKey::Euler(ea, _), RotationKey::Euler(eb, _)) =
        (interpolation, a, b)
    {
        // Each angle on its own: the path the gimbals take, locking included.
        let angle = |i: usize| ea.angles[i] * (1.0 - u) + eb.angles[i] * u;
        return Ok(Some(Euler::new(ea.order, ea.axes, [angle(0), angle(1), angle(2)])?.to_matrix()));
    }
    let (p, q) = (a.quaternion(), b.quaternion());
    let between = match interpolation {
        Interpolation::Slerp | Interpolation::Euler => quaternion::slerp(p, q, u)?,
        Interpolation::Nlerp => quaternion::nlerp(p, q, u)?,
        Interpolation::Lerp => quaternion::lerp(p, q, u)?,
    };
    Ok(Some(between.to_mat4()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn keys(values: &[(u32, f32)]) -> Vec<Key<Vec3>> {
        values.iter().map(|&(frame, x)| Key { frame, value: Vec3::splat(x) }).collect()
    }

    #[test]
    fn holds_before_the_first_and_after_the_last_key() {
        let k = keys(&[(4, 1.0), (8, 3.0)]);
        assert_eq!(sample_vec3(&k, 0, Timing::Linear), Some(Vec3::splat(1.0)));
        assert_eq!(sample_vec3(&k, 8, Timing::Linear), Some(Vec3::splat(3.0)));
        assert_eq!(sample_vec3(&k, 100, Timing::Linear), Some(Vec3::splat(3.0)));
        assert_eq!(sample_vec3(&k, 6, Timing::Linear), Some(Vec3::splat(2.0)));
        assert_eq!(sample_vec3(&k, 5, Timing::Linear), Some(Vec3::splat(1.5)));
    }

    #[test]
    fn a_single_key_is_constant() {
        let k = keys(&[(3, 7.0)]);
        for frame in [0, 3, 9] {
            assert_eq!(sample_vec3(&k, frame, Timing::EaseInOut), Some(Vec3::splat(7.0)));
        }
    }

    #[test]
    fn hand_built_tracks_without_keys_or_order_do_not_panic() {
        assert_eq!(sample_vec3(&[], 3, Timing::Linear), None);
        let unsorted = keys(&[(8, 1.0), (2, 3.0), (5, 0.0)]);
        for frame in 0..10 {
            assert!(sample_vec3(&unsorted, frame, Timing::Linear).is_some_and(|v| v.is_finite()));
        }
    }

    #[test]
    fn ease_in_out_has_exact_endpoints_and_is_symmetric() {
        assert_eq!(Timing::EaseInOut.apply(0.0), 0.0);
        assert_eq!(Timing::EaseInOut.apply(1.0), 1.0);
        assert_eq!(Timing::EaseInOut.apply(0.5), 0.5);
        for i in 0..=64 {
            let u = i as f32 / 64.0;
            let sum = Timing::EaseInOut.apply(u) + Timing::EaseInOut.apply(1.0 - u);
            assert!((sum - 1.0).abs() <= 2.0 * f32::EPSILON, "u = {u}: e(u) + e(1-u) = {sum}");
        }
        // Slower than linear near the keys, faster in the middle.
        assert!(Timing::EaseInOut.apply(0.1) < 0.1);
        assert!(Timing::EaseInOut.apply(0.6) - Timing::EaseInOut.apply(0.4) > 0.2);
    }
}
