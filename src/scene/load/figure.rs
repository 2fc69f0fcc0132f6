//! `[[point]]`, `[[arc]]`, `[[plane]]`, `[[ghost]]` and `[figure]`: figure primitives, checked.

use glam::{Mat4, Vec3};
use toml::Spanned;

use super::context::Ctx;
use super::objects::transform;
use super::overlays::{frame_of, positive};
use crate::color::LinearRgba;
use crate::keyword::Keyword;
use crate::mesh::{InvalidMesh, Mesh, MeshData};
use crate::overlay::{Arc, ArcHeads, Dot, HiddenLines, LinePattern, LineStyle};
use crate::scene::error::SceneError;
use crate::scene::figure::{
    Figure, FigureMode, FigureOverlay, FigurePlane, FigureShape, Ghost, GhostLook, GhostPose, GhostStyle,
    Theme,
};
use crate::scene::figure_model::{ArcSpec, GhostSpec, PlaneSpec, PointSpec};
use crate::scene::model::SceneFile;
use crate::scene::object::SceneObject;

/// A dot's diameter when none is given, in points.
pub(super) const DEFAULT_DOT: f32 = 8.0;
/// An arc's stroke width when none is given, in points.
const DEFAULT_ARC_WIDTH: f32 = 2.0;
/// A plane outline's and a dashed ghost's width when none is given, in points.
const DEFAULT_THIN: f32 = 1.5;
/// A plane's fill when none is given: blue at 30 %.
const DEFAULT_PLANE: &str = "#4a90d94d";
/// A translucent ghost's opacity when none is given.
const DEFAULT_GHOST_OPACITY: f32 = 0.3;
/// The largest `scale` accepted (a 16384-pixel side is the rasterizer's limit anyway).
const MAX_SCALE: f32 = 16.0;

/// A word of `T`'s vocabulary ([`crate::keywords!`]), or `default` when absent;
/// an unknown word is an error at its place that lists the choices.
fn keyword<T: Keyword>(ctx: &Ctx, value: Option<&Spanned<String>>, default: T) -> Result<T, SceneError> {
    let Some(value) = value else { return Ok(default) };
    crate::keyword::parse(value.get_ref()).map_err(|e| ctx.error(value.span(), e.to_string()))
}

/// `dash = "solid" | "dashed" | "dotted"`, solid when absent.
pub(super) fn pattern(ctx: &Ctx, value: &Option<Spanned<String>>) -> Result<LinePattern, SceneError> {
    keyword(ctx, value.as_ref(), LinePattern::Solid)
}

/// `show = "xy"`: which of the axes' X, Y and Z arrows are drawn; without it all
/// three, or X and Y in a 2D figure.
pub(super) fn axes_shown(
    ctx: &Ctx,
    raw: &SceneFile,
    show: &Option<Spanned<String>>,
) -> Result<[bool; 3], SceneError> {
    let Some(show) = show else {
        let flat =
            raw.figure.as_ref().and_then(|f| f.get_ref().mode.as_ref()).is_some_and(|m| m.get_ref() == "2d");
        return Ok([true, true, !flat]);
    };
    let text = show.get_ref();
    let valid = !text.is_empty() && text.chars().all(|c| "xyz".contains(c));
    if !valid {
        return Err(ctx
            .error(show.span(), format!("show lists the axes to draw, as \"xy\" or \"xyz\", got `{text}`")));
    }
    Ok([text.contains('x'), text.contains('y'), text.contains('z')])
}

/// A grid's plane, `"xz"` (the ground) when absent.
pub(super) fn grid_axes(ctx: &Ctx, plane: &Option<Spanned<String>>) -> Result<(Vec3, Vec3), SceneError> {
    plane.as_ref().map_or(Ok((Vec3::X, Vec3::Z)), |name| named_plane(ctx, name))
}

