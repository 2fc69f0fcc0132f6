//! FLIP's separable filters (NVlabs/flip, `misc/separatedConvolutions.pdf`):
//! the contrast sensitivity functions of the YCxCz channels as Gaussians in
//! visual degrees (sum of two for the blue-yellow channel, split into two
//! separable passes), and the edge and point detectors (first and second
//! derivatives of a Gaussian of standard deviation `0.5 · w · ppd`).

use rayon::prelude::*;

/// The reference's π (`3.14159265358979f`) is this f32.
const PI: f32 = std::f32::consts::PI;

/// FLIP's CSF constants `(a₁, b₁)` per channel Y, Cx, Cz and the second Cz Gaussian `(a₂, b₂)`.
const A1: [f32; 3] = [1.0, 1.0, 34.1];
const B1: [f32; 3] = [0.0047, 0.0053, 0.04];
const A2_CZ: f32 = 13.5;
const B2_CZ: f32 = 0.025;
/// The largest scale parameter, which sets the spatial filter's radius.
const B_MAX: f32 = 0.04;

/// FLIP's feature width `w` (in degrees).
pub(super) const FEATURE_WIDTH: f32 = 0.082;

/// `a · √(π/b) · exp(−π² x² / b)`: the CSF Gaussian at `x2 = x²` degrees².
fn csf(x2: f32, a: f32, b: f32) -> f32 {
    let pi_sq = PI * PI;
    a * (PI / b).sqrt() * libm::expf(-pi_sq * x2 / b)
}

/// The square-root-weighted Gaussian used to separate the sum of two Gaussians.
fn csf_sqrt(x2: f32, a: f32, b: f32) -> f32 {
    let pi_sq = PI * PI;
    (a * (PI / b).sqrt()).sqrt() * libm::expf(-pi_sq * x2 / b)
}

/// The spatial (CSF) filter taps: Y, Cx, and the two Cz parts, each `2r + 1` long.
pub(super) struct SpatialFilters {
    pub y: Vec<f32>,
    pub cx: Vec<f32>,
    pub cz1: Vec<f32>,
    pub cz2: Vec<f32>,
}

/// The radius covering three standard deviations of the widest CSF Gaussian.
fn spatial_radius(ppd: f32) -> usize {
    let pi_sq = PI * PI;
    libm::ceilf(3.0 * (B_MAX / (2.0 * pi_sq)).sqrt() * ppd) as usize
}

/// The normalised CSF filters at `ppd` pixels per degree.
pub(super) fn spatial_filters(ppd: f32) -> SpatialFilters {
    let radius = spatial_radius(ppd);
    let delta_x = 1.0 / ppd;
    let mut filters = SpatialFilters { y: vec![], cx: vec![], cz1: vec![], cz2: vec![] };
    let mut sums = [0.0f32; 4];
    for i in 0..=2 * radius {
        let x = (i as f32 - radius as f32) * delta_x;
        let x2 = x * x;
        let taps = [
            csf(x2, A1[0], B1[0]),
            csf(x2, A1[1], B1[1]),
            csf_sqrt(x2, A1[2], B1[2]),
            csf_sqrt(x2, A2_CZ, B2_CZ),
        ];
        for (sum, tap) in sums.iter_mut().zip(taps) {
            *sum += tap;
        }
        filters.y.push(taps[0]);
        filters.cx.push(taps[1]);
        filters.cz1.push(taps[2]);
        filters.cz2.push(taps[3]);
    }
    // Y and Cx sum to one; the two Cz parts together to one (in the squared sense).
    let (norm_y, norm_cx) = (1.0 / sums[0], 1.0 / sums[1]);
    let norm_cz = 1.0 / (sums[2] * sums[2] + sums[3] * sums[3]).sqrt();
    filters.y.iter_mut().for_each(|t| *t *= norm_y);
    filters.cx.iter_mut().for_each(|t| *t *= norm_cx);
    filters.cz1.iter_mut().for_each(|t| *t *= norm_cz);
    filters.cz2.iter_mut().for_each(|t| *t *= norm_cz);
    filters
}

/// The feature filters: Gaussian, its first and its second derivative.
pub(super) struct FeatureFilters {
    pub gaussian: Vec<f32>,
    pub first: Vec<f32>,
    pub second: Vec<f32>,
}

