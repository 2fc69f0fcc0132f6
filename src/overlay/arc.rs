//! An angle arc: the circular arc about a centre from one direction to another,
//! with arrowheads, as the lecture draws φ and θ.
//!
//! The arc lies in the plane of its two directions. Its points are
//! `c + r (cos t · u + sin t · w)` for `t` in `0..=θ`, where `u` is the unit
//! start direction, `w = n × u` the in-plane direction a quarter turn on, and
//! `θ` the angle from `u` to the end direction measured about `n` (right-handed).
//! Without a given normal `n = u × v / |u × v|`: the smaller angle, below 180°.

use glam::Vec3;
use tiny_skia::Pixmap;

use super::error::OverlayError;
use super::line_batch::LineBatch;
use super::pattern::LinePattern;
use super::primitives::{draw_polyline_with, fill_head, finite, head_length};
use super::projector::Projector;
use super::style::{HiddenLines, LineStyle};
use crate::raster::DepthBuffer;
use crate::transform::trig;

/// The arc is sampled every this many radians (1°): smooth at any slide size.
const SAMPLE_STEP: f32 = std::f32::consts::PI / 180.0;
/// Directions closer to parallel than this (|u × v| of unit vectors) have no plane.
const PARALLEL: f32 = 1e-6;

/// Which ends of an arc carry an arrowhead.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ArcHeads {
    /// A plain arc.
    None,
    /// A head at the end direction (the sense of the rotation).
    #[default]
    End,
    /// Heads at both ends.
    Both,
}

crate::keywords!(ArcHeads, "arrow heads", {
    "end" => ArcHeads::End,
    "both" => ArcHeads::Both,
    "none" => ArcHeads::None,
});

/// An angle arc about `centre` from direction `from` to direction `to`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc {
    /// The vertex of the angle.
    pub centre: Vec3,
    /// The start direction (any nonzero length).
    pub from: Vec3,
    /// The end direction (any nonzero length).
    pub to: Vec3,
    /// The arc's radius, > 0.
    pub radius: f32,
    /// The rotation axis the angle is measured about (right-handed), for angles
    /// of 180° and more or a chosen sense; `None` takes the smaller angle.
    pub normal: Option<Vec3>,
    /// Which ends get a head.
    pub heads: ArcHeads,
}

/// The arc's frame: unit start direction `u`, quarter-turn direction `w`, and the angle.
struct ArcFrame {
    u: Vec3,
    w: Vec3,
    angle: f32,
}

impl Arc {
    /// The angle swept, in radians: in (0, π) without a normal, in (0, 2π) with one.
    ///
    /// ```
    /// use gimbal::overlay::{Arc, ArcHeads};
    /// use glam::Vec3;
    /// let arc = Arc { centre: Vec3::ZERO, from: Vec3::X, to: Vec3::new(1.0, 1.0, 0.0), radius: 1.0, normal: None, heads: ArcHeads::End };
    /// assert!((arc.angle().unwrap() - std::f32::consts::FRAC_PI_4).abs() < 1e-6);
    /// // About −Z the same directions are 315° apart.
    /// let reflex = Arc { normal: Some(Vec3::NEG_Z), ..arc };
    /// assert!((reflex.angle().unwrap().to_degrees() - 315.0).abs() < 1e-4);
    /// ```
    pub fn angle(&self) -> Result<f32, OverlayError> {
        Ok(self.frame()?.angle)
    }

    /// Points along the arc from the start direction to the end, one per degree
    /// (at least three), both ends exact.
    pub fn points(&self) -> Result<Vec<Vec3>, OverlayError> {
        let ArcFrame { u, w, angle } = self.frame()?;
        let steps = ((angle / SAMPLE_STEP).ceil() as usize).max(2);
        Ok((0..=steps)
            .map(|i| {
                let t = angle * i as f32 / steps as f32;
                let (sin, cos) = trig::sin_cos(t);
                self.centre + (u * cos + w * sin) * self.radius
            })
            .collect())
    }

