//! FLIP's colour pipeline (Andersson et al., "ꟻLIP: A Difference Evaluator
//! for Alternating Images", HPG 2020, sections 3.1–3.2): sRGB → linear RGB →
//! XYZ (D65) → YCxCz, the opponent space the contrast sensitivity filters work
//! in, and back to CIELAB for the Hunt-adjusted HyAB colour difference.
//!
//! All in f32 with the constants of NVIDIA's reference (NVlabs/flip, BSD-3),
//! so the error map agrees with it to float rounding.

// The reference's literals, kept digit for digit so they can be checked against it; each
// rounds to the same f32 as a shorter one would.
#![allow(clippy::excessive_precision)]

/// D65 white and its reciprocal, as the reference writes them.
const ILLUMINANT: [f32; 3] = [0.950428545, 1.0, 1.088900371];
const INV_ILLUMINANT: [f32; 3] = [1.052156925, 1.0, 0.918357670];

/// sRGB byte → linear RGB, FLIP's `sRGBToLinearRGB` of `byte / 255`.
pub(super) fn linear_from_byte(byte: u8) -> f32 {
    let c = f32::from(byte) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { libm::powf((c + 0.055) / 1.055, 2.4) }
}

/// Linear sRGB → CIE XYZ (D65), the exact rational matrix.
pub(super) fn xyz_from_linear([r, g, b]: [f32; 3]) -> [f32; 3] {
    let a11 = 10135552.0f32 / 24577794.0;
    let a12 = 8788810.0f32 / 24577794.0;
    let a13 = 4435075.0f32 / 24577794.0;
    let a21 = 2613072.0f32 / 12288897.0;
    let a22 = 8788810.0f32 / 12288897.0;
    let a23 = 887015.0f32 / 12288897.0;
    let a31 = 1425312.0f32 / 73733382.0;
    let a32 = 8788810.0f32 / 73733382.0;
    let a33 = 70074185.0f32 / 73733382.0;
    [a11 * r + a12 * g + a13 * b, a21 * r + a22 * g + a23 * b, a31 * r + a32 * g + a33 * b]
}

/// CIE XYZ (D65) → linear sRGB.
fn linear_from_xyz([x, y, z]: [f32; 3]) -> [f32; 3] {
    [
        3.241003275 * x + -1.537398934 * y + -0.498615861 * z,
        -0.969224334 * x + 1.875930071 * y + 0.041554224 * z,
        0.055639423 * x + -0.204011202 * y + 1.057148933 * z,
    ]
}

/// XYZ → YCxCz: `Y = 116·y − 16`, `Cx = 500·(x − y)`, `Cz = 200·(y − z)`
/// on white-normalised XYZ (CIELAB without the cube root).
pub(super) fn ycxcz_from_xyz(xyz: [f32; 3]) -> [f32; 3] {
    let [x, y, z] = [xyz[0] * INV_ILLUMINANT[0], xyz[1] * INV_ILLUMINANT[1], xyz[2] * INV_ILLUMINANT[2]];
    [116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)]
}

/// YCxCz → XYZ, the inverse of [`ycxcz_from_xyz`].
fn xyz_from_ycxcz([l, cx, cz]: [f32; 3]) -> [f32; 3] {
    let y = (l + 16.0) / 116.0;
    let (cx, cz) = (cx / 500.0, cz / 200.0);
    [(y + cx) * ILLUMINANT[0], y * ILLUMINANT[1], (y - cz) * ILLUMINANT[2]]
}

/// XYZ → CIELAB (white-normalised, with the linear segment near black).
fn lab_from_xyz(xyz: [f32; 3]) -> [f32; 3] {
    let delta = 6.0f32 / 29.0;
    let delta_square = delta * delta;
    let delta_cube = delta * delta_square;
    let factor = 1.0 / (3.0 * delta_square);
    let term = 4.0f32 / 29.0;
    let f = |t: f32| if t > delta_cube { libm::cbrtf(t) } else { factor * t + term };
    let x = f(xyz[0] * INV_ILLUMINANT[0]);
    let y = f(xyz[1] * INV_ILLUMINANT[1]);
    let z = f(xyz[2] * INV_ILLUMINANT[2]);
    [116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)]
}

/// Hunt-adjusted CIELAB of a filtered YCxCz colour: back to linear RGB,
/// clamped to the displayable 0..=1, then CIELAB with `a, b` scaled by `0.01·L`
/// (the Hunt effect: chroma is seen less at low luminance).
pub(super) fn hunt_lab_from_filtered(ycxcz: [f32; 3]) -> [f32; 3] {
    let linear = linear_from_xyz(xyz_from_ycxcz(ycxcz)).map(|c| c.clamp(0.0, 1.0));
    let [l, a, b] = lab_from_xyz(xyz_from_linear(linear));
    [l, hunt(l, a), hunt(l, b)]
}

/// The Hunt adjustment of one chroma channel.
fn hunt(luminance: f32, chrominance: f32) -> f32 {
    0.01 * luminance * chrominance
}

/// HyAB: city-block on lightness, Euclidean on chroma.
pub(super) fn hyab(p: [f32; 3], q: [f32; 3]) -> f32 {
    let (da, db) = (p[1] - q[1], p[2] - q[2]);
    (p[0] - q[0]).abs() + (da * da + db * db).sqrt()
}

/// The largest colour difference FLIP expects (green against blue), raised to `q_c`.
pub(super) fn max_colour_distance(qc: f32) -> f32 {
    let hunt_lab = |linear: [f32; 3]| {
        let [l, a, b] = lab_from_xyz(xyz_from_linear(linear));
        [l, hunt(l, a), hunt(l, b)]
    };
    libm::powf(hyab(hunt_lab([0.0, 1.0, 0.0]), hunt_lab([0.0, 0.0, 1.0])), qc)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn white_is_y_100_without_chroma() {
        let white = ycxcz_from_xyz(xyz_from_linear([1.0, 1.0, 1.0]));
        assert!((white[0] - 100.0).abs() < 1e-3, "{white:?}");
        assert!(white[1].abs() < 1e-3 && white[2].abs() < 1e-3, "{white:?}");
    }

    #[test]
    fn ycxcz_round_trips() {
        let colour = [0.2f32, 0.5, 0.7];
        let back = linear_from_xyz(xyz_from_ycxcz(ycxcz_from_xyz(xyz_from_linear(colour))));
        for (a, b) in colour.iter().zip(back) {
            assert!((a - b).abs() < 1e-5, "{colour:?} {back:?}");
        }
    }

    #[test]
    fn byte_decoding_ends() {
        assert_eq!(linear_from_byte(0), 0.0);
        assert!((linear_from_byte(255) - 1.0).abs() < 1e-6);
    }
}
