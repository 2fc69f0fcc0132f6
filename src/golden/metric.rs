//! Which distance decides that two pixels (or two images) differ.
//!
//! * [`Metric::Exact`]: gimbal's own, a per-channel byte threshold
//!   ([`Tolerance::threshold`](super::Tolerance::threshold)); right for a
//!   deterministic renderer's byte-exact goldens.
//! * [`Metric::Yiq`]: pixelmatch 5–7's perceptual YIQ distance (what
//!   Playwright's `toHaveScreenshot({ threshold })` uses).
//! * [`Metric::Oklab`]: pixelmatch 8's toe-corrected OKLab HyAB distance.
//! * [`Metric::Flip`]: NVIDIA's LDR-ꟻLIP error map, pooled to a mean or a
//!   weighted percentile, see [`FlipMap`](super::FlipMap).
//!
//! `docs/golden-metrics.md` says which one to choose for which job.

use std::fmt;

/// pixelmatch's default threshold (both 7 and 8).
pub(crate) const PIXELMATCH_DEFAULT_THRESHOLD: f64 = 0.1;

/// The default FLIP pass rule: a mean FLIP error of at most this.
pub(crate) const FLIP_DEFAULT_MAX_MEAN: f64 = 0.05;

/// FLIP's default observer: 0.7 m from a 0.7 m wide, 3840-pixel monitor,
/// `0.7 · (3840 / 0.7) · π / 180` ≈ 67.02 pixels per degree (as the reference computes it, in f32).
pub(crate) fn flip_default_pixels_per_degree() -> f64 {
    // The reference's π literal, 3.14159265358979f, is exactly f32's PI.
    let pi = std::f32::consts::PI;
    f64::from(0.7f32 * (3840.0f32 / 0.7f32) * (pi / 180.0f32))
}

/// How FLIP's error map decides pass or fail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlipPass {
    /// The mean FLIP error is at most `max`.
    Mean {
        /// Largest mean error that passes, 0..=1.
        max: f64,
    },
    /// The weighted `percentile` (0..=1; 0.5 is FLIP's weighted median) is at most `max`.
    Percentile {
        /// Which weighted percentile, 0..=1.
        percentile: f64,
        /// Largest value of it that passes, 0..=1.
        max: f64,
    },
}

impl FlipPass {
    /// The error value a pixel must exceed to be counted as differing (for the count only).
    pub fn max(&self) -> f64 {
        match *self {
            Self::Mean { max } | Self::Percentile { max, .. } => max,
        }
    }
}

/// FLIP's settings: the observer and the pass rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlipRule {
    /// Pixels per degree of visual angle (by default 67.02: a 0.7 m wide 3840-pixel monitor seen from 0.7 m).
    pub pixels_per_degree: f64,
    /// When the image passes.
    pub pass: FlipPass,
}

impl Default for FlipRule {
    fn default() -> Self {
        Self {
            pixels_per_degree: flip_default_pixels_per_degree(),
            pass: FlipPass::Mean { max: FLIP_DEFAULT_MAX_MEAN },
        }
    }
}

/// The comparison metric and its own threshold.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Metric {
    /// Per-channel bytes: a pixel differs when a channel differs by more than
    /// [`Tolerance::threshold`](super::Tolerance::threshold).
    #[default]
    Exact,
    /// pixelmatch 5–7's YIQ distance; `threshold` in 0..=1 (pixelmatch's default 0.1, Playwright's 0.2).
    Yiq {
        /// pixelmatch's `threshold`.
        threshold: f64,
    },
    /// pixelmatch 8's OKLab HyAB distance; `threshold` in 0..=1 (1 is black against white).
    Oklab {
        /// pixelmatch 8's `threshold`.
        threshold: f64,
    },
    /// LDR-ꟻLIP.
    Flip(FlipRule),
}

