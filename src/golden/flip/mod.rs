//! LDR-ꟻLIP, NVIDIA's perceptual error map for images seen one after the
//! other: P. Andersson, J. Nilsson, T. Akenine-Möller, M. Oskarsson,
//! K. Åström and M. D. Fairchild, "ꟻLIP: A Difference Evaluator for
//! Alternating Images", Proc. ACM Comput. Graph. Interact. Tech. (HPG) 3(2), 2020.
//! Written from the paper and the description of NVIDIA's reference
//! implementation (NVlabs/flip, BSD-3-Clause; the `flip-evaluator` package on PyPI).
//!
//! Per pixel, FLIP's error in 0..=1 is `ΔE_c ^ (1 − ΔE_f)`:
//!
//! * the **colour** difference `ΔE_c`: both images, in the opponent space
//!   YCxCz, are filtered by the contrast sensitivity of the eye at the
//!   viewing distance (pixels per degree), taken to Hunt-adjusted CIELAB and
//!   compared with HyAB, raised to `q_c = 0.7` and remapped so that 95 % of
//!   the range covers differences up to `p_c = 0.4` of the largest;
//! * the **feature** difference `ΔE_f`: edges and points (first and second
//!   derivatives of a Gaussian of width `0.082°`) of the luminance, compared
//!   and raised to `q_f = 0.5`; a missing or extra edge amplifies the colour error.
//!
//! The images are read as sRGB with their alpha ignored, as the reference
//! does when it loads a PNG. Arithmetic is f32 like the reference's, and the
//! mean is its sequential f32 sum, so `tests/metrics_reference.rs` can hold
//! gimbal's mean to within 1e-4 of `flip_evaluator.evaluate(…, "LDR")`.
//!
//! ```
//! use gimbal::golden::{FlipError, FlipMap};
//! use image::{Rgba, RgbaImage};
//! let grey = RgbaImage::from_pixel(8, 8, Rgba([128, 128, 128, 255]));
//! let same = FlipMap::evaluate(&grey, &grey, 67.0).unwrap();
//! assert_eq!(same.figures.mean, 0.0);
//! let white = RgbaImage::from_pixel(8, 8, Rgba([255, 255, 255, 255]));
//! let far = FlipMap::evaluate(&grey, &white, 67.0).unwrap();
//! assert!(far.figures.mean > 0.3);
//! let taller = RgbaImage::new(8, 9);
//! assert!(matches!(FlipMap::evaluate(&grey, &taller, 67.0), Err(FlipError::SizeMismatch(_))));
//! ```

mod color;
mod filters;
mod magma;
mod magma_table;
mod pooling;

use image::RgbaImage;
use rayon::prelude::*;

use super::diff::SizeMismatch;
use color::{
    hunt_lab_from_filtered, hyab, linear_from_byte, max_colour_distance, xyz_from_linear, ycxcz_from_xyz,
};
use filters::{Plane, convolve_columns, convolve_rows, feature_filters, spatial_filters};
pub use pooling::FlipFigures;

/// FLIP's exponents and remapping constants (`q_c`, `p_c`, `p_t`, `q_f`).
const QC: f32 = 0.7;
const PC: f32 = 0.4;
const PT: f32 = 0.95;
const QF: f32 = 0.5;

/// FLIP could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FlipError {
    /// The images differ in size.
    #[error(transparent)]
    SizeMismatch(#[from] SizeMismatch),
    /// Pixels per degree must be positive and finite.
    #[error("pixels per degree must be a positive number, got {0}")]
    BadPixelsPerDegree(f64),
}

/// FLIP's per-pixel error map and its pooled figures.
#[derive(Debug, Clone, PartialEq)]
pub struct FlipMap {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The error of each pixel, 0..=1, row-major.
    pub errors: Vec<f32>,
    /// Mean, weighted median and quartiles, maximum.
    pub figures: FlipFigures,
}

impl FlipMap {
    /// LDR-FLIP of `test` against `reference` at `pixels_per_degree`.
    pub fn evaluate(
        reference: &RgbaImage,
        test: &RgbaImage,
        pixels_per_degree: f64,
    ) -> Result<Self, FlipError> {
        if reference.dimensions() != test.dimensions() {
            return Err(SizeMismatch { expected: reference.dimensions(), actual: test.dimensions() }.into());
        }
        if !(pixels_per_degree.is_finite() && pixels_per_degree > 0.0) {
            return Err(FlipError::BadPixelsPerDegree(pixels_per_degree));
        }
        let (width, height) = reference.dimensions();
        let ppd = pixels_per_degree as f32;
        let (reference, test) = rayon::join(|| Perceived::of(reference, ppd), || Perceived::of(test, ppd));
        let errors = combine(&reference, &test);
        let figures = FlipFigures::of(&errors);
        Ok(Self { width, height, errors, figures })
    }
}

