//! `[[axes]]`, `[[arrow]]`, `[grid]` and `[[path]]`: figure overlays, checked and put in file order.

use glam::Vec3;
use toml::Spanned;

use super::context::{Ctx, suggestion};
use super::figure::{axes_shown, grid_axes, pattern};
use crate::color::{LinearRgba, srgb8_to_linear};
use crate::overlay::{Axes, GRID_GREY, Grid, HiddenLines, LineStyle, MAX_GRID_CELLS};
use crate::scene::error::SceneError;
use crate::scene::model::{ArrowSpec, AxesSpec, GridSpec, PathSpec, SceneFile};
use crate::scene::object::SceneObject;
use crate::scene::overlays::{OverlayShape, SceneOverlay};

/// Line width when none is given, in pixels, for arrows, axes and paths.
const DEFAULT_WIDTH: f32 = 2.0;
/// The grid's default sRGB grey, `#b4b4b4`: visible on white, quieter than the figure.
/// The most points a path may have (a figure, not a point cloud).
const MAX_PATH_POINTS: usize = 100_000;

/// Every overlay of the file, in the order its table appears.
pub(super) fn overlays(
    ctx: &Ctx,
    raw: &SceneFile,
    objects: &[SceneObject],
) -> Result<Vec<SceneOverlay>, SceneError> {
    let mut placed: Vec<(usize, SceneOverlay)> = Vec::new();
    for spec in &raw.axes {
        placed.push((spec.span().start, axes(ctx, raw, spec.get_ref(), objects)?));
    }
    for spec in &raw.arrows {
        placed.push((spec.span().start, arrow(ctx, spec.get_ref(), objects)?));
    }
    if let Some(spec) = &raw.grid {
        placed.push((spec.span().start, grid(ctx, spec.get_ref(), objects)?));
    }
    for spec in &raw.paths {
        placed.push((spec.span().start, path(ctx, spec.get_ref(), objects)?));
    }
    placed.sort_by_key(|(start, _)| *start);
    Ok(placed.into_iter().map(|(_, overlay)| overlay).collect())
}

/// The index of the object named by `object = "..."`, `None` for the world frame.
pub(super) fn frame_of(
    ctx: &Ctx,
    table: &str,
    object: &Option<Spanned<String>>,
    objects: &[SceneObject],
) -> Result<Option<usize>, SceneError> {
    let Some(name) = object else { return Ok(None) };
    let wanted = name.get_ref().as_str();
    match objects.iter().position(|o| o.name == wanted) {
        Some(index) => Ok(Some(index)),
        None => {
            let hint = suggestion(wanted, objects.iter().map(|o| o.name.as_str()));
            Err(ctx.error(name.span(), format!("[[{table}]]: no object named `{wanted}`{hint}")))
        }
    }
}

/// A finite number > 0, or `default` when absent.
pub(super) fn positive(
    ctx: &Ctx,
    value: &Option<Spanned<f32>>,
    what: &str,
    default: f32,
) -> Result<f32, SceneError> {
    let Some(value) = value else { return Ok(default) };
    let x = ctx.number(value, what)?;
    if x > 0.0 { Ok(x) } else { Err(ctx.error(value.span(), format!("{what} must be > 0, got {x}"))) }
}

fn color(ctx: &Ctx, value: &Option<Spanned<String>>, default: Vec3) -> Result<LinearRgba, SceneError> {
    value.as_ref().map_or(Ok(LinearRgba::opaque(default)), |c| ctx.color(c))
}

fn axes(
    ctx: &Ctx,
    raw: &SceneFile,
    spec: &AxesSpec,
    objects: &[SceneObject],
) -> Result<SceneOverlay, SceneError> {
    let object = frame_of(ctx, "axes", &spec.object, objects)?;
    let origin = spec.origin.as_ref().map_or(Ok(Vec3::ZERO), |o| ctx.vec3(o, "the axes origin"))?;
    let axes = Axes {
        origin,
        length: positive(ctx, &spec.length, "the axes length", 1.0)?,
        width: positive(ctx, &spec.width, "the axes width", DEFAULT_WIDTH)?,
        hidden: spec.hidden.unwrap_or(HiddenLines::Dashed),
        drawn: axes_shown(ctx, raw, &spec.show)?,
        ..Axes::default()
    };
    let pattern = pattern(ctx, &spec.dash)?;
    Ok(SceneOverlay { object, shape: OverlayShape::Axes(axes), pattern })
}