/// The figure settings and primitives of the file; `frames` is the animation's frame count.
pub(super) fn figure(
    ctx: &Ctx,
    raw: &SceneFile,
    objects: &[SceneObject],
    frames: u32,
    size: [u32; 2],
) -> Result<Figure, SceneError> {
    let spec = raw.figure.as_ref().map(|f| f.get_ref());
    let mode = keyword(ctx, spec.and_then(|f| f.mode.as_ref()), FigureMode::ThreeD)?;
    let theme = keyword(ctx, spec.and_then(|f| f.theme.as_ref()), Theme::Light)?;
    let scale = match spec.and_then(|f| f.scale.as_ref()) {
        None => 1.0,
        Some(s) => {
            let x = ctx.number(s, "the figure scale")?;
            if !(x > 0.0 && x <= MAX_SCALE) {
                return Err(
                    ctx.error(s.span(), format!("scale must be within 0..={MAX_SCALE} (and > 0), got {x}"))
                );
            }
            let largest = size[0].max(size[1]) as f32 * x;
            if largest > super::MAX_SIDE as f32 {
                let message = format!(
                    "scale {x} makes the image's {}-pixel side {largest}; each side must be at most {}",
                    size[0].max(size[1]),
                    super::MAX_SIDE
                );
                return Err(ctx.error(s.span(), message));
            }
            x
        }
    };
    let fit = raw.camera.fit || (mode == FigureMode::TwoD && raw.camera.ortho.is_none());
    let in_points = spec.is_some();
    let reference_height = match spec.and_then(|f| f.reference_height.as_ref()) {
        None => crate::scene::texts::REFERENCE_HEIGHT,
        Some(value) => {
            let h = ctx.number(value, "the reference height")?;
            if !(h >= 1.0 && h <= super::MAX_SIDE as f32) {
                let message =
                    format!("reference_height must be within 1..={} pixels, got {h}", super::MAX_SIDE);
                return Err(ctx.error(value.span(), message));
            }
            h
        }
    };
    let mut figure = Figure { mode, theme, scale, in_points, reference_height, fit, ..Figure::default() };
    for spec in &raw.points {
        figure.overlays.push(point(ctx, spec.get_ref(), objects)?);
    }
    for spec in &raw.arcs {
        figure.overlays.push(arc(ctx, spec.get_ref(), objects)?);
    }
    for spec in &raw.planes {
        let (surface, outline) = plane(ctx, spec.get_ref(), objects)?;
        figure.planes.push(surface);
        figure.overlays.extend(outline);
    }
    for spec in &raw.ghosts {
        figure.ghosts.push(ghost(ctx, spec.get_ref(), objects, frames)?);
    }
    Ok(figure)
}

fn color_or(
    ctx: &Ctx,
    value: &Option<Spanned<String>>,
    default: LinearRgba,
) -> Result<LinearRgba, SceneError> {
    value.as_ref().map_or(Ok(default), |c| ctx.color(c))
}

const INK: LinearRgba = LinearRgba { rgb: Vec3::ZERO, alpha: 1.0 };

fn point(ctx: &Ctx, spec: &PointSpec, objects: &[SceneObject]) -> Result<FigureOverlay, SceneError> {
    let object = frame_of(ctx, "point", &spec.object, objects)?;
    let style = LineStyle {
        color: color_or(ctx, &spec.color, INK)?,
        width: positive(ctx, &spec.size, "the point size", DEFAULT_DOT)?,
        hidden: spec.hidden.unwrap_or(HiddenLines::Removed),
    };
    let dot = Dot { position: ctx.vec3(&spec.at, "the point's `at`")?, style };
    Ok(FigureOverlay { object, shape: FigureShape::Dot(dot) })
}

fn arc(ctx: &Ctx, spec: &ArcSpec, objects: &[SceneObject]) -> Result<FigureOverlay, SceneError> {
    let object = frame_of(ctx, "arc", &spec.object, objects)?;
    let arc = arc_geometry(ctx, spec)?;
    let style = LineStyle {
        color: color_or(ctx, &spec.color, INK)?,
        width: positive(ctx, &spec.width, "the arc width", DEFAULT_ARC_WIDTH)?,
        hidden: spec.hidden.unwrap_or(HiddenLines::Dashed),
    };
    let pattern = pattern(ctx, &spec.dash)?;
    Ok(FigureOverlay { object, shape: FigureShape::Arc { arc, style, pattern } })
}

