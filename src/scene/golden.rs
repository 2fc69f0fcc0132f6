//! `[golden]`: how the golden suite renders and compares this scene. The
//! renderer is deterministic, so the default is one exact frame; a tolerance
//! must say why it is there.

/// A validated `[golden]` table.
///
/// # Guarantees
/// `frame < frame_count`; at most one of `max_diff_pixels` and `max_diff_ratio`,
/// the ratio in `0..=1`; `metric` is validated (its threshold in range);
/// `reason` is non-empty whenever the comparison is not exact.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GoldenSettings {
    /// Which frame of an animated scene the golden image shows.
    pub frame: u32,
    /// [`Metric::Exact`](crate::golden::Metric::Exact): a pixel differs when a channel differs by more than this.
    pub threshold: u8,
    /// The comparison metric with its own threshold (`exact` by default).
    pub metric: crate::golden::Metric,
    /// At most this many differing pixels.
    pub max_diff_pixels: Option<u64>,
    /// At most this fraction of differing pixels.
    pub max_diff_ratio: Option<f64>,
    /// Ignore pixels that are anti-aliased edges in both images.
    pub aa: bool,
    /// Why the comparison is not exact.
    pub reason: Option<String>,
}

impl GoldenSettings {
    /// Whether the comparison is bit-exact (no tolerance at all).
    ///
    /// ```
    /// use gimbal::scene::GoldenSettings;
    /// assert!(GoldenSettings::default().is_exact());
    /// assert!(!GoldenSettings { threshold: 1, ..GoldenSettings::default() }.is_exact());
    /// ```
    pub fn is_exact(&self) -> bool {
        self.threshold == 0
            && self.metric == crate::golden::Metric::Exact
            && self.max_diff_pixels.unwrap_or(0) == 0
            && self.max_diff_ratio.unwrap_or(0.0) == 0.0
            && !self.aa
    }
}

impl GoldenSettings {
    /// The golden library's [`Tolerance`](crate::golden::Tolerance) for these
    /// settings: the scene's threshold, pixel or ratio limit and AA flag.
    ///
    /// ```
    /// use gimbal::golden::{Limit, Tolerance};
    /// use gimbal::scene::GoldenSettings;
    /// assert_eq!(GoldenSettings::default().tolerance(), Tolerance::EXACT);
    /// let loose = GoldenSettings { max_diff_ratio: Some(0.01), reason: Some("why".into()), ..Default::default() };
    /// assert_eq!(loose.tolerance().limit, Limit::MaxRatio(0.01));
    /// ```
    pub fn tolerance(&self) -> crate::golden::Tolerance {
        use crate::golden::Limit;
        // The guarantees above keep the ratio in 0..=1 and give at most one limit.
        let limit = match (self.max_diff_pixels, self.max_diff_ratio) {
            (_, Some(ratio)) => Limit::MaxRatio(ratio),
            (pixels, None) => Limit::MaxPixels(pixels.unwrap_or(0)),
        };
        crate::golden::Tolerance {
            threshold: self.threshold,
            limit,
            ignore_anti_aliasing: self.aa,
            metric: self.metric,
        }
    }
}
