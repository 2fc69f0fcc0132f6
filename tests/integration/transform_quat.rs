//! Quaternions: the lecture's operations, glam as the oracle, and the
//! algebraic identities the lecture lists.

use std::f32::consts::{FRAC_PI_2, PI};

use gimbal::transform::TransformError;
use gimbal::transform::quaternion::{Quaternion, angle_between, lerp, nlerp, slerp};
use glam::{Mat3, Quat, Vec3};
use proptest::prelude::*;

/// Entries of rotation matrices are at most 1; a few products in `f32`
/// leave errors of tens of ulps of 1.0 (1 ulp ≈ 1.2e-7).
const MATRIX_TOLERANCE: f32 = 1e-5;

fn q_close(a: Quaternion, b: Quaternion, tolerance: f32) -> bool {
    [a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w].iter().all(|d| d.abs() <= tolerance)
}

fn same_rotation(a: Quaternion, b: Quaternion, tolerance: f32) -> bool {
    q_close(a, b, tolerance) || q_close(a, -b, tolerance)
}

fn axis_strategy() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("axis not near zero", |(x, y, z)| x * x + y * y + z * z > 1e-2)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn unit_quaternion() -> impl Strategy<Value = Quaternion> {
    (axis_strategy(), -PI..PI).prop_map(|(axis, angle)| Quaternion::from_axis_angle(axis, angle).unwrap())
}