/// The arc an `[[arc]]` table describes, its geometry checked (for the arc and for its label).
pub(super) fn arc_geometry(ctx: &Ctx, spec: &ArcSpec) -> Result<Arc, SceneError> {
    let heads = keyword(ctx, spec.heads.as_ref(), ArcHeads::End)?;
    let arc = Arc {
        centre: spec.center.as_ref().map_or(Ok(Vec3::ZERO), |c| ctx.vec3(c, "the arc's `center`"))?,
        from: ctx.vec3(&spec.from, "the arc's `from`")?,
        to: ctx.vec3(&spec.to, "the arc's `to`")?,
        radius: positive(ctx, &spec.radius, "the arc radius", 1.0)?,
        normal: spec.normal.as_ref().map(|n| ctx.vec3(n, "the arc's `normal`")).transpose()?,
        heads,
    };
    // The geometry is checked here so a bad arc fails at load, pointing at its directions.
    if let Err(e) = arc.angle() {
        let span = spec.normal.as_ref().map_or(spec.to.span(), |n| n.span());
        return Err(ctx.error(span, format!("[[arc]]: {e}")));
    }
    Ok(arc)
}

/// The unit edge directions of a plane: from `plane = "xy"`, or from `u` and `v`.
fn plane_axes(ctx: &Ctx, spec: &PlaneSpec) -> Result<(Vec3, Vec3), SceneError> {
    match (&spec.plane, &spec.u, &spec.v) {
        (Some(name), None, None) => named_plane(ctx, name),
        (None, Some(u), Some(v)) => {
            let (u, v) = (ctx.vec3(u, "the plane's `u`")?, ctx.vec3(v, "the plane's `v`")?);
            let normal = u.cross(v);
            match (u.try_normalize(), normal.length() > 1e-6 * u.length() * v.length()) {
                (Some(unit_u), true) => Ok((unit_u, normal.cross(u).normalize())),
                _ => Err(ctx.error(
                    spec.v.as_ref().map_or(0..0, |v| v.span()),
                    format!("the plane's `u` {u} and `v` {v} must be nonzero and not parallel"),
                )),
            }
        }
        (None, None, None) => Ok((Vec3::X, Vec3::Z)),
        (Some(name), _, _) => {
            Err(ctx.error(name.span(), "give either `plane` or both `u` and `v`, not both"))
        }
        (None, Some(given), None) | (None, None, Some(given)) => {
            Err(ctx.error(given.span(), "a plane's `u` and `v` come together: give both, or `plane`"))
        }
    }
}

/// `"xy"`, `"yz"` or `"xz"` as two unit directions (right-handed: u × v is the plane's normal +z, +x, −y).
pub(super) fn named_plane(ctx: &Ctx, name: &Spanned<String>) -> Result<(Vec3, Vec3), SceneError> {
    match name.get_ref().as_str() {
        "xy" => Ok((Vec3::X, Vec3::Y)),
        "yz" => Ok((Vec3::Y, Vec3::Z)),
        "xz" => Ok((Vec3::X, Vec3::Z)),
        other => {
            Err(ctx.error(name.span(), format!("plane must be \"xy\", \"yz\" or \"xz\", got `{other}`")))
        }
    }
}