/// The edge/point detection filters at `ppd`: the Gaussian sums to 1, the
/// derivatives' positive and negative taps to +1 and −1.
pub(super) fn feature_filters(ppd: f32) -> FeatureFilters {
    let sd = 0.5 * FEATURE_WIDTH * ppd;
    let radius = libm::ceilf(3.0 * sd) as i64;
    let mut filters = FeatureFilters { gaussian: vec![], first: vec![], second: vec![] };
    let (mut g_sum, mut d_pos, mut d_neg, mut dd_pos, mut dd_neg) = (0.0f32, 0.0f32, 0.0f32, 0.0f32, 0.0f32);
    for i in -radius..=radius {
        let x = i as f32;
        let g = libm::expf(-(x * x) / (2.0 * sd * sd));
        g_sum += g;
        let dg = -x * g;
        if dg > 0.0 {
            d_pos += dg
        } else {
            d_neg -= dg
        }
        let ddg = (x * x / (sd * sd) - 1.0) * g;
        if ddg > 0.0 {
            dd_pos += ddg
        } else {
            dd_neg -= ddg
        }
        filters.gaussian.push(g);
        filters.first.push(dg);
        filters.second.push(ddg);
    }
    filters.gaussian.iter_mut().for_each(|t| *t /= g_sum);
    filters.first.iter_mut().for_each(|t| *t /= if *t > 0.0 { d_pos } else { d_neg });
    filters.second.iter_mut().for_each(|t| *t /= if *t > 0.0 { dd_pos } else { dd_neg });
    filters
}

/// One plane of f32 values, row-major.
pub(super) struct Plane {
    pub width: usize,
    pub height: usize,
    pub values: Vec<f32>,
}

/// Convolves every row of `input` with `taps` (odd length), replicating the edge
/// pixels. Each output is summed in tap order from zero, as the reference does.
pub(super) fn convolve_rows(input: &Plane, taps: &[f32]) -> Plane {
    let (width, radius) = (input.width, taps.len() / 2);
    let mut out = vec![0.0f32; input.values.len()];
    if width == 0 {
        return Plane { width, height: input.height, values: out };
    }
    out.par_chunks_mut(width).zip(input.values.par_chunks(width)).for_each(|(out_row, row)| {
        let padded: Vec<f32> = (0..width + 2 * radius)
            .map(|i| row[(i as isize - radius as isize).clamp(0, width as isize - 1) as usize])
            .collect();
        for (k, &tap) in taps.iter().enumerate() {
            for (o, &v) in out_row.iter_mut().zip(&padded[k..k + width]) {
                *o += tap * v;
            }
        }
    });
    Plane { width, height: input.height, values: out }
}

/// Convolves every column of `input` with `taps`, replicating the edge rows.
pub(super) fn convolve_columns(input: &Plane, taps: &[f32]) -> Plane {
    let (width, height, radius) = (input.width, input.height, taps.len() as isize / 2);
    let mut out = vec![0.0f32; input.values.len()];
    if width == 0 {
        return Plane { width, height, values: out };
    }
    out.par_chunks_mut(width).enumerate().for_each(|(y, out_row)| {
        for (k, &tap) in taps.iter().enumerate() {
            let source = (y as isize + k as isize - radius).clamp(0, height as isize - 1) as usize;
            let row = &input.values[source * width..(source + 1) * width];
            for (o, &v) in out_row.iter_mut().zip(row) {
                *o += tap * v;
            }
        }
    });
    Plane { width, height, values: out }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radii_at_67_ppd() {
        let ppd = 67.02064;
        assert_eq!(spatial_filters(ppd).y.len(), 2 * 10 + 1);
        assert_eq!(feature_filters(ppd).gaussian.len(), 2 * 9 + 1);
    }

    #[test]
    fn filters_are_normalised() {
        let f = feature_filters(67.0);
        let sum: f32 = f.gaussian.iter().sum();
        assert!((sum - 1.0).abs() < 1e-5);
        let positive: f32 = f.first.iter().filter(|t| **t > 0.0).sum();
        assert!((positive - 1.0).abs() < 1e-5);
        let s = spatial_filters(67.0);
        assert!((s.y.iter().sum::<f32>() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn convolution_of_a_constant_is_the_constant() {
        let plane = Plane { width: 5, height: 3, values: vec![2.0; 15] };
        let taps = [0.25, 0.5, 0.25];
        let rows = convolve_rows(&plane, &taps);
        let both = convolve_columns(&rows, &taps);
        assert!(both.values.iter().all(|v| (*v - 2.0).abs() < 1e-6));
    }
}
