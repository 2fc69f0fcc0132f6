//! `[[label]]`, `[[caption]]`, `[legend]`, axes `labels`, arrow `label` and
//! `[[animation.caption]]`: every text parsed and checked before anything renders.

use glam::{Vec2, Vec3};
use toml::Spanned;

use super::context::Ctx;
use super::figure::{DEFAULT_DOT, arc_geometry};
use super::overlays::frame_of;
use crate::overlay::HiddenLines;
use crate::scene::error::SceneError;
use crate::scene::figure_model::{ArcSpec, PointSpec};
use crate::scene::model::{ArrowSpec, AxesSpec, SceneFile};
use crate::scene::object::SceneObject;
use crate::scene::text_model::{CaptionSpec, LabelSpec, LegendSpec, StepCaptionSpec};
use crate::scene::texts::{
    Caption, ImagePosition, LabelHidden, LabelPlacement, Legend, SceneLabel, SceneText, SceneTexts,
    StepCaption,
};
use crate::text::{Side, parse};

/// Label and axis-name size when none is given, in points.
const LABEL_SIZE: f32 = 20.0;
/// Title size (top captions), in points.
const TITLE_SIZE: f32 = 24.0;
/// Footnote, legend and step-caption size, in points.
const NOTE_SIZE: f32 = 16.0;
/// The largest text size, in points.
const MAX_POINTS: f32 = 500.0;
/// The most entries a legend may have.
const MAX_LEGEND_ENTRIES: usize = 64;

/// Every text of the file; labels in the order their tables appear. Step captions must lie in `0..frame_count`.
pub(super) fn texts(
    ctx: &Ctx,
    raw: &SceneFile,
    objects: &[SceneObject],
    frame_count: u32,
) -> Result<SceneTexts, SceneError> {
    // Each label keeps the byte offset of its table, so one sort restores file order.
    let mut placed: Vec<(usize, SceneLabel)> = Vec::new();
    for spec in &raw.labels {
        placed.push((spec.span().start, label(ctx, spec.get_ref(), objects)?));
    }
    for spec in &raw.axes {
        for label in axes_labels(ctx, spec.get_ref(), objects)? {
            placed.push((spec.span().start, label));
        }
    }
    for spec in &raw.arrows {
        placed.extend(arrow_label(ctx, spec.get_ref(), objects)?.map(|l| (spec.span().start, l)));
    }
    for spec in &raw.points {
        placed.extend(point_label(ctx, spec.get_ref(), objects)?.map(|l| (spec.span().start, l)));
    }
    for spec in &raw.arcs {
        placed.extend(arc_label(ctx, spec.get_ref(), objects)?.map(|l| (spec.span().start, l)));
    }
    // A stable sort: an axes table's three names keep their x, y, z order.
    placed.sort_by_key(|(start, _)| *start);
    let captions = raw.captions.iter().map(|c| caption(ctx, c.get_ref())).collect::<Result<_, _>>()?;
    let legend = raw.legend.as_ref().map(|l| legend(ctx, l.get_ref())).transpose()?;
    let steps = match &raw.animation {
        Some(animation) => steps(ctx, &animation.get_ref().captions, frame_count)?,
        None => Vec::new(),
    };
    Ok(SceneTexts { labels: placed.into_iter().map(|(_, l)| l).collect(), captions, legend, steps })
}

/// A label set `LABEL_SIZE` at `at`, not offset and without a halo.
fn overlay_label(
    object: Option<usize>,
    at: Vec3,
    text: SceneText,
    placement: LabelPlacement,
    hidden: LabelHidden,
) -> SceneLabel {
    SceneLabel { object, at, text, placement, offset: Vec2::ZERO, hidden, halo: false }
}

/// An axes table's `labels`: one name beyond the tip of each arrow.
fn axes_labels(ctx: &Ctx, axes: &AxesSpec, objects: &[SceneObject]) -> Result<Vec<SceneLabel>, SceneError> {
    let Some(names) = &axes.labels else { return Ok(Vec::new()) };
    let object = frame_of(ctx, "axes", &axes.object, objects)?;
    let origin = axes.origin.as_ref().map_or(Vec3::ZERO, |o| Vec3::from_array(*o.get_ref()));
    let length = axes.length.as_ref().map_or(1.0, |l| *l.get_ref());
    if !(2..=3).contains(&names.get_ref().len()) {
        let message = format!("axes `labels` needs 2 or 3 names (x, y[, z]), got {}", names.get_ref().len());
        return Err(ctx.error(names.span(), message));
    }
    let beyond = LabelPlacement::Beyond { from: origin };
    let hidden = line_hidden(axes.hidden);
    names
        .get_ref()
        .iter()
        .zip([Vec3::X, Vec3::Y, Vec3::Z])
        .map(|(name, direction)| {
            let text = text(ctx, name, None, None, LABEL_SIZE)?;
            Ok(overlay_label(object, origin + direction * length, text, beyond, hidden))
        })
        .collect()
}