/// What FLIP keeps of one image: its filtered Hunt-adjusted CIELAB and its
/// edge and point strengths.
struct Perceived {
    lab: Vec<[f32; 3]>,
    edge: Vec<f32>,
    point: Vec<f32>,
}

impl Perceived {
    fn of(image: &RgbaImage, ppd: f32) -> Self {
        let (width, height) = (image.width() as usize, image.height() as usize);
        let [y, cx, cz] = ycxcz_planes(image);
        let plane = |values| Plane { width, height, values };
        let (y, cx, cz) = (plane(y), plane(cx), plane(cz));
        let lab = filtered_lab(&y, &cx, &cz, ppd);
        drop((cx, cz));
        let (edge, point) = features(&y, ppd);
        Self { lab, edge, point }
    }
}

/// The image as three YCxCz planes (sRGB decoded through a byte table, alpha ignored).
fn ycxcz_planes(image: &RgbaImage) -> [Vec<f32>; 3] {
    let table: Vec<f32> = (0..=255u8).map(linear_from_byte).collect();
    let pixels: Vec<[f32; 3]> = image
        .as_raw()
        .par_chunks_exact(4)
        .map(|p| {
            let linear = [table[usize::from(p[0])], table[usize::from(p[1])], table[usize::from(p[2])]];
            ycxcz_from_xyz(xyz_from_linear(linear))
        })
        .collect();
    let channel = |c: usize| pixels.par_iter().map(|p| p[c]).collect();
    [channel(0), channel(1), channel(2)]
}

/// The CSF-filtered image in Hunt-adjusted CIELAB.
fn filtered_lab(y: &Plane, cx: &Plane, cz: &Plane, ppd: f32) -> Vec<[f32; 3]> {
    let taps = spatial_filters(ppd);
    let separable = |plane: &Plane, taps: &[f32]| convolve_columns(&convolve_rows(plane, taps), taps).values;
    let y = separable(y, &taps.y);
    let cx = separable(cx, &taps.cx);
    let cz1 = separable(cz, &taps.cz1);
    let cz2 = separable(cz, &taps.cz2);
    (0..y.len()).into_par_iter().map(|i| hunt_lab_from_filtered([y[i], cx[i], cz1[i] + cz2[i]])).collect()
}

/// Edge and point strengths of the luminance (normalised to 0..=1).
fn features(y: &Plane, ppd: f32) -> (Vec<f32>, Vec<f32>) {
    let taps = feature_filters(ppd);
    let (one_over_116, sixteen_over_116) = (1.0f32 / 116.0, 16.0f32 / 116.0);
    let normalised = Plane {
        width: y.width,
        height: y.height,
        values: y.values.iter().map(|v| v * one_over_116 + sixteen_over_116).collect(),
    };
    let dx = convolve_columns(&convolve_rows(&normalised, &taps.first), &taps.gaussian).values;
    let ddx = convolve_columns(&convolve_rows(&normalised, &taps.second), &taps.gaussian).values;
    let smooth = convolve_rows(&normalised, &taps.gaussian);
    drop(normalised);
    let dy = convolve_columns(&smooth, &taps.first).values;
    let ddy = convolve_columns(&smooth, &taps.second).values;
    let length = |a: &[f32], b: &[f32]| a.par_iter().zip(b).map(|(a, b)| (a * a + b * b).sqrt()).collect();
    (length(&dx, &dy), length(&ddx, &ddy))
}

/// FLIP's error per pixel from the two perceived images.
fn combine(reference: &Perceived, test: &Perceived) -> Vec<f32> {
    let cmax = max_colour_distance(QC);
    let pccmax = PC * cmax;
    let normalisation = 1.0 / 2.0f32.sqrt();
    (0..reference.lab.len())
        .into_par_iter()
        .map(|i| {
            let colour = remap_colour(libm::powf(hyab(reference.lab[i], test.lab[i]), QC), cmax, pccmax);
            let edge = (reference.edge[i] - test.edge[i]).abs();
            let point = (reference.point[i] - test.point[i]).abs();
            let feature = libm::powf(normalisation * edge.max(point), QF);
            libm::powf(colour, 1.0 - feature)
        })
        .collect()
}

/// Maps `[0, p_c·c_max)` onto `[0, p_t)` and the rest onto `[p_t, 1]`.
fn remap_colour(difference: f32, cmax: f32, pccmax: f32) -> f32 {
    if difference < pccmax {
        difference * (PT / pccmax)
    } else {
        PT + ((difference - pccmax) / (cmax - pccmax)) * (1.0 - PT)
    }
}
