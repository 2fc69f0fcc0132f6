//! Atomic matrices and the 2D homogeneous forms: hand-computed sample points,
//! glam as an independent oracle, and proptest identities.

use std::f32::consts::{FRAC_PI_2, PI};

use gimbal::transform::atomic::{
    Plane, Shear, reflection, reflection_through_origin, reflection_through_plane, rotation_about,
    rotation_x, rotation_y, rotation_z, scaling, shearing, translation, uniform_scaling,
};
use gimbal::transform::general::transform_point;
use gimbal::transform::{Axis, TransformError, planar};
use glam::{Mat3, Mat4, Vec2, Vec3};
use proptest::prelude::*;

/// Asserts that two glam values agree within `eps` in every component.
macro_rules! assert_near {
    ($a:expr, $b:expr, $eps:expr) => {{
        let (a, b, eps) = ($a, $b, $eps);
        assert!(a.abs_diff_eq(b, eps), "{a:?}\n  is not within {eps} of\n{b:?}");
    }};
}

fn apply(m: Mat4, p: [f32; 3]) -> Vec3 {
    transform_point(&m, Vec3::from_array(p)).expect("finite point")
}

// ---- translation, scaling ----

#[test]
fn translation_moves_a_point_by_t() {
    assert_eq!(apply(translation(Vec3::new(1.0, -2.0, 0.5)), [3.0, 4.0, 5.0]), Vec3::new(4.0, 2.0, 5.5));
}

#[test]
fn translation_leaves_directions_alone() {
    let m = translation(Vec3::new(7.0, 8.0, 9.0));
    assert_eq!(gimbal::transform::general::transform_direction(&m, Vec3::Y), Vec3::Y);
}

#[test]
fn translation_matches_glam() {
    let t = Vec3::new(1.5, -2.25, 3.0);
    assert_eq!(translation(t), Mat4::from_translation(t));
}

#[test]
fn scaling_scales_each_axis() {
    assert_eq!(apply(scaling(Vec3::new(2.0, 3.0, -1.0)), [1.0, 2.0, 3.0]), Vec3::new(2.0, 6.0, -3.0));
    assert_eq!(apply(uniform_scaling(0.5), [2.0, 4.0, -6.0]), Vec3::new(1.0, 2.0, -3.0));
}

#[test]
fn scaling_matches_glam() {
    let s = Vec3::new(2.0, 0.5, -3.0);
    assert_eq!(scaling(s), Mat4::from_scale(s));
    assert_eq!(uniform_scaling(4.0), Mat4::from_scale(Vec3::splat(4.0)));
}

#[test]
fn uniform_scaling_keeps_the_corner_at_one() {
    // Uniform scaling lives in L, not in O (erratum 5 would invert it).
    assert_eq!(uniform_scaling(3.0).w_axis.w, 1.0);
}

// ---- shearing (erratum 1) ----

#[test]
fn each_shear_factor_moves_its_own_coordinate() {
    let p = [1.0, 10.0, 100.0];
    let zero = Shear::default();
    assert_eq!(apply(shearing(Shear { xy: 2.0, ..zero }), p), Vec3::new(21.0, 10.0, 100.0));
    assert_eq!(apply(shearing(Shear { xz: 2.0, ..zero }), p), Vec3::new(201.0, 10.0, 100.0));
    assert_eq!(apply(shearing(Shear { yx: 2.0, ..zero }), p), Vec3::new(1.0, 12.0, 100.0));
    assert_eq!(apply(shearing(Shear { yz: 2.0, ..zero }), p), Vec3::new(1.0, 210.0, 100.0));
    assert_eq!(apply(shearing(Shear { zx: 2.0, ..zero }), p), Vec3::new(1.0, 10.0, 102.0));
    assert_eq!(apply(shearing(Shear { zy: 2.0, ..zero }), p), Vec3::new(1.0, 10.0, 120.0));
}

#[test]
fn full_shear_matches_the_lecture_rows_with_erratum_1() {
    // Rows: x [1, s_x1, s_x2], y [s_y1, 1, s_y2], z [s_z1, s_z2, 1].
    let h = shearing(Shear { xy: 2.0, xz: 3.0, yx: 4.0, yz: 5.0, zx: 6.0, zy: 7.0 });
    assert_eq!(h.row(0).to_array(), [1.0, 2.0, 3.0, 0.0]);
    assert_eq!(h.row(1).to_array(), [4.0, 1.0, 5.0, 0.0]);
    assert_eq!(h.row(2).to_array(), [6.0, 7.0, 1.0, 0.0]);
    assert_eq!(h.row(3).to_array(), [0.0, 0.0, 0.0, 1.0]);
    // p' = (px + 2py + 3pz, 4px + py + 5pz, 6px + 7py + pz)
    assert_eq!(apply(h, [1.0, 1.0, 1.0]), Vec3::new(6.0, 10.0, 14.0));
}