/// The name of a metric, as `--metric` and a scene's `[golden] metric` spell it.
///
/// ```
/// use gimbal::golden::MetricName;
/// assert_eq!("oklab".parse::<MetricName>(), Ok(MetricName::Oklab));
/// assert_eq!(MetricName::Flip.to_string(), "flip");
/// let error = "ssim".parse::<MetricName>().unwrap_err();
/// assert_eq!(error.to_string(), "unknown metric `ssim`; expected one of exact, yiq, oklab, flip");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MetricName {
    /// [`Metric::Exact`].
    #[default]
    Exact,
    /// [`Metric::Yiq`].
    Yiq,
    /// [`Metric::Oklab`].
    Oklab,
    /// [`Metric::Flip`].
    Flip,
}

crate::keywords!(MetricName, "metric", {
    "exact" => MetricName::Exact,
    "yiq" => MetricName::Yiq,
    "oklab" => MetricName::Oklab,
    "flip" => MetricName::Flip,
});

/// Written as its keyword (`gimbal diff --json` reports `"metric": "yiq"`).
impl serde::Serialize for MetricName {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

/// A metric setting was out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MetricError {
    /// The exact metric's threshold is a whole number of channel steps.
    #[error("the exact metric's threshold is a channel step 0..=255, got {0}")]
    BadChannelThreshold(f64),
    /// A perceptual threshold must lie in 0..=1.
    #[error("the {metric} threshold must be a number in 0..=1, got {value}")]
    BadThreshold {
        /// Which metric.
        metric: MetricName,
        /// The value given.
        value: f64,
    },
    /// The FLIP percentile must lie in 0..=1.
    #[error("the FLIP percentile must be a number in 0..=1, got {0}")]
    BadPercentile(f64),
    /// Pixels per degree must be a positive finite number.
    #[error("pixels per degree must be a positive number, got {0}")]
    BadPixelsPerDegree(f64),
    /// A setting that only one metric reads was given with another.
    #[error("`{setting}` only applies to --metric flip, not {metric}")]
    FlipOnly {
        /// The setting's name.
        setting: &'static str,
        /// The metric chosen.
        metric: MetricName,
    },
}

/// The user's metric choice before validation: a name, an optional
/// threshold, and FLIP's optional percentile and pixels per degree.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MetricChoice {
    /// Which metric.
    pub name: MetricName,
    /// Its threshold: channel steps for `exact`, 0..=1 otherwise; `None` for the metric's default.
    pub threshold: Option<f64>,
    /// FLIP: pass on this weighted percentile instead of the mean.
    pub percentile: Option<f64>,
    /// FLIP: pixels per degree instead of 67.
    pub pixels_per_degree: Option<f64>,
}