    /// The point halfway along the arc, where its angle is named.
    ///
    /// ```
    /// use gimbal::overlay::{Arc, ArcHeads};
    /// use glam::Vec3;
    /// let arc = Arc { centre: Vec3::ZERO, from: Vec3::X, to: Vec3::Y, radius: 2.0, normal: None, heads: ArcHeads::End };
    /// let middle = arc.middle().unwrap(); // 45° on, 2 out
    /// assert!((middle - Vec3::new(2.0, 2.0, 0.0) / 2f32.sqrt()).length() < 1e-6);
    /// ```
    pub fn middle(&self) -> Result<Vec3, OverlayError> {
        let ArcFrame { u, w, angle } = self.frame()?;
        let (sin, cos) = trig::sin_cos(angle / 2.0);
        Ok(self.centre + (u * cos + w * sin) * self.radius)
    }

    fn frame(&self) -> Result<ArcFrame, OverlayError> {
        finite("arc centre", self.centre)?;
        finite("arc from", self.from)?;
        finite("arc to", self.to)?;
        if !(self.radius.is_finite() && self.radius > 0.0) {
            let got = self.radius.to_string();
            return Err(OverlayError::BadPrimitive { what: "arc radius", expected: "finite and > 0", got });
        }
        let nonzero = |what, v: Vec3| {
            v.try_normalize().ok_or(OverlayError::BadPrimitive {
                what,
                expected: "nonzero",
                got: format!("{v}"),
            })
        };
        let (from, to) = (nonzero("arc from", self.from)?, nonzero("arc to", self.to)?);
        let normal = match self.normal {
            Some(normal) => {
                finite("arc normal", normal)?;
                nonzero("arc normal", normal)?
            }
            None => from.cross(to).try_normalize().filter(|_| from.cross(to).length() > PARALLEL).ok_or(
                OverlayError::BadPrimitive {
                    what: "arc from and to",
                    expected: "two directions that are not parallel (or give a normal)",
                    got: format!("{from} and {to}"),
                },
            )?,
        };
        // Both directions projected into the plane perpendicular to the normal.
        let in_plane = |what, v: Vec3| {
            (v - normal * normal.dot(v)).try_normalize().filter(|p| p.is_finite()).ok_or(
                OverlayError::BadPrimitive {
                    what,
                    expected: "not along the arc's normal",
                    got: format!("{v}"),
                },
            )
        };
        let (u, v) = (in_plane("arc from", from)?, in_plane("arc to", to)?);
        let w = normal.cross(u);
        let mut angle = trig::atan2(w.dot(v), u.dot(v));
        if angle <= 0.0 {
            angle += std::f32::consts::TAU;
        }
        if angle >= std::f32::consts::TAU || angle <= 0.0 {
            let got = format!("{} and {}", self.from, self.to);
            return Err(OverlayError::BadPrimitive {
                what: "arc from and to",
                expected: "different directions",
                got,
            });
        }
        Ok(ArcFrame { u, w, angle })
    }
}