// ---- reflections ----

#[test]
fn reflections_through_coordinate_planes_flip_one_coordinate() {
    let p = [1.0, 2.0, 3.0];
    assert_eq!(apply(reflection(Plane::Xy), p), Vec3::new(1.0, 2.0, -3.0));
    assert_eq!(apply(reflection(Plane::Xz), p), Vec3::new(1.0, -2.0, 3.0));
    assert_eq!(apply(reflection(Plane::Yz), p), Vec3::new(-1.0, 2.0, 3.0));
    assert_eq!(apply(reflection_through_origin(), p), Vec3::new(-1.0, -2.0, -3.0));
}

#[test]
fn reflections_have_determinant_minus_one() {
    for m in
        [reflection(Plane::Xy), reflection(Plane::Xz), reflection(Plane::Yz), reflection_through_origin()]
    {
        assert_eq!(m.determinant(), -1.0);
    }
}

#[test]
fn reflection_through_plane_x_equals_one() {
    // n = (2, 0, 0), d = 2: the plane x = 1.
    let m = reflection_through_plane(Vec3::new(2.0, 0.0, 0.0), 2.0).unwrap();
    assert_eq!(apply(m, [3.0, 5.0, 7.0]), Vec3::new(-1.0, 5.0, 7.0));
    assert_eq!(apply(m, [1.0, -4.0, 2.0]), Vec3::new(1.0, -4.0, 2.0));
}

#[test]
fn reflection_through_a_coordinate_plane_matches_the_atomic_one() {
    assert_eq!(reflection_through_plane(Vec3::Z, 0.0).unwrap(), reflection(Plane::Xy));
    assert_eq!(reflection_through_plane(Vec3::new(0.0, -3.0, 0.0), 0.0).unwrap(), reflection(Plane::Xz));
}

#[test]
fn reflection_through_a_slanted_plane() {
    // Plane x + y = 2 (n = (1, 1, 0), d = 2): the origin goes to (2, 2, 0).
    let m = reflection_through_plane(Vec3::new(1.0, 1.0, 0.0), 2.0).unwrap();
    assert_near!(apply(m, [0.0, 0.0, 5.0]), Vec3::new(2.0, 2.0, 5.0), 1e-6);
}

#[test]
fn reflection_through_plane_rejects_bad_arguments() {
    assert_eq!(
        reflection_through_plane(Vec3::ZERO, 1.0),
        Err(TransformError::ZeroVector { what: "the plane normal" })
    );
    assert!(matches!(
        reflection_through_plane(Vec3::new(f32::NAN, 0.0, 1.0), 0.0),
        Err(TransformError::NotFinite { .. })
    ));
    assert!(matches!(
        reflection_through_plane(Vec3::Z, f32::INFINITY),
        Err(TransformError::NotFinite { .. })
    ));
    // d/|n| would overflow the translation: an error, not an infinite matrix.
    assert!(matches!(
        reflection_through_plane(Vec3::new(0.0, 0.0, 1e-30), 1e30),
        Err(TransformError::NotFinite { .. })
    ));
}

#[test]
fn reflection_through_plane_works_for_tiny_and_huge_normals() {
    let expected = reflection_through_plane(Vec3::Y, 1.0).unwrap();
    let tiny = reflection_through_plane(Vec3::new(0.0, 1e-30, 0.0), 1e-30).unwrap();
    let huge = reflection_through_plane(Vec3::new(0.0, 1e30, 0.0), 1e30).unwrap();
    assert_near!(tiny, expected, 1e-6);
    assert_near!(huge, expected, 1e-6);
}

// ---- rotations about the axes ----

#[test]
fn quarter_turns_send_axes_where_the_right_hand_rule_says() {
    assert_near!(apply(rotation_z(FRAC_PI_2), [1.0, 0.0, 0.0]), Vec3::Y, 1e-6);
    assert_near!(apply(rotation_x(FRAC_PI_2), [0.0, 1.0, 0.0]), Vec3::Z, 1e-6);
    assert_near!(apply(rotation_y(FRAC_PI_2), [0.0, 0.0, 1.0]), Vec3::X, 1e-6);
}