/// An arrow's `label`, beyond its head.
fn arrow_label(
    ctx: &Ctx,
    arrow: &ArrowSpec,
    objects: &[SceneObject],
) -> Result<Option<SceneLabel>, SceneError> {
    let Some(name) = &arrow.label else { return Ok(None) };
    Ok(Some(overlay_label(
        frame_of(ctx, "arrow", &arrow.object, objects)?,
        Vec3::from_array(*arrow.to.get_ref()),
        text(ctx, name, None, None, LABEL_SIZE)?,
        LabelPlacement::Beyond { from: Vec3::from_array(*arrow.from.get_ref()) },
        line_hidden(arrow.hidden),
    )))
}

/// A point's `label`, on its `label_side` of the dot.
fn point_label(
    ctx: &Ctx,
    point: &PointSpec,
    objects: &[SceneObject],
) -> Result<Option<SceneLabel>, SceneError> {
    let Some(name) = &point.label else { return Ok(None) };
    let side = side(ctx, &point.label_side)?;
    // Beside the dot: the text clear of the disc, whatever the dot's size.
    let radius = point.size.as_ref().map_or(DEFAULT_DOT, |s| *s.get_ref()) / 2.0;
    Ok(Some(SceneLabel {
        offset: side.outward() * radius,
        ..overlay_label(
            frame_of(ctx, "point", &point.object, objects)?,
            ctx.vec3(&point.at, "the point's `at`")?,
            text(ctx, name, None, None, LABEL_SIZE)?,
            LabelPlacement::Side(side),
            line_hidden(Some(point.hidden.unwrap_or(HiddenLines::Removed))),
        )
    }))
}

/// An arc's `label`, outside the arc: on from its centre through its middle.
fn arc_label(
    ctx: &Ctx,
    arc_spec: &ArcSpec,
    objects: &[SceneObject],
) -> Result<Option<SceneLabel>, SceneError> {
    let Some(name) = &arc_spec.label else { return Ok(None) };
    let arc = arc_geometry(ctx, arc_spec)?;
    let middle = arc.middle().map_err(|e| ctx.error(arc_spec.to.span(), format!("[[arc]]: {e}")))?;
    Ok(Some(overlay_label(
        frame_of(ctx, "arc", &arc_spec.object, objects)?,
        middle,
        text(ctx, name, None, None, LABEL_SIZE)?,
        LabelPlacement::Beyond { from: arc.centre },
        line_hidden(arc_spec.hidden),
    )))
}

fn text(
    ctx: &Ctx,
    source: &Spanned<String>,
    size: Option<&Spanned<f32>>,
    color: Option<&Spanned<String>>,
    default_size: f32,
) -> Result<SceneText, SceneError> {
    let nodes = parse(source.get_ref()).map_err(|e| ctx.error(source.span(), format!("text: {e}")))?;
    let size = match size {
        None => default_size,
        Some(value) => {
            let points = ctx.number(value, "the text size")?;
            if !(points > 0.0 && points <= MAX_POINTS) {
                return Err(ctx.error(
                    value.span(),
                    format!("a text size must be within 0..={MAX_POINTS} points, got {points}"),
                ));
            }
            points
        }
    };
    let color = color.map(|c| ctx.color(c)).transpose()?;
    Ok(SceneText { source: source.get_ref().clone(), nodes, size, color })
}

/// An axis or arrow name follows its lines: removed lines hide it, dashed ones dim it.
fn line_hidden(spec: Option<HiddenLines>) -> LabelHidden {
    match spec {
        Some(HiddenLines::Removed) => LabelHidden::Removed,
        Some(HiddenLines::Shown) => LabelHidden::Shown,
        Some(HiddenLines::Dashed) | None => LabelHidden::Dimmed,
    }
}

