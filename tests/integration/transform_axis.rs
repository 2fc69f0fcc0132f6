//! Rotation about an arbitrary axis: the closed form against glam and by
//! hand, the seven steps against the closed form, and the bad inputs.

use std::f32::consts::{FRAC_PI_2, PI};

use gimbal::transform::TransformError;
use gimbal::transform::axis_angle::{rodrigues, rodrigues_mat3, rotation_about_line, seven_steps};
use glam::{Mat3, Mat4, Vec3, Vec4};
use proptest::prelude::*;

/// Entries of these matrices are at most 1 plus a translation of at most
/// ~20; a handful of `f32` products leave errors of tens of ulps.
const MATRIX_TOLERANCE: f32 = 1e-5;
/// For matrices whose translation column is up to ~2·|p0| ≈ 20.
const TRANSLATION_TOLERANCE: f32 = 1e-4;

fn axis_strategy() -> impl Strategy<Value = Vec3> {
    prop_oneof![
        (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
            .prop_filter("axis not near zero", |(x, y, z)| x * x + y * y + z * z > 1e-2)
            .prop_map(|(x, y, z)| Vec3::new(x, y, z)),
        // Exactly along a coordinate axis, either way: the cases where the
        // yz projection vanishes (x) or step 3 is a quarter turn.
        prop::sample::select(vec![
            Vec3::X,
            -Vec3::X,
            Vec3::Y,
            -Vec3::Y,
            Vec3::Z,
            -Vec3::Z,
            Vec3::new(3.0, 0.0, 0.0)
        ]),
    ]
}

fn point() -> impl Strategy<Value = Vec3> {
    (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

#[test]
fn turn_about_the_diagonal_permutes_the_axes() {
    // 120° about (1, 1, 1): c = −1/2, s = √3/2, u = (1,1,1)/√3, so
    // c + u²(1−c) = −1/2 + 1/2 = 0, uxuy(1−c) − uz s = 1/2 − 1/2 = 0,
    // uxuz(1−c) + uy s = 1/2 + 1/2 = 1: the matrix sends x→y, y→z, z→x.
    let m = rodrigues(Vec3::ONE, 2.0 * PI / 3.0).unwrap();
    let expected = Mat4::from_cols(Vec4::Y, Vec4::Z, Vec4::X, Vec4::W);
    assert!(m.abs_diff_eq(expected, 1e-6), "{m}");
}

#[test]
fn quarter_turns_about_coordinate_axes() {
    let m = rodrigues(Vec3::Z, FRAC_PI_2).unwrap();
    assert!(m.transform_vector3(Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    let m = rodrigues(Vec3::X, FRAC_PI_2).unwrap();
    assert!(m.transform_vector3(Vec3::Y).abs_diff_eq(Vec3::Z, 1e-6));
    let m = rodrigues(Vec3::Y, FRAC_PI_2).unwrap();
    assert!(m.transform_vector3(Vec3::Z).abs_diff_eq(Vec3::X, 1e-6));
}

#[test]
fn rotation_about_a_line_by_hand() {
    // A quarter turn about the z-parallel line through (1, 1, 0):
    // (2, 1, 5) is one unit in +x from the line; it goes one unit in +y.
    let m = rotation_about_line(Vec3::Z, FRAC_PI_2, Vec3::new(1.0, 1.0, 0.0)).unwrap();
    assert!(m.transform_point3(Vec3::new(2.0, 1.0, 5.0)).abs_diff_eq(Vec3::new(1.0, 2.0, 5.0), 1e-6));
    // The general form: no perspective row, corner 1.
    assert_eq!(m.row(3), Vec4::W);
}

#[test]
fn axis_along_x_gives_an_identity_second_step_and_no_nan() {
    for axis in [Vec3::X, -Vec3::X, Vec3::new(1e-30, 0.0, 0.0)] {
        let steps = seven_steps(axis, 0.8, Vec3::new(1.0, 2.0, 3.0)).unwrap();
        assert_eq!(steps.steps[1].matrix, Mat4::IDENTITY);
        assert_eq!(steps.steps[5].matrix, Mat4::IDENTITY);
        for step in &steps.steps {
            assert!(step.matrix.is_finite(), "{}", step.name);
        }
        let closed = rotation_about_line(axis, 0.8, Vec3::new(1.0, 2.0, 3.0)).unwrap();
        assert!(steps.compose().abs_diff_eq(closed, MATRIX_TOLERANCE));
    }
}

#[test]
fn steps_are_named_as_the_lecture_does() {
    let steps = seven_steps(Vec3::Y, 1.0, Vec3::ZERO).unwrap();
    let names: Vec<&str> = steps.steps.iter().map(|s| s.name).collect();
    assert_eq!(
        names,
        [
            "translate p0 to the origin",
            "rotate about x into the xz plane",
            "rotate about y onto the z axis",
            "rotate about z by the angle",
            "undo the rotation about y",
            "undo the rotation about x",
            "translate the origin back to p0",
        ]
    );
}

#[test]
fn partial_counts_steps_and_stops_at_seven() {
    let steps = seven_steps(Vec3::new(1.0, 2.0, 2.0), 0.5, Vec3::new(4.0, 0.0, 1.0)).unwrap();
    assert_eq!(steps.partial(0), Mat4::IDENTITY);
    assert_eq!(steps.partial(2), steps.steps[1].matrix * steps.steps[0].matrix);
    assert_eq!(steps.partial(7), steps.compose());
    assert_eq!(steps.partial(100), steps.compose());
}

#[test]
fn bad_arguments_are_errors() {
    assert_eq!(rodrigues(Vec3::ZERO, 1.0), Err(TransformError::ZeroVector { what: "rotation axis" }));
    assert!(matches!(rodrigues(Vec3::new(f32::NAN, 0.0, 1.0), 1.0), Err(TransformError::NotFinite { .. })));
    assert!(matches!(
        rodrigues(Vec3::new(f32::INFINITY, 0.0, 1.0), 1.0),
        Err(TransformError::NotFinite { .. })
    ));
    assert!(matches!(rodrigues(Vec3::X, f32::NAN), Err(TransformError::NotFinite { .. })));
    assert!(matches!(
        rotation_about_line(Vec3::ZERO, 1.0, Vec3::ZERO),
        Err(TransformError::ZeroVector { .. })
    ));
    assert!(matches!(
        rotation_about_line(Vec3::X, 1.0, Vec3::new(0.0, f32::NAN, 0.0)),
        Err(TransformError::NotFinite { .. })
    ));
    assert!(matches!(seven_steps(Vec3::ZERO, 1.0, Vec3::ZERO), Err(TransformError::ZeroVector { .. })));
    assert!(matches!(seven_steps(Vec3::Y, f32::INFINITY, Vec3::ZERO), Err(TransformError::NotFinite { .. })));
    assert!(matches!(
        seven_steps(Vec3::Y, 1.0, Vec3::splat(f32::NAN)),
        Err(TransformError::NotFinite { .. })
    ));
}

#[test]
fn axes_of_extreme_length_keep_their_direction() {
    // Squared lengths that under- or overflow f32 must not lose the direction.
    let angle = 0.9;
    let z = rodrigues(Vec3::Z, angle).unwrap();
    assert_eq!(rodrigues(Vec3::new(0.0, 0.0, 1e-30), angle).unwrap(), z);
    assert_eq!(rodrigues(Vec3::new(0.0, 0.0, 1e30), angle).unwrap(), z);
    let diagonal = rodrigues(Vec3::new(1.0, 1.0, 0.0), angle).unwrap();
    assert!(rodrigues(Vec3::new(1e-40, 1e-40, 0.0), angle).unwrap().abs_diff_eq(diagonal, 1e-6));
    assert!(rodrigues(Vec3::new(f32::MAX, f32::MAX, 0.0), angle).unwrap().abs_diff_eq(diagonal, 1e-6));
}

proptest! {
    #[test]
    fn closed_form_matches_glam(axis in axis_strategy(), angle in -PI..PI) {
        let ours = rodrigues(axis, angle).unwrap();
        let glams = Mat4::from_axis_angle(axis.normalize(), angle);
        prop_assert!(ours.abs_diff_eq(glams, MATRIX_TOLERANCE), "{ours} vs {glams}");
    }

    #[test]
    fn closed_form_is_a_rotation(axis in axis_strategy(), angle in -PI..PI) {
        let r = rodrigues_mat3(axis, angle).unwrap();
        prop_assert!((r.transpose() * r).abs_diff_eq(Mat3::IDENTITY, MATRIX_TOLERANCE));
        prop_assert!((r.determinant() - 1.0).abs() < MATRIX_TOLERANCE);
        // R(−φ) = R⁻¹ = Rᵀ.
        let backwards = rodrigues_mat3(axis, -angle).unwrap();
        prop_assert!(backwards.abs_diff_eq(r.transpose(), MATRIX_TOLERANCE));
        prop_assert!(r.inverse().abs_diff_eq(r.transpose(), MATRIX_TOLERANCE));
        // The axis itself does not move.
        let u = axis.normalize();
        prop_assert!((r * u).abs_diff_eq(u, MATRIX_TOLERANCE));
    }

    #[test]
    fn seven_steps_equal_the_closed_form(axis in axis_strategy(), angle in -PI..PI, p0 in point()) {
        let stepwise = seven_steps(axis, angle, p0).unwrap().compose();
        let closed = rotation_about_line(axis, angle, p0).unwrap();
        prop_assert!(stepwise.abs_diff_eq(closed, TRANSLATION_TOLERANCE), "{stepwise} vs {closed}");
    }

    #[test]
    fn closed_form_about_a_line_is_conjugated_translation(axis in axis_strategy(), angle in -PI..PI, p0 in point()) {
        let closed = rotation_about_line(axis, angle, p0).unwrap();
        let glams = Mat4::from_translation(p0)
            * Mat4::from_axis_angle(axis.normalize(), angle)
            * Mat4::from_translation(-p0);
        prop_assert!(closed.abs_diff_eq(glams, TRANSLATION_TOLERANCE));
        // Points on the line stay where they are.
        let on_line = p0 + 2.5 * axis;
        prop_assert!(closed.transform_point3(on_line).abs_diff_eq(on_line, TRANSLATION_TOLERANCE));
    }

    #[test]
    fn intermediate_steps_do_what_their_names_say(axis in axis_strategy(), angle in -PI..PI, p0 in point()) {
        let steps = seven_steps(axis, angle, p0).unwrap();
        let u = axis.normalize();
        // Step 1 moves p0 to the origin.
        prop_assert!(steps.partial(1).transform_point3(p0).abs_diff_eq(Vec3::ZERO, 1e-6));
        // Step 2 brings the axis into the xz plane (y = 0, z ≥ 0).
        let after_two = steps.partial(2).transform_vector3(u);
        prop_assert!(after_two.y.abs() < 1e-6 && after_two.z >= -1e-6, "{after_two}");
        // Step 3 puts it on +z.
        prop_assert!(steps.partial(3).transform_vector3(u).abs_diff_eq(Vec3::Z, 1e-6));
        // Steps 2, 3, 5, 6 are rotations; 5 and 6 undo 3 and 2.
        for n in [1, 2] {
            let (forward, back) = (steps.steps[n].matrix, steps.steps[6 - n].matrix);
            prop_assert!((back * forward).abs_diff_eq(Mat4::IDENTITY, 1e-6));
            prop_assert!((forward.determinant() - 1.0).abs() < 1e-5);
        }
    }
}
