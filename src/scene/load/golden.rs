//! `[golden]`: the frame a golden shows and how exactly it must match.

use toml::Spanned;

use super::context::Ctx;
use crate::golden::{Metric, MetricChoice, MetricError};
use crate::scene::error::SceneError;
use crate::scene::golden::GoldenSettings;
use crate::scene::model::GoldenSpec;

pub(super) fn golden(
    ctx: &Ctx,
    spec: &Spanned<GoldenSpec>,
    frame_count: u32,
) -> Result<GoldenSettings, SceneError> {
    let table = spec.get_ref();
    let frame = match &table.frame {
        Some(f) if *f.get_ref() >= frame_count => {
            let message =
                format!("golden frame {} is outside the scene's frames 0..{frame_count}", f.get_ref());
            return Err(ctx.error(f.span(), message));
        }
        Some(f) => *f.get_ref(),
        None => 0,
    };
    if let Some(ratio) = &table.max_diff_ratio {
        if table.max_diff_pixels.is_some() {
            return Err(ctx.error(ratio.span(), "give `max_diff_pixels` or `max_diff_ratio`, not both"));
        }
        let r = *ratio.get_ref();
        if !(r.is_finite() && (0.0..=1.0).contains(&r)) {
            return Err(ctx.error(ratio.span(), format!("max_diff_ratio must be in 0..=1, got {r}")));
        }
    }
    let (metric, threshold) = metric(ctx, table)?;
    let settings = GoldenSettings {
        frame,
        threshold,
        metric,
        max_diff_pixels: table.max_diff_pixels,
        max_diff_ratio: table.max_diff_ratio.as_ref().map(|r| *r.get_ref()),
        aa: table.aa,
        reason: table.reason.clone().filter(|r| !r.trim().is_empty()),
    };
    if !settings.is_exact() && settings.reason.is_none() {
        let message = "a golden tolerance needs `reason = \"...\"` saying why the image may differ";
        return Err(ctx.error(spec.span(), message));
    }
    Ok(settings)
}

/// The table's metric and the exact metric's channel threshold, checked;
/// an error points at the key it is about.
fn metric(ctx: &Ctx, table: &GoldenSpec) -> Result<(Metric, u8), SceneError> {
    let value = |key: &Option<Spanned<f64>>| key.as_ref().map(|v| *v.get_ref());
    let choice = MetricChoice {
        name: table.metric.as_ref().map(|m| *m.get_ref()).unwrap_or_default(),
        threshold: value(&table.threshold),
        percentile: value(&table.percentile),
        pixels_per_degree: value(&table.ppd),
    };
    choice.resolve().map_err(|error| {
        let key = match &error {
            MetricError::BadPercentile(_) => table.percentile.as_ref().map(Spanned::span),
            MetricError::BadPixelsPerDegree(_) => table.ppd.as_ref().map(Spanned::span),
            MetricError::FlipOnly { setting: "percentile", .. } => {
                table.percentile.as_ref().map(Spanned::span)
            }
            MetricError::FlipOnly { .. } => table.ppd.as_ref().map(Spanned::span),
            _ => table.threshold.as_ref().map(Spanned::span),
        };
        let span = key.or_else(|| table.metric.as_ref().map(Spanned::span)).unwrap_or(0..0);
        ctx.error(span, format!("[golden] {error}"))
    })
}