impl MetricChoice {
    /// Checks the choice and returns the metric and the exact metric's
    /// channel threshold (0 for the other metrics).
    ///
    /// ```
    /// use gimbal::golden::{Metric, MetricChoice, MetricName};
    /// let yiq = MetricChoice { name: MetricName::Yiq, threshold: Some(0.2), ..Default::default() };
    /// assert_eq!(yiq.resolve(), Ok((Metric::Yiq { threshold: 0.2 }, 0)));
    /// let bad = MetricChoice { name: MetricName::Oklab, threshold: Some(3.0), ..Default::default() };
    /// assert!(bad.resolve().is_err());
    /// let exact = MetricChoice { threshold: Some(8.0), ..Default::default() };
    /// assert_eq!(exact.resolve(), Ok((Metric::Exact, 8)));
    /// ```
    pub fn resolve(&self) -> Result<(Metric, u8), MetricError> {
        if self.name != MetricName::Flip {
            if self.percentile.is_some() {
                return Err(MetricError::FlipOnly { setting: "percentile", metric: self.name });
            }
            if self.pixels_per_degree.is_some() {
                return Err(MetricError::FlipOnly { setting: "ppd", metric: self.name });
            }
        }
        let unit = |default: f64| -> Result<f64, MetricError> {
            let value = self.threshold.unwrap_or(default);
            if value.is_finite() && (0.0..=1.0).contains(&value) {
                Ok(value)
            } else {
                Err(MetricError::BadThreshold { metric: self.name, value })
            }
        };
        match self.name {
            MetricName::Exact => {
                let value = self.threshold.unwrap_or(0.0);
                if value.fract() != 0.0 || !(0.0..=255.0).contains(&value) {
                    return Err(MetricError::BadChannelThreshold(value));
                }
                Ok((Metric::Exact, value as u8))
            }
            MetricName::Yiq => Ok((Metric::Yiq { threshold: unit(PIXELMATCH_DEFAULT_THRESHOLD)? }, 0)),
            MetricName::Oklab => Ok((Metric::Oklab { threshold: unit(PIXELMATCH_DEFAULT_THRESHOLD)? }, 0)),
            MetricName::Flip => {
                let max = unit(FLIP_DEFAULT_MAX_MEAN)?;
                let pass = match self.percentile {
                    None => FlipPass::Mean { max },
                    Some(p) if p.is_finite() && (0.0..=1.0).contains(&p) => {
                        FlipPass::Percentile { percentile: p, max }
                    }
                    Some(p) => return Err(MetricError::BadPercentile(p)),
                };
                let ppd = self.pixels_per_degree.unwrap_or_else(flip_default_pixels_per_degree);
                if !(ppd.is_finite() && ppd > 0.0) {
                    return Err(MetricError::BadPixelsPerDegree(ppd));
                }
                Ok((Metric::Flip(FlipRule { pixels_per_degree: ppd, pass }), 0))
            }
        }
    }
}

impl Metric {
    /// The metric's name.
    pub fn name(&self) -> MetricName {
        match self {
            Self::Exact => MetricName::Exact,
            Self::Yiq { .. } => MetricName::Yiq,
            Self::Oklab { .. } => MetricName::Oklab,
            Self::Flip(_) => MetricName::Flip,
        }
    }
}

impl fmt::Display for Metric {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Exact => write!(f, "exact"),
            Self::Yiq { threshold } => write!(f, "yiq threshold {threshold}"),
            Self::Oklab { threshold } => write!(f, "oklab threshold {threshold}"),
            Self::Flip(rule) => {
                match rule.pass {
                    FlipPass::Mean { max } => write!(f, "flip mean ≤ {max}")?,
                    FlipPass::Percentile { percentile, max } => {
                        write!(f, "flip weighted {} % percentile ≤ {max}", percentile * 100.0)?
                    }
                }
                write!(f, " at {:.2} px/°", rule.pixels_per_degree)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_pixels_per_degree_is_about_67() {
        let ppd = flip_default_pixels_per_degree();
        assert!((ppd - 67.0206).abs() < 1e-3, "{ppd}");
    }

    #[test]
    fn flip_only_settings_are_refused_elsewhere() {
        let choice = MetricChoice { name: MetricName::Yiq, percentile: Some(0.5), ..Default::default() };
        assert!(matches!(choice.resolve(), Err(MetricError::FlipOnly { .. })));
        let choice = MetricChoice { name: MetricName::Exact, threshold: Some(1.5), ..Default::default() };
        assert_eq!(choice.resolve(), Err(MetricError::BadChannelThreshold(1.5)));
    }

    #[test]
    fn flip_percentile_rule() {
        let choice = MetricChoice {
            name: MetricName::Flip,
            threshold: Some(0.2),
            percentile: Some(0.75),
            pixels_per_degree: Some(40.0),
        };
        let (metric, _) = choice.resolve().unwrap();
        assert_eq!(
            metric,
            Metric::Flip(FlipRule {
                pixels_per_degree: 40.0,
                pass: FlipPass::Percentile { percentile: 0.75, max: 0.2 }
            })
        );
        let bad = MetricChoice { pixels_per_degree: Some(0.0), ..choice };
        assert!(bad.resolve().is_err());
    }
}