/// Draws `arc` in `style` and `pattern`, with filled heads as [`Arc::heads`] asks.
///
/// A head is as long as an arrow's (5 line widths, at least 8 px, at most half
/// the arc's length on screen); the arc stops at the head's base and the head
/// points along the chord from there to the tip, the way a curved arrow is drawn by hand.
///
/// ```
/// use gimbal::color::LinearRgba;
/// use gimbal::overlay::{Arc, ArcHeads, HiddenLines, LinePattern, LineStyle, Projector, draw_arc};
/// use glam::{Mat4, Vec3};
///
/// // A quarter circle of radius 0.5 from +X to +Y about the centre of a 40×40 image.
/// let mut pixmap = tiny_skia::Pixmap::new(40, 40).unwrap();
/// let projector = Projector::for_pixmap(Mat4::IDENTITY, &pixmap).unwrap();
/// let arc = Arc { centre: Vec3::new(0.0, 0.0, 0.5), from: Vec3::X, to: Vec3::Y, radius: 0.5, normal: None, heads: ArcHeads::None };
/// let style = LineStyle { color: LinearRgba::opaque(Vec3::ONE), width: 2.0, hidden: HiddenLines::Shown };
/// draw_arc(&mut pixmap, None, &projector, &arc, &style, LinePattern::Solid).unwrap();
/// // At 45° the arc passes (20 + 10 cos 45°, 20 − 10 sin 45°) ≈ (27.1, 12.9), in pixel (27, 12).
/// assert!(pixmap.pixel(27, 12).unwrap().alpha() > 200);
/// assert_eq!(pixmap.pixel(13, 27).unwrap().alpha(), 0); // the opposite quadrant
/// ```
pub fn draw_arc(
    pixmap: &mut Pixmap,
    depth: Option<&DepthBuffer>,
    projector: &Projector,
    arc: &Arc,
    style: &LineStyle,
    pattern: LinePattern,
) -> Result<(), OverlayError> {
    style.validate()?;
    let mut points = arc.points()?;
    let batch = LineBatch::new(pixmap, depth, style.hidden)?;
    let screen_length = screen_length(projector, &points);
    let length = head_length(style.width, screen_length);
    let mut heads = Vec::new();
    if matches!(arc.heads, ArcHeads::End | ArcHeads::Both) {
        heads.extend(trim_for_head(projector, &mut points, length));
    }
    if arc.heads == ArcHeads::Both {
        points.reverse();
        heads.extend(trim_for_head(projector, &mut points, length));
        points.reverse();
    }
    draw_polyline_with(pixmap, depth, projector, &points, style, pattern)?;
    for (tip, base) in heads {
        let show = style.hidden == HiddenLines::Dashed || batch.is_visible(tip);
        let direction = (tip - base).truncate();
        if show && direction.length() > 0.0 {
            fill_head(pixmap, style, tip.truncate(), direction / direction.length(), length);
        }
    }
    Ok(())
}

/// The projected length of a 3D polyline in pixels (its visible pieces).
pub(crate) fn screen_length(projector: &Projector, points: &[Vec3]) -> f32 {
    points
        .windows(2)
        .filter_map(|pair| projector.project_segment(pair[0], pair[1]))
        .map(|(a, b)| (b - a).truncate().length())
        .sum()
}

/// Cuts the polyline's end back to where it is `length` pixels (straight line)
/// from its projected last point; returns that tip and the cut point on screen.
/// Nothing is cut, and no head is made, when the tip is not on screen.
pub(crate) fn trim_for_head(
    projector: &Projector,
    points: &mut Vec<Vec3>,
    length: f32,
) -> Option<(Vec3, Vec3)> {
    let tip = projector.project_point(*points.last()?)?;
    let distance = |p: Vec3| projector.project_point(p).map(|s| (s - tip).truncate().length());
    for i in (0..points.len() - 1).rev() {
        let (near, far) = (points[i + 1], points[i]);
        let (Some(d_near), Some(d_far)) = (distance(near), distance(far)) else { return None };
        if d_far >= length {
            // Linear in screen distance along the short sample: exact enough for a one-degree step.
            let t = if d_far > d_near { (length - d_near) / (d_far - d_near) } else { 0.0 };
            let cut = near.lerp(far, t.clamp(0.0, 1.0));
            points.truncate(i + 1);
            points.push(cut);
            return Some((tip, projector.project_point(cut)?));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_directions_without_a_normal_are_an_error() {
        let arc = Arc {
            centre: Vec3::ZERO,
            from: Vec3::X,
            to: Vec3::NEG_X,
            radius: 1.0,
            normal: None,
            heads: ArcHeads::End,
        };
        let message = arc.angle().unwrap_err().to_string();
        assert!(message.contains("not parallel"), "{message}");
        let half_turn = Arc { normal: Some(Vec3::Z), ..arc };
        assert!((half_turn.angle().unwrap() - std::f32::consts::PI).abs() < 1e-6);
    }

    #[test]
    fn the_end_points_are_the_directions_scaled_by_the_radius() {
        let arc = Arc {
            centre: Vec3::ONE,
            from: Vec3::X,
            to: Vec3::new(0.0, 0.0, 3.0),
            radius: 2.0,
            normal: None,
            heads: ArcHeads::End,
        };
        let points = arc.points().unwrap();
        assert_eq!(points[0], Vec3::new(3.0, 1.0, 1.0));
        assert!((*points.last().unwrap() - Vec3::new(1.0, 1.0, 3.0)).length() < 1e-6);
        assert_eq!(points.len(), 91);
    }
}