fn plane(
    ctx: &Ctx,
    spec: &PlaneSpec,
    objects: &[SceneObject],
) -> Result<(FigurePlane, Option<FigureOverlay>), SceneError> {
    let object = frame_of(ctx, "plane", &spec.object, objects)?;
    let (u, v) = plane_axes(ctx, spec)?;
    let centre = spec.center.as_ref().map_or(Ok(Vec3::ZERO), |c| ctx.vec3(c, "the plane's `center`"))?;
    let [width, height] = match &spec.size {
        None => [4.0, 4.0],
        Some(size) => {
            let [w, h] = *size.get_ref();
            if !(w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0) {
                return Err(ctx.error(
                    size.span(),
                    format!("the plane's size must be two numbers > 0, got [{w}, {h}]"),
                ));
            }
            [w, h]
        }
    };
    let fill = match &spec.color {
        None => LinearRgba::parse_hex(DEFAULT_PLANE).unwrap_or(INK),
        Some(c) => ctx.color(c)?,
    };
    let (half_u, half_v) = (u * width * 0.5, v * height * 0.5);
    let corners = [
        centre - half_u - half_v,
        centre + half_u - half_v,
        centre + half_u + half_v,
        centre - half_u + half_v,
    ];
    let surface = FigurePlane {
        object,
        // Finite center and size can still overflow to infinite corners.
        mesh: two_sided_quad(corners, u.cross(v)).map_err(|e| {
            let size = spec.size.as_ref().map(Spanned::span);
            let span = size.or_else(|| spec.center.as_ref().map(Spanned::span)).unwrap_or_default();
            ctx.error(span, format!("the plane cannot be drawn: {e}"))
        })?,
        color: fill.rgb,
        opacity: fill.alpha,
    };
    let outline_color = match &spec.outline {
        Some(text) if text.get_ref() == "none" => None,
        Some(text) => Some(ctx.color(text)?),
        None => Some(LinearRgba::opaque(fill.rgb)),
    };
    let outline = match outline_color {
        None => None,
        Some(color) => {
            let style = LineStyle {
                color,
                width: positive(ctx, &spec.width, "the plane outline width", DEFAULT_THIN)?,
                hidden: HiddenLines::Dashed,
            };
            let points = vec![corners[0], corners[1], corners[2], corners[3], corners[0]];
            let pattern = pattern(ctx, &spec.dash)?;
            Some(FigureOverlay { object, shape: FigureShape::Path { points, style, pattern } })
        }
    };
    Ok((surface, outline))
}

/// The rectangle `corners` (counter-clockwise about `normal`) as two triangles facing
/// each way, so back-face culling keeps exactly one side in view.
fn two_sided_quad(corners: [Vec3; 4], normal: Vec3) -> Result<Mesh, InvalidMesh> {
    let mut positions = corners.to_vec();
    positions.extend_from_slice(&corners);
    let mut normals = vec![normal; 4];
    normals.extend(std::iter::repeat_n(-normal, 4));
    Mesh::new(MeshData {
        positions,
        normals,
        indices: vec![0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6],
        ..MeshData::default()
    })
}

fn ghost(ctx: &Ctx, spec: &GhostSpec, objects: &[SceneObject], frames: u32) -> Result<Ghost, SceneError> {
    let object = frame_of(ctx, "ghost", &Some(spec.object.clone()), objects)?.unwrap_or_default();
    let name = spec.object.get_ref();
    if objects.get(object).is_none_or(|o| o.mesh.is_none()) {
        return Err(ctx.error(spec.object.span(), format!("[[ghost]]: object `{name}` has no mesh to draw")));
    }
    let pose = match (&spec.transform, &spec.frame) {
        (Some(_), Some(frame)) => {
            return Err(ctx.error(frame.span(), "a ghost takes `transform` or `frame`, not both"));
        }
        (_, Some(frame)) => {
            let f = *frame.get_ref();
            if f >= frames {
                return Err(ctx.error(
                    frame.span(),
                    format!("frame {f} is out of range: the scene has {frames} frame(s)"),
                ));
            }
            GhostPose::Frame(f)
        }
        (Some(ops), None) => GhostPose::Local(transform(ctx, name, ops)?),
        (None, None) => GhostPose::Local(Mat4::IDENTITY),
    };
    let look = match keyword(ctx, spec.style.as_ref(), GhostStyle::Translucent)? {
        GhostStyle::Translucent => {
            let opacity = match &spec.opacity {
                None => DEFAULT_GHOST_OPACITY,
                Some(value) => {
                    let x = ctx.number(value, "the ghost opacity")?;
                    if !(0.0..=1.0).contains(&x) {
                        return Err(ctx.error(value.span(), format!("opacity must be within 0..=1, got {x}")));
                    }
                    x
                }
            };
            let color = spec.color.as_ref().map(|c| ctx.color(c)).transpose()?.map(|c| c.rgb);
            GhostLook::Translucent { color, opacity }
        }
        GhostStyle::Dashed => GhostLook::Dashed(LineStyle {
            color: color_or(ctx, &spec.color, INK)?,
            width: positive(ctx, &spec.width, "the ghost width", DEFAULT_THIN)?,
            hidden: HiddenLines::Shown,
        }),
    };
    Ok(Ghost { object, pose, look })
}