#[test]
fn rotation_about_dispatches_to_each_axis() {
    assert_eq!(rotation_about(Axis::X, 0.3), rotation_x(0.3));
    assert_eq!(rotation_about(Axis::Y, 0.3), rotation_y(0.3));
    assert_eq!(rotation_about(Axis::Z, 0.3), rotation_z(0.3));
}

#[test]
fn rotation_rows_are_the_lectures() {
    let (s, c) = (0.6_f32, 0.8_f32); // angle with sin 0.6, cos 0.8
    let angle = gimbal::transform::trig::atan2(s, c);
    let rz = rotation_z(angle);
    assert_near!(rz.row(0), glam::Vec4::new(c, -s, 0.0, 0.0), 1e-6);
    assert_near!(rz.row(1), glam::Vec4::new(s, c, 0.0, 0.0), 1e-6);
    let ry = rotation_y(angle);
    assert_near!(ry.row(0), glam::Vec4::new(c, 0.0, s, 0.0), 1e-6);
    assert_near!(ry.row(2), glam::Vec4::new(-s, 0.0, c, 0.0), 1e-6);
    let rx = rotation_x(angle);
    assert_near!(rx.row(1), glam::Vec4::new(0.0, c, -s, 0.0), 1e-6);
    assert_near!(rx.row(2), glam::Vec4::new(0.0, s, c, 0.0), 1e-6);
}

fn angle() -> impl Strategy<Value = f32> {
    -10.0f32..10.0
}