fn arrow(ctx: &Ctx, spec: &ArrowSpec, objects: &[SceneObject]) -> Result<SceneOverlay, SceneError> {
    let object = frame_of(ctx, "arrow", &spec.object, objects)?;
    let from = ctx.vec3(&spec.from, "the arrow's `from`")?;
    let to = ctx.vec3(&spec.to, "the arrow's `to`")?;
    if from == to {
        return Err(ctx.error(
            spec.to.span(),
            format!("the arrow's `to` equals its `from` ({from}): it has no direction"),
        ));
    }
    let style = LineStyle {
        color: color(ctx, &spec.color, Vec3::ZERO)?,
        width: positive(ctx, &spec.width, "the arrow width", DEFAULT_WIDTH)?,
        hidden: spec.hidden.unwrap_or(HiddenLines::Dashed),
    };
    let pattern = pattern(ctx, &spec.dash)?;
    Ok(SceneOverlay { object, shape: OverlayShape::Arrow { from, to, style }, pattern })
}

fn grid(ctx: &Ctx, spec: &GridSpec, objects: &[SceneObject]) -> Result<SceneOverlay, SceneError> {
    let object = frame_of(ctx, "grid", &spec.object, objects)?;
    let height = spec.height.as_ref().map_or(Ok(0.0), |h| ctx.number(h, "the grid height"))?;
    let spacing = positive(ctx, &spec.spacing, "the grid spacing", 1.0)?;
    let half_cells = match &spec.half_cells {
        None => 5,
        Some(value) => {
            let n = *value.get_ref();
            if !(1..=MAX_GRID_CELLS / 2).contains(&n) {
                let message = format!("half_cells must be within 1..={}, got {n}", MAX_GRID_CELLS / 2);
                return Err(ctx.error(value.span(), message));
            }
            n
        }
    };
    // `height` moves the grid along the plane's normal: y for the ground, z for xy, x for yz.
    let (u, v) = grid_axes(ctx, &spec.plane)?;
    let normal = u.cross(v).abs();
    let grid = Grid::in_plane(normal * height, u, v, half_cells, spacing);
    let style = LineStyle {
        color: color(ctx, &spec.color, Vec3::splat(srgb8_to_linear(GRID_GREY)))?,
        width: positive(ctx, &spec.width, "the grid width", 1.0)?,
        hidden: spec.hidden.unwrap_or(HiddenLines::Removed),
    };
    let pattern = pattern(ctx, &spec.dash)?;
    Ok(SceneOverlay { object, shape: OverlayShape::Grid { grid, style }, pattern })
}

fn path(ctx: &Ctx, spec: &PathSpec, objects: &[SceneObject]) -> Result<SceneOverlay, SceneError> {
    let object = frame_of(ctx, "path", &spec.object, objects)?;
    let written = spec.points.get_ref();
    if !(2..=MAX_PATH_POINTS).contains(&written.len()) {
        let message = format!("a path needs 2..={MAX_PATH_POINTS} points, got {}", written.len());
        return Err(ctx.error(spec.points.span(), message));
    }
    let mut points = Vec::with_capacity(written.len() + 1);
    for (i, &point) in written.iter().enumerate() {
        let point = Vec3::from_array(point);
        if !point.is_finite() {
            return Err(ctx.error(spec.points.span(), format!("path point {i} must be finite, got {point}")));
        }
        points.push(point);
    }
    if let (true, Some(&first)) = (spec.closed, points.first()) {
        points.push(first);
    }
    let style = LineStyle {
        color: color(ctx, &spec.color, Vec3::ZERO)?,
        width: positive(ctx, &spec.width, "the path width", DEFAULT_WIDTH)?,
        hidden: spec.hidden.unwrap_or(HiddenLines::Dashed),
    };
    let pattern = pattern(ctx, &spec.dash)?;
    Ok(SceneOverlay { object, shape: OverlayShape::Path { points, style }, pattern })
}