/// A `side` key: `"above right"` when absent.
fn side(ctx: &Ctx, value: &Option<Spanned<String>>) -> Result<Side, SceneError> {
    let Some(name) = value else { return Ok(Side::AboveRight) };
    Side::parse(name.get_ref()).ok_or_else(|| {
        let names: Vec<&str> = Side::NAMES.iter().map(|(n, _)| *n).collect();
        ctx.error(
            name.span(),
            format!("unknown side `{}`: expected one of {}", name.get_ref(), names.join(", ")),
        )
    })
}

fn label(ctx: &Ctx, spec: &LabelSpec, objects: &[SceneObject]) -> Result<SceneLabel, SceneError> {
    let side = side(ctx, &spec.side)?;
    let offset = match &spec.offset {
        None => Vec2::ZERO,
        Some(value) => {
            let offset = Vec2::from_array(*value.get_ref());
            if !offset.is_finite() {
                return Err(ctx.error(value.span(), format!("the label offset must be finite, got {offset}")));
            }
            offset
        }
    };
    Ok(SceneLabel {
        object: frame_of(ctx, "label", &spec.object, objects)?,
        at: ctx.vec3(&spec.at, "the label's `at`")?,
        text: text(ctx, &spec.text, spec.size.as_ref(), spec.color.as_ref(), LABEL_SIZE)?,
        placement: LabelPlacement::Side(side),
        offset,
        hidden: spec.hidden.unwrap_or(LabelHidden::Removed),
        halo: spec.halo,
    })
}

fn position(
    ctx: &Ctx,
    value: &Option<Spanned<String>>,
    default: ImagePosition,
) -> Result<ImagePosition, SceneError> {
    let Some(name) = value else { return Ok(default) };
    ImagePosition::parse(name.get_ref()).ok_or_else(|| {
        let names: Vec<&str> = ImagePosition::NAMES.iter().map(|(n, _)| *n).collect();
        ctx.error(
            name.span(),
            format!("unknown position `{}`: expected one of {}", name.get_ref(), names.join(", ")),
        )
    })
}

fn caption(ctx: &Ctx, spec: &CaptionSpec) -> Result<Caption, SceneError> {
    let position = position(ctx, &spec.position, ImagePosition::Top)?;
    let default_size = if matches!(position, ImagePosition::Top) { TITLE_SIZE } else { NOTE_SIZE };
    let text = text(ctx, &spec.text, spec.size.as_ref(), spec.color.as_ref(), default_size)?;
    Ok(Caption { text, position })
}

fn legend(ctx: &Ctx, spec: &LegendSpec) -> Result<Legend, SceneError> {
    let position = position(ctx, &spec.position, ImagePosition::TopRight)?;
    if matches!(position, ImagePosition::Top | ImagePosition::Bottom) {
        let span = spec.position.as_ref().map_or(spec.entries.span(), |p| p.span());
        return Err(ctx.error(
            span,
            "a legend goes in a corner: `top left`, `top right`, `bottom left` or `bottom right`",
        ));
    }
    let rows = spec.entries.get_ref();
    if !(1..=MAX_LEGEND_ENTRIES).contains(&rows.len()) {
        let message = format!("a legend needs 1..={MAX_LEGEND_ENTRIES} entries, got {}", rows.len());
        return Err(ctx.error(spec.entries.span(), message));
    }
    let entries = rows
        .iter()
        .map(|row| {
            let row = row.get_ref();
            Ok((ctx.color(&row.color)?, text(ctx, &row.text, spec.size.as_ref(), None, NOTE_SIZE)?))
        })
        .collect::<Result<_, SceneError>>()?;
    Ok(Legend { position, entries })
}

/// Step captions, whose frames must increase and lie in `0..frame_count`.
fn steps(
    ctx: &Ctx,
    specs: &[Spanned<StepCaptionSpec>],
    frame_count: u32,
) -> Result<Vec<StepCaption>, SceneError> {
    let mut steps: Vec<StepCaption> = Vec::with_capacity(specs.len());
    for spec in specs {
        let spec = spec.get_ref();
        let frame = *spec.frame.get_ref();
        if frame >= frame_count {
            let message =
                format!("caption frame {frame} is past the last frame ({})", frame_count.saturating_sub(1));
            return Err(ctx.error(spec.frame.span(), message));
        }
        if let Some(previous) = steps.last().filter(|p| p.frame >= frame) {
            let message = format!("caption frames must increase: {frame} follows {}", previous.frame);
            return Err(ctx.error(spec.frame.span(), message));
        }
        steps.push(StepCaption { frame, text: text(ctx, &spec.text, spec.size.as_ref(), None, NOTE_SIZE)? });
    }
    Ok(steps)
}