proptest! {
    #[test]
    fn rotations_match_glam(phi in angle()) {
        assert_near!(rotation_x(phi), Mat4::from_rotation_x(phi), 1e-5);
        assert_near!(rotation_y(phi), Mat4::from_rotation_y(phi), 1e-5);
        assert_near!(rotation_z(phi), Mat4::from_rotation_z(phi), 1e-5);
    }

    #[test]
    fn rotation_inverse_is_transpose_is_negative_angle(phi in angle(), axis in 0usize..3) {
        let axis = [Axis::X, Axis::Y, Axis::Z][axis];
        let r = rotation_about(axis, phi);
        let negative = rotation_about(axis, -phi);
        assert_near!(negative, r.transpose(), 1e-6);
        assert_near!(negative, r.inverse(), 1e-5);
        assert_near!(r * negative, Mat4::IDENTITY, 1e-5);
    }

    #[test]
    fn rotations_have_determinant_one(phi in angle(), axis in 0usize..3) {
        let r = rotation_about([Axis::X, Axis::Y, Axis::Z][axis], phi);
        prop_assert!((r.determinant() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn plane_reflection_is_an_involution_fixing_the_plane(
        n in prop::array::uniform3(-5.0f32..5.0), d in -5.0f32..5.0, p in prop::array::uniform3(-5.0f32..5.0)
    ) {
        let n = Vec3::from_array(n);
        prop_assume!(n.length() > 0.1);
        let m = reflection_through_plane(n, d).unwrap();
        prop_assert!((m.determinant() + 1.0).abs() < 1e-4);
        assert_near!(m * m, Mat4::IDENTITY, 1e-4);
        // The projection of p onto the plane stays put; p and its image are
        // equidistant from the plane on opposite sides.
        let p = Vec3::from_array(p);
        let n_hat = n.normalize();
        let on_plane = p - n_hat * (n_hat.dot(p) - d / n.length());
        assert_near!(m.transform_point3(on_plane), on_plane, 1e-4);
        let image = m.transform_point3(p);
        prop_assert!(((n_hat.dot(image) - d / n.length()) + (n_hat.dot(p) - d / n.length())).abs() < 1e-3);
    }
}

// ---- 2D homogeneous forms ----

fn apply2(m: Mat3, p: [f32; 2]) -> Vec2 {
    m.transform_point2(Vec2::from_array(p))
}

#[test]
fn planar_rotation_is_the_lectures_matrix() {
    let phi = 0.7;
    let m = planar::rotation(phi);
    let (s, c) = gimbal::transform::trig::sin_cos(phi);
    // p'x = px cos φ − py sin φ, p'y = py cos φ + px sin φ
    assert_near!(apply2(m, [2.0, 3.0]), Vec2::new(2.0 * c - 3.0 * s, 3.0 * c + 2.0 * s), 1e-6);
    assert_eq!(m.row(2).to_array(), [0.0, 0.0, 1.0]);
}

#[test]
fn planar_rotation_matches_glam() {
    assert_near!(planar::rotation(1.1), Mat3::from_angle(1.1), 1e-6);
}

#[test]
fn planar_rotation_about_a_point_fixes_that_point() {
    let pivot = Vec2::new(3.0, -1.0);
    let m = planar::rotation_about_point(FRAC_PI_2, pivot);
    assert_near!(m.transform_point2(pivot), pivot, 1e-6);
    // (4, −1) is one unit right of the pivot; a quarter turn puts it one unit above.
    assert_near!(apply2(m, [4.0, -1.0]), Vec2::new(3.0, 0.0), 1e-6);
}

#[test]
fn planar_translation_scaling_and_shear_move_sample_points() {
    assert_eq!(apply2(planar::translation(Vec2::new(2.0, -3.0)), [1.0, 1.0]), Vec2::new(3.0, -2.0));
    assert_eq!(apply2(planar::scaling(Vec2::new(2.0, -0.5)), [3.0, 4.0]), Vec2::new(6.0, -2.0));
    assert_eq!(apply2(planar::shear(2.0, 0.0), [1.0, 3.0]), Vec2::new(7.0, 3.0));
    assert_eq!(apply2(planar::shear(0.0, 2.0), [1.0, 3.0]), Vec2::new(1.0, 5.0));
    assert_eq!(planar::translation(Vec2::new(2.0, -3.0)), Mat3::from_translation(Vec2::new(2.0, -3.0)));
    assert_eq!(planar::scaling(Vec2::new(2.0, 5.0)), Mat3::from_scale(Vec2::new(2.0, 5.0)));
}

#[test]
fn reflection_across_lines() {
    // The line y = 1.
    let m = planar::reflection_across_line(Vec2::new(0.0, 1.0), Vec2::new(3.0, 0.0)).unwrap();
    assert_eq!(apply2(m, [5.0, 4.0]), Vec2::new(5.0, -2.0));
    // The diagonal y = x swaps the coordinates.
    let diagonal = planar::reflection_across_line(Vec2::ZERO, Vec2::new(1.0, 1.0)).unwrap();
    assert_near!(apply2(diagonal, [2.0, 7.0]), Vec2::new(7.0, 2.0), 1e-6);
    assert!((diagonal.determinant() + 1.0).abs() < 1e-6);
}

#[test]
fn reflection_across_line_rejects_bad_lines() {
    assert!(matches!(
        planar::reflection_across_line(Vec2::ZERO, Vec2::ZERO),
        Err(TransformError::ZeroVector { .. })
    ));
    assert!(matches!(
        planar::reflection_across_line(Vec2::new(f32::NAN, 0.0), Vec2::X),
        Err(TransformError::NotFinite { .. })
    ));
}

proptest! {
    #[test]
    fn planar_rotation_inverse_is_transpose(phi in angle()) {
        let r = planar::rotation(phi);
        assert_near!(planar::rotation(-phi), r.transpose(), 1e-6);
        prop_assert!((r.determinant() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn half_turn_about_a_point_is_a_point_reflection(p in prop::array::uniform2(-5.0f32..5.0), q in prop::array::uniform2(-5.0f32..5.0)) {
        let (p, q) = (Vec2::from_array(p), Vec2::from_array(q));
        let image = planar::rotation_about_point(PI, p).transform_point2(q);
        assert_near!(image, 2.0 * p - q, 1e-4);
    }
}

proptest! {
    #[test]
    fn line_reflection_is_an_involution_with_determinant_minus_one(
        point in prop::array::uniform2(-5.0f32..5.0),
        direction in prop::array::uniform2(-5.0f32..5.0),
        q in prop::array::uniform2(-5.0f32..5.0),
    ) {
        let (point, direction, q) = (Vec2::from_array(point), Vec2::from_array(direction), Vec2::from_array(q));
        prop_assume!(direction.length() > 0.1);
        let m = planar::reflection_across_line(point, direction).unwrap();
        prop_assert!((m.determinant() + 1.0).abs() < 1e-4);
        assert_near!(m * m, Mat3::IDENTITY, 1e-4);
        // Points on the line stay put; the midpoint of q and its image lies on the line.
        assert_near!(m.transform_point2(point + 0.7 * direction), point + 0.7 * direction, 1e-4);
        let midpoint = (q + m.transform_point2(q)) / 2.0;
        prop_assert!((midpoint - point).perp_dot(direction.normalize()).abs() < 1e-3);
    }
}
