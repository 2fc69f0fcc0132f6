//! FLIP's pooled figures, as the reference tool reports them: the mean, the
//! maximum, and *weighted* percentiles, where each pixel counts by its own
//! error, so the weighted median is the error below which half of the total
//! error lies (NVlabs/flip `pooling.h`: sort, then the first value whose running
//! sum exceeds `p` of the total).

/// FLIP's summary of an error map.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FlipFigures {
    /// The mean error (the reference's f32 running sum over rows, divided by the pixel count).
    pub mean: f64,
    /// The weighted median.
    pub weighted_median: f64,
    /// The weighted first quartile.
    pub first_quartile: f64,
    /// The weighted third quartile.
    pub third_quartile: f64,
    /// The largest error.
    pub max: f64,
}

impl FlipFigures {
    /// Pools `errors` (all in 0..=1). An empty map has every figure 0.
    pub fn of(errors: &[f32]) -> Self {
        if errors.is_empty() {
            return Self {
                mean: 0.0,
                weighted_median: 0.0,
                first_quartile: 0.0,
                third_quartile: 0.0,
                max: 0.0,
            };
        }
        // The reference sums in f32, in row order; doing the same keeps the means equal.
        let sum_f32: f32 = errors.iter().fold(0.0f32, |sum, &e| sum + e);
        let mean = f64::from(sum_f32 / errors.len() as f32);
        let mut sorted = errors.to_vec();
        sorted.sort_unstable_by(f32::total_cmp);
        let total: f64 = sorted.iter().map(|&e| f64::from(e)).sum();
        let max = f64::from(*sorted.last().unwrap_or(&0.0));
        Self {
            mean,
            weighted_median: weighted_percentile(&sorted, total, 0.5),
            first_quartile: weighted_percentile(&sorted, total, 0.25),
            third_quartile: weighted_percentile(&sorted, total, 0.75),
            max,
        }
    }

    /// The weighted percentile `p` (0..=1) of `errors`.
    pub fn weighted_percentile_of(errors: &[f32], p: f64) -> f64 {
        let mut sorted = errors.to_vec();
        sorted.sort_unstable_by(f32::total_cmp);
        let total: f64 = sorted.iter().map(|&e| f64::from(e)).sum();
        weighted_percentile(&sorted, total, p)
    }
}

/// The first sorted value whose running sum exceeds `p · total` (0 when all are 0).
fn weighted_percentile(sorted: &[f32], total: f64, p: f64) -> f64 {
    let mut running = 0.0;
    for &value in sorted {
        running += f64::from(value);
        if running > p * total {
            return f64::from(value);
        }
    }
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weighted_percentiles_count_by_error() {
        // Errors 0.1 ×6 and 0.9 ×1: total 1.5; half of it (0.75) is passed
        // inside the 0.9 pixel, so the weighted median is 0.9, not 0.1.
        let errors = [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.9];
        let figures = FlipFigures::of(&errors);
        assert_eq!(figures.weighted_median, f64::from(0.9f32));
        assert_eq!(figures.first_quartile, f64::from(0.1f32));
        assert_eq!(figures.max, f64::from(0.9f32));
        assert!((figures.mean - 1.5 / 7.0).abs() < 1e-6);
    }

    #[test]
    fn zero_map() {
        let figures = FlipFigures::of(&[0.0; 5]);
        assert_eq!((figures.mean, figures.weighted_median, figures.max), (0.0, 0.0, 0.0));
    }
}