fn vector() -> impl Strategy<Value = Vec3> {
    (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

#[test]
fn basis_products_follow_hamilton() {
    let i = Quaternion::new(1.0, 0.0, 0.0, 0.0);
    let j = Quaternion::new(0.0, 1.0, 0.0, 0.0);
    let k = Quaternion::new(0.0, 0.0, 1.0, 0.0);
    let minus_one = Quaternion::new(0.0, 0.0, 0.0, -1.0);
    assert_eq!(i * j, k);
    assert_eq!(j * k, i);
    assert_eq!(k * i, j);
    assert_eq!(j * i, -k);
    assert_eq!(i * i, minus_one);
    assert_eq!(i * j * k, minus_one);
}

#[test]
fn grassmann_product_by_hand() {
    // (r1, v1)(r2, v2) with r1 = 1, v1 = (2, 3, 4), r2 = 5, v2 = (6, 7, 8):
    // r = 5 − (12 + 21 + 32) = −60; v = 1·(6,7,8) + 5·(2,3,4) + (3·8−4·7, 4·6−2·8, 2·7−3·6)
    //   = (6 + 10 − 4, 7 + 15 + 8, 8 + 20 − 4) = (12, 30, 24).
    let p = Quaternion::new(2.0, 3.0, 4.0, 1.0);
    let q = Quaternion::new(6.0, 7.0, 8.0, 5.0);
    assert_eq!(p * q, Quaternion::new(12.0, 30.0, 24.0, -60.0));
}

#[test]
fn axis_angle_special_cases_match_the_general_one() {
    for angle in [-2.5f32, -0.3, 0.0, 0.7, PI] {
        assert_eq!(Quaternion::from_rotation_x(angle), Quaternion::from_axis_angle(Vec3::X, angle).unwrap());
        assert_eq!(Quaternion::from_rotation_y(angle), Quaternion::from_axis_angle(Vec3::Y, angle).unwrap());
        assert_eq!(Quaternion::from_rotation_z(angle), Quaternion::from_axis_angle(Vec3::Z, angle).unwrap());
    }
}

#[test]
fn to_mat3_is_the_column_vector_form_of_erratum_2() {
    // x = y = z = w = 1/2 is the 120° turn about (1,1,1): x→y, y→z, z→x.
    let q = Quaternion::new(0.5, 0.5, 0.5, 0.5);
    let m = q.to_mat3();
    // First row [1−2y²−2z², 2xy−2zw, 2xz+2yw] = [0, 0, 1].
    assert_eq!(m.row(0), Vec3::new(0.0, 0.0, 1.0));
    assert_eq!(m.row(1), Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(m.row(2), Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(m * Vec3::X, Vec3::Y);
    assert_eq!(q.to_mat4(), glam::Mat4::from_mat3(m));
}

#[test]
fn quarter_turn_about_z_rotates_x_to_y() {
    let q = Quaternion::from_rotation_z(FRAC_PI_2);
    assert!(q.rotate(Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    assert!(q.rotate(Vec3::Y).abs_diff_eq(-Vec3::X, 1e-6));
    assert!(q.rotate(Vec3::Z).abs_diff_eq(Vec3::Z, 1e-6));
}

#[test]
fn norm_normalize_conjugate_inverse_by_hand() {
    let q = Quaternion::new(1.0, 2.0, 2.0, 4.0); // norm 5
    assert_eq!(q.norm(), 5.0);
    assert_eq!(q.normalize().unwrap(), Quaternion::new(0.2, 0.4, 0.4, 0.8));
    assert_eq!(q.conjugate(), Quaternion::new(-1.0, -2.0, -2.0, 4.0));
    let inverse = q.inverse().unwrap();
    assert!(q_close(inverse, Quaternion::new(-0.04, -0.08, -0.08, 0.16), 1e-7));
    assert!(q_close(q * inverse, Quaternion::IDENTITY, 1e-6));
    assert!(q_close(inverse * q, Quaternion::IDENTITY, 1e-6));
}

#[test]
fn bad_quaternions_and_axes_are_errors() {
    let zero = Quaternion::new(0.0, 0.0, 0.0, 0.0);
    assert_eq!(zero.normalize(), Err(TransformError::ZeroQuaternion));
    assert_eq!(zero.inverse(), Err(TransformError::ZeroQuaternion));
    assert_eq!(zero.try_rotate(Vec3::X), Err(TransformError::ZeroQuaternion));
    let nan = Quaternion::new(f32::NAN, 0.0, 0.0, 1.0);
    assert!(matches!(nan.normalize(), Err(TransformError::NotFinite { .. })));
    assert!(matches!(nan.inverse(), Err(TransformError::NotFinite { .. })));
    assert!(matches!(Quaternion::from_axis_angle(Vec3::ZERO, 1.0), Err(TransformError::ZeroVector { .. })));
    assert!(matches!(
        Quaternion::from_axis_angle(Vec3::new(f32::NAN, 1.0, 0.0), 1.0),
        Err(TransformError::NotFinite { .. })
    ));
    assert!(matches!(
        Quaternion::from_axis_angle(Vec3::X, f32::INFINITY),
        Err(TransformError::NotFinite { .. })
    ));
    assert!(matches!(Quaternion::IDENTITY.try_rotate(Vec3::NAN), Err(TransformError::NotFinite { .. })));
}

#[test]
fn extreme_magnitudes_normalize_invert_and_rotate() {
    let unit = Quaternion::new(0.0, 0.6, 0.0, 0.8);
    for k in [1e-30f32, 1e-20, 1e20, 1e30] {
        let q = Quaternion::new(0.0, 0.6 * k, 0.0, 0.8 * k);
        assert!(q_close(q.normalize().unwrap(), unit, 1e-6), "k = {k}");
        let inverse = q.inverse().unwrap();
        let product = q * inverse;
        assert!(q_close(product, Quaternion::IDENTITY, 1e-5), "k = {k}: {product:?}");
        assert!(q.rotate(Vec3::Z).abs_diff_eq(unit.rotate(Vec3::Z), 1e-5), "k = {k}");
    }
    // Inverses that do not fit in f32 are errors, not infinities.
    let subnormal = Quaternion::new(0.0, 0.0, 0.0, 1e-40);
    assert!(q_close(subnormal.normalize().unwrap(), Quaternion::IDENTITY, 0.0));
    assert!(matches!(subnormal.inverse(), Err(TransformError::OutOfDomain(_))));
    assert!(subnormal.rotate(Vec3::X).is_nan());
    let huge = Quaternion::new(f32::MAX, f32::MAX, f32::MAX, f32::MAX);
    assert!(q_close(huge.normalize().unwrap(), Quaternion::new(0.5, 0.5, 0.5, 0.5), 1e-7));
    assert!(matches!(huge.inverse(), Err(TransformError::OutOfDomain(_))));
    assert_eq!(
        slerp(Quaternion::IDENTITY, huge, 0.5),
        Err(TransformError::NonUnitQuaternion { norm: f32::INFINITY })
    );
}

#[test]
fn from_mat3_handles_half_turns_and_the_identity() {
    assert_eq!(Quaternion::from_mat3(Mat3::IDENTITY).unwrap(), Quaternion::IDENTITY);
    // Half turns: trace −1, w = 0; Shepperd's method picks the largest diagonal.
    for axis in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(1.0, -2.0, 0.5)] {
        let expected = Quaternion::from_axis_angle(axis, PI).unwrap();
        let q = Quaternion::from_mat3(expected.to_mat3()).unwrap();
        assert!(same_rotation(q, expected, 1e-6), "{axis}: {q:?} vs {expected:?}");
    }
}

#[test]
fn from_mat3_rejects_what_is_not_a_rotation() {
    let reflection = Mat3::from_diagonal(Vec3::new(1.0, 1.0, -1.0));
    assert!(matches!(Quaternion::from_mat3(reflection), Err(TransformError::OutOfDomain(_))));
    let scaled = Mat3::from_rotation_x(0.3) * 2.0;
    assert!(matches!(Quaternion::from_mat3(scaled), Err(TransformError::OutOfDomain(_))));
    let sheared = Mat3::from_cols(Vec3::X, Vec3::new(0.5, 1.0, 0.0), Vec3::Z);
    assert!(matches!(Quaternion::from_mat3(sheared), Err(TransformError::OutOfDomain(_))));
    let mut nan = Mat3::IDENTITY;
    nan.x_axis.y = f32::NAN;
    assert!(matches!(Quaternion::from_mat3(nan), Err(TransformError::NotFinite { .. })));
}

#[test]
fn concatenation_applies_the_first_first() {
    let q1 = Quaternion::from_rotation_x(FRAC_PI_2);
    let q2 = Quaternion::from_rotation_y(FRAC_PI_2);
    let composite = Quaternion::concatenate(&[q1, q2]);
    // x-quarter-turn sends z to −y; the y-quarter-turn leaves −y alone.
    assert!(composite.rotate(Vec3::Z).abs_diff_eq(-Vec3::Y, 1e-6));
    // The other order: the y-quarter-turn takes z to x, the x-quarter-turn leaves x alone.
    assert!(Quaternion::concatenate(&[q2, q1]).rotate(Vec3::Z).abs_diff_eq(Vec3::X, 1e-6));
    assert_eq!(Quaternion::concatenate(&[]), Quaternion::IDENTITY);
}

#[test]
fn lerp_is_the_slides_formula_and_fails_through_zero() {
    let p = Quaternion::IDENTITY;
    let q = Quaternion::from_rotation_z(1.0);
    assert_eq!(lerp(p, q, 0.0).unwrap(), p);
    assert!(q_close(lerp(p, q, 1.0).unwrap(), q, 1e-7));
    // No shortest-arc flip in the slide's LERP: −p and p meet at zero.
    assert_eq!(lerp(p, -p, 0.5), Err(TransformError::ZeroQuaternion));
    // NLERP flips and is fine there.
    assert!(q_close(nlerp(p, -p, 0.5).unwrap(), p, 1e-7));
}

#[test]
fn interpolation_rejects_non_unit_and_non_finite_input() {
    let p = Quaternion::IDENTITY;
    let big = Quaternion::new(0.0, 0.0, 0.0, 2.0);
    assert_eq!(slerp(p, big, 0.5), Err(TransformError::NonUnitQuaternion { norm: 2.0 }));
    assert_eq!(nlerp(big, p, 0.5), Err(TransformError::NonUnitQuaternion { norm: 2.0 }));
    assert_eq!(lerp(p, big, 0.5), Err(TransformError::NonUnitQuaternion { norm: 2.0 }));
    assert!(matches!(slerp(p, p, f32::NAN), Err(TransformError::NotFinite { .. })));
    let zero = Quaternion::new(0.0, 0.0, 0.0, 0.0);
    assert_eq!(slerp(zero, p, 0.5), Err(TransformError::ZeroQuaternion));
}

#[test]
fn slerp_guards_shortest_arc_and_nearly_equal_rotations() {
    let p = Quaternion::from_rotation_y(0.2);
    let q = Quaternion::from_rotation_y(1.0);
    // −q is the same rotation: SLERP must take the same (short) path.
    for t in [0.0f32, 0.25, 0.5, 0.9, 1.0] {
        let a = slerp(p, q, t).unwrap();
        let b = slerp(p, -q, t).unwrap();
        assert!(q_close(a, b, 1e-6), "t = {t}");
    }
    // Equal and nearly equal rotations: sin θ ≈ 0, no NaN.
    let r = slerp(p, p, 0.3).unwrap();
    assert!(q_close(r, p, 1e-7));
    let near = Quaternion::from_rotation_y(0.2 + 1e-5);
    let r = slerp(p, near, 0.5).unwrap();
    assert!(r.x.is_finite() && (r.norm() - 1.0).abs() < 1e-6);
    assert!((angle_between(p, r) - 0.5e-5).abs() < 1e-6);
}

#[test]
fn slerp_at_half_gives_the_half_angle_rotation() {
    let axis = Vec3::new(1.0, 2.0, -0.5);
    for angle in [0.1f32, 1.0, 2.0, 3.0] {
        let q = Quaternion::from_axis_angle(axis, angle).unwrap();
        let half = slerp(Quaternion::IDENTITY, q, 0.5).unwrap();
        let expected = Quaternion::from_axis_angle(axis, angle / 2.0).unwrap();
        assert!(q_close(half, expected, 1e-6), "angle {angle}: {half:?} vs {expected:?}");
    }
}

/// The rotation angle, radians, of normalized LERP from the identity to a
/// rotation by `2 half_arc`, at `t` (f64, from the geometry of the chord).
fn lerp_angle_at(t: f64, half_arc: f64) -> f64 {
    2.0 * (t * half_arc.sin()).atan2((1.0 - t) + t * half_arc.cos())
}

#[test]
fn slerp_moves_in_equal_angle_steps_and_lerp_does_not() {
    let arc = 150f32.to_radians();
    let steps = 10;
    let p = Quaternion::IDENTITY;
    let q = Quaternion::from_axis_angle(Vec3::new(0.3, 1.0, 0.2), arc).unwrap();
    let samples = |f: fn(Quaternion, Quaternion, f32) -> Result<Quaternion, TransformError>| {
        (0..=steps).map(|n| f(p, q, n as f32 / steps as f32).unwrap()).collect::<Vec<_>>()
    };
    let step_angles =
        |qs: &[Quaternion]| qs.windows(2).map(|w| angle_between(w[0], w[1])).collect::<Vec<_>>();

    let slerped = samples(slerp);
    for s in &slerped {
        assert!((s.norm() - 1.0).abs() < 1e-6);
    }
    for (n, step) in step_angles(&slerped).iter().enumerate() {
        assert!((step - arc / steps as f32).abs() < 1e-5, "SLERP step {n} is {step}");
    }

    let lerped = samples(lerp);
    let lerp_steps = step_angles(&lerped);
    let half_arc = f64::from(arc) / 2.0;
    let predicted_first = lerp_angle_at(0.1, half_arc);
    let predicted_middle = lerp_angle_at(0.5, half_arc) - lerp_angle_at(0.4, half_arc);
    // For a 150° arc in ten steps the chord's first step turns about 11.9°,
    // its middle step about 17.4° (SLERP: 15° each), a gap of about 5.5°.
    let predicted_gap = (predicted_middle - predicted_first) as f32;
    assert!(predicted_gap > 5f32.to_radians(), "the prediction itself: {predicted_gap}");
    let measured_gap = lerp_steps[4] - lerp_steps[0];
    assert!(
        (measured_gap - predicted_gap).abs() < 1e-4,
        "LERP gap {measured_gap}, predicted {predicted_gap}"
    );
    assert!(measured_gap > predicted_gap / 2.0);
}

#[test]
fn nlerp_matches_glam_lerp() {
    let p = Quaternion::from_axis_angle(Vec3::new(1.0, 0.0, 1.0), 0.4).unwrap();
    let q = Quaternion::from_axis_angle(Vec3::new(0.0, 1.0, 0.3), 2.9).unwrap();
    for t in [0.0f32, 0.2, 0.5, 0.8, 1.0] {
        for q in [q, -q] {
            let ours = nlerp(p, q, t).unwrap();
            let glams = Quaternion::from_glam(p.to_glam().lerp(q.to_glam(), t));
            assert!(q_close(ours, glams, 1e-6), "t = {t}");
        }
    }
}

#[test]
fn angle_between_by_hand() {
    let a = Quaternion::from_rotation_z(0.5);
    assert!((angle_between(a, Quaternion::from_rotation_z(2.0)) - 1.5).abs() < 1e-6);
    assert!((angle_between(a, -a)).abs() < 1e-7);
    let quarter_x = Quaternion::from_rotation_x(FRAC_PI_2);
    assert!((angle_between(Quaternion::IDENTITY, quarter_x) - FRAC_PI_2).abs() < 1e-6);
}

/// SLERP computed independently in f64 from the slide's formula.
fn slerp_f64(p: Quaternion, q: Quaternion, t: f64) -> [f64; 4] {
    let p = [p.x, p.y, p.z, p.w].map(f64::from);
    let mut q = [q.x, q.y, q.z, q.w].map(f64::from);
    let mut dot: f64 = (0..4).map(|i| p[i] * q[i]).sum();
    if dot < 0.0 {
        q = q.map(|c| -c);
        dot = -dot;
    }
    let theta = dot.min(1.0).acos();
    let (tp, tq) = (((1.0 - t) * theta).sin() / theta.sin(), (t * theta).sin() / theta.sin());
    [0, 1, 2, 3].map(|i| tp * p[i] + tq * q[i])
}

proptest! {
    #[test]
    fn from_axis_angle_matches_glam(axis in axis_strategy(), angle in -PI..PI) {
        let ours = Quaternion::from_axis_angle(axis, angle).unwrap();
        let glams = Quaternion::from_glam(Quat::from_axis_angle(axis.normalize(), angle));
        prop_assert!(q_close(ours, glams, 1e-6), "{ours:?} vs {glams:?}");
    }

    #[test]
    fn product_matches_glam(p in unit_quaternion(), q in unit_quaternion()) {
        let glams = Quaternion::from_glam(p.to_glam() * q.to_glam());
        prop_assert!(q_close(p * q, glams, 1e-6));
    }

    #[test]
    fn matrix_matches_glam_and_is_a_rotation(q in unit_quaternion()) {
        let m = q.to_mat3();
        prop_assert!(m.abs_diff_eq(Mat3::from_quat(q.to_glam()), MATRIX_TOLERANCE));
        prop_assert!((m.transpose() * m).abs_diff_eq(Mat3::IDENTITY, MATRIX_TOLERANCE));
        prop_assert!((m.determinant() - 1.0).abs() < MATRIX_TOLERANCE);
        prop_assert!(m.inverse().abs_diff_eq(m.transpose(), MATRIX_TOLERANCE));
    }

    #[test]
    fn q_and_minus_q_give_one_matrix(q in unit_quaternion()) {
        prop_assert_eq!(q.to_mat3(), (-q).to_mat3());
    }

    #[test]
    fn matrix_round_trip_is_equal_up_to_sign(q in unit_quaternion()) {
        let back = Quaternion::from_mat3(q.to_mat3()).unwrap();
        prop_assert!(same_rotation(back, q, 1e-5), "{back:?} vs {q:?}");
        prop_assert!(back.w >= 0.0);
    }

    #[test]
    fn matrix_round_trip_near_half_turns(axis in axis_strategy(), shortfall in 0.0f32..1e-2) {
        // Near π the trace is near −1 and w near 0: the case Shepperd's choice exists for.
        let q = Quaternion::from_axis_angle(axis, PI - shortfall).unwrap();
        let back = Quaternion::from_mat3(q.to_mat3()).unwrap();
        prop_assert!(same_rotation(back, q, 1e-5), "{back:?} vs {q:?}");
    }

    #[test]
    fn from_mat3_matches_glam_from_mat3(q in unit_quaternion()) {
        let m = q.to_mat3();
        let glams = Quaternion::from_glam(Quat::from_mat3(&m));
        let ours = Quaternion::from_mat3(m).unwrap();
        prop_assert!(same_rotation(ours, glams, 1e-5));
    }

    #[test]
    fn inverse_of_product_reverses(p in unit_quaternion(), q in unit_quaternion()) {
        let left = (p * q).inverse().unwrap();
        let right = q.inverse().unwrap() * p.inverse().unwrap();
        prop_assert!(q_close(left, right, 1e-6));
    }

    #[test]
    fn conjugate_of_product_reverses(p in unit_quaternion(), q in unit_quaternion()) {
        prop_assert!(q_close((p * q).conjugate(), q.conjugate() * p.conjugate(), 1e-6));
    }

    #[test]
    fn rotate_equals_the_matrix_and_glam(q in unit_quaternion(), v in vector()) {
        let rotated = q.rotate(v);
        prop_assert!(rotated.abs_diff_eq(q.to_mat3() * v, 1e-4));
        prop_assert!(rotated.abs_diff_eq(q.to_glam() * v, 1e-4));
        prop_assert!((rotated.length() - v.length()).abs() < 1e-4);
    }

    #[test]
    fn rotate_ignores_the_scale_of_q(q in unit_quaternion(), v in vector(), k in 0.1f32..10.0) {
        let scaled = Quaternion::new(q.x * k, q.y * k, q.z * k, q.w * k);
        prop_assert!(scaled.rotate(v).abs_diff_eq(q.rotate(v), 1e-4));
    }

    #[test]
    fn product_applies_the_right_factor_first(p in unit_quaternion(), q in unit_quaternion(), v in vector()) {
        prop_assert!((p * q).rotate(v).abs_diff_eq(p.rotate(q.rotate(v)), 1e-4));
    }

    #[test]
    fn concatenation_equals_the_matrix_product(
        q1 in unit_quaternion(), q2 in unit_quaternion(), q3 in unit_quaternion()
    ) {
        let composite = Quaternion::concatenate(&[q1, q2, q3]);
        prop_assert_eq!(composite, q3 * (q2 * q1));
        let product = q3.to_mat3() * q2.to_mat3() * q1.to_mat3();
        prop_assert!(composite.to_mat3().abs_diff_eq(product, MATRIX_TOLERANCE));
    }

    #[test]
    fn slerp_stays_unit_and_matches_the_formula(p in unit_quaternion(), q in unit_quaternion(), t in 0.0f32..=1.0) {
        let s = slerp(p, q, t).unwrap();
        prop_assert!((s.norm() - 1.0).abs() < 1e-5);
        let expected = slerp_f64(p, q, f64::from(t));
        let ours = [s.x, s.y, s.z, s.w].map(f64::from);
        for i in 0..4 {
            prop_assert!((ours[i] - expected[i]).abs() < 1e-5, "{ours:?} vs {expected:?}");
        }
    }

    #[test]
    fn slerp_splits_the_angle_in_proportion(p in unit_quaternion(), q in unit_quaternion(), t in 0.0f32..=1.0) {
        let s = slerp(p, q, t).unwrap();
        let whole = angle_between(p, q);
        prop_assert!((angle_between(p, s) - t * whole).abs() < 1e-4);
        prop_assert!((angle_between(s, q) - (1.0 - t) * whole).abs() < 1e-4);
    }
}
