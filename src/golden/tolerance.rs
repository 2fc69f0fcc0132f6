//! How different two images may be and still pass.

use super::metric::Metric;

/// The largest number of differing pixels an image may have and still pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Limit {
    /// At most this many differing pixels.
    MaxPixels(u64),
    /// At most this fraction (0..=1) of all pixels differ.
    MaxRatio(f64),
}

/// A tolerance setting was out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ToleranceError {
    /// The ratio was not a finite number in 0..=1.
    #[error("the differing-pixel ratio must be a number in 0..=1, got {0}")]
    BadRatio(f64),
}

impl Limit {
    /// A ratio limit, checked to be finite and in 0..=1.
    ///
    /// ```
    /// use gimbal::golden::Limit;
    /// assert!(Limit::max_ratio(0.01).is_ok());
    /// assert!(Limit::max_ratio(1.5).is_err());
    /// assert!(Limit::max_ratio(f64::NAN).is_err());
    /// ```
    pub fn max_ratio(ratio: f64) -> Result<Self, ToleranceError> {
        if ratio.is_finite() && (0.0..=1.0).contains(&ratio) {
            Ok(Self::MaxRatio(ratio))
        } else {
            Err(ToleranceError::BadRatio(ratio))
        }
    }

    /// Whether `differing` of `total` pixels is within this limit.
    /// A NaN ratio limit (only reachable by building the variant directly) never passes.
    ///
    /// ```
    /// use gimbal::golden::Limit;
    /// assert!(Limit::MaxPixels(3).allows(3, 100));
    /// assert!(!Limit::MaxPixels(3).allows(4, 100));
    /// assert!(Limit::MaxRatio(0.04).allows(4, 100));
    /// assert!(!Limit::MaxRatio(0.04).allows(5, 100));
    /// ```
    pub fn allows(&self, differing: u64, total: u64) -> bool {
        match *self {
            Self::MaxPixels(max) => differing <= max,
            // Compare counts, not a rounded ratio: differing ≤ r · total.
            Self::MaxRatio(max) => (differing as f64) <= max * total as f64,
        }
    }
}

impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::MaxPixels(n) => write!(f, "at most {n} differing pixels"),
            Self::MaxRatio(r) => write!(f, "at most {} % differing pixels", r * 100.0),
        }
    }
}

/// How two images are compared and when they pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// [`Metric::Exact`]: a pixel differs when any channel differs by more than this (0..=255).
    /// The other metrics carry their own threshold.
    pub threshold: u8,
    /// How many differing pixels are allowed ([`Metric::Flip`] passes on its own rule instead).
    pub limit: Limit,
    /// Ignore differing pixels that are anti-aliased edges: in both images for
    /// [`Metric::Exact`], in either image (pixelmatch's `includeAA: false`) for
    /// [`Metric::Yiq`] and [`Metric::Oklab`]; FLIP has no such test.
    pub ignore_anti_aliasing: bool,
    /// The distance that decides whether a pixel differs.
    pub metric: Metric,
}

impl Tolerance {
    /// Bit-exact: threshold 0, no differing pixel, anti-aliasing counted.
    pub const EXACT: Self =
        Self { threshold: 0, limit: Limit::MaxPixels(0), ignore_anti_aliasing: false, metric: Metric::Exact };

    /// The default tolerance, [`Tolerance::EXACT`]: our renderer is deterministic.
    ///
    /// ```
    /// let t = gimbal::golden::Tolerance::exact();
    /// assert_eq!(t.threshold, 0);
    /// assert_eq!(t.limit, gimbal::golden::Limit::MaxPixels(0));
    /// ```
    pub const fn exact() -> Self {
        Self::EXACT
    }
}

impl Default for Tolerance {
    fn default() -> Self {
        Self::EXACT
    }
}

impl std::fmt::Display for Tolerance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.metric {
            Metric::Exact => write!(f, "{}, channel threshold {}", self.limit, self.threshold)?,
            Metric::Flip(_) => write!(f, "{}", self.metric)?,
            _ => write!(f, "{}, {}", self.limit, self.metric)?,
        }
        if self.ignore_anti_aliasing {
            write!(f, ", anti-aliased edges ignored")?;
        }
        Ok(())
    }
}
