//! `rotate-2d A [about PX PY]`: the lecture's "Rotations – 2D case" as an op.
//! The 3×3 homogeneous matrix acts on x and y of the 4×4 form and leaves z
//! alone; about a point it is T(p)·R·T(−p), so the point stays fixed.

use std::f32::consts::FRAC_PI_2;

use gimbal::transform::op::{Op, usage};
use gimbal::transform::planar::{embed_in_xy, rotation, rotation_about_point};
use gimbal::transform::trig;
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use proptest::prelude::*;

fn op(text: &str) -> Op {
    text.parse().unwrap_or_else(|e| panic!("`{text}` should parse: {e}"))
}

fn matrix(text: &str) -> Mat4 {
    op(text).matrix().unwrap_or_else(|e| panic!("`{text}` should have a matrix: {e}"))
}

#[test]
fn about_the_origin_is_the_lecture_matrix_in_the_xy_block() {
    // 30°: cos = √3/2, sin = 1/2; rows x: [c, −s, 0, 0], y: [s, c, 0, 0], z and w untouched.
    let (s, c) = trig::sin_cos(trig::radians(30.0));
    let expected = Mat4::from_cols(Vec4::new(c, s, 0.0, 0.0), Vec4::new(-s, c, 0.0, 0.0), Vec4::Z, Vec4::W);
    assert_eq!(matrix("rotate-2d 30deg"), expected);
    assert!((c - 3f32.sqrt() / 2.0).abs() < 1e-7 && (s - 0.5).abs() < 1e-7);
    // The same rotation as rotate-z (glam as the oracle), z untouched.
    assert!(matrix("rotate-2d 30deg").abs_diff_eq(Mat4::from_rotation_z(30f32.to_radians()), 1e-6));
}

#[test]
fn a_quarter_turn_about_a_point_keeps_the_point_and_moves_others_by_hand() {
    let m = matrix("rotate-2d 90deg about 1 2");
    // The centre stays, at any depth.
    assert!(m.transform_point3(Vec3::new(1.0, 2.0, 5.0)).abs_diff_eq(Vec3::new(1.0, 2.0, 5.0), 1e-6));
    // (2, 2) is one unit right of the centre: a quarter turn puts it one unit above, (1, 3).
    assert!(m.transform_point3(Vec3::new(2.0, 2.0, -3.0)).abs_diff_eq(Vec3::new(1.0, 3.0, -3.0), 1e-6));
    // Translation column: T(p)·R·T(−p) has t = p − R p = (1, 2) − (−2, 1) = (3, 1).
    assert!(m.w_axis.abs_diff_eq(Vec4::new(3.0, 1.0, 0.0, 1.0), 1e-6), "{:?}", m.w_axis);
    // Directions (w = 0) turn but do not move.
    assert!(m.transform_vector3(Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
}

#[test]
fn the_embedding_places_the_homogeneous_row_and_column_in_the_fourth() {
    // A general 3×3 (with a projective bottom row) lands entry by entry.
    let m3 = Mat3::from_cols(Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0), Vec3::new(7.0, 8.0, 9.0));
    let m4 = embed_in_xy(m3);
    assert_eq!(m4.row(0), Vec4::new(1.0, 4.0, 0.0, 7.0));
    assert_eq!(m4.row(1), Vec4::new(2.0, 5.0, 0.0, 8.0));
    assert_eq!(m4.row(2), Vec4::new(0.0, 0.0, 1.0, 0.0));
    assert_eq!(m4.row(3), Vec4::new(3.0, 6.0, 0.0, 9.0));
    assert_eq!(embed_in_xy(Mat3::IDENTITY), Mat4::IDENTITY);
}

#[test]
fn the_op_is_the_planar_library_matrix_embedded() {
    let angle = trig::radians(-35.0);
    assert_eq!(matrix("rotate-2d -35deg"), embed_in_xy(rotation(angle)));
    assert_eq!(
        matrix("rotate-2d -35deg about 0.5 -0.25"),
        embed_in_xy(rotation_about_point(angle, Vec2::new(0.5, -0.25)))
    );
    // `about 0 0` is the rotation about the origin.
    assert_eq!(matrix("rotate-2d 1rad about 0 0"), matrix("rotate-2d 1rad"));
    assert_eq!(op("rotate-2d 90 deg").name(), "rotate-2d");
}

#[test]
fn printing_round_trips() {
    for text in ["rotate-2d 30deg", "rotate-2d -0.25rad about 1.5 -2", "rotate-2d 400deg about 0 3"] {
        let parsed = op(text);
        let printed = parsed.to_string();
        assert!(printed.starts_with("rotate-2d "), "{printed}");
        assert_eq!(printed.parse::<Op>().unwrap(), parsed, "{printed}");
    }
    assert_eq!(op("rotate-2d 1rad").to_string(), "rotate-2d 1rad");
    assert_eq!(op("rotate-2d 1rad about 2 3").to_string(), "rotate-2d 1rad about 2 3");
}

#[test]
fn bad_rotate_2d_strings_say_what_was_expected() {
    let cases: [(&str, &str); 6] = [
        ("rotate-2d", "takes 1 or 4 values"),
        ("rotate-2d 30", "has no unit"),
        ("rotate-2d 30deg 1 2", "takes 1 or 4 values"),
        ("rotate-2d 30deg around 1 2", "is not the keyword `about`"),
        ("rotate-2d 30deg about 1 nan", "not a finite number"),
        ("rotate-2d 30deg about x 2", "`x` is not a number; expected PX"),
    ];
    for (text, part) in cases {
        let error = text.parse::<Op>().expect_err(text);
        let message = error.to_string();
        assert!(message.starts_with(&format!("in `{text}`: ")), "{message}");
        assert!(message.contains(part), "`{text}`: {message}");
    }
    assert_eq!(usage("rotate-2d"), Some("rotate-2d ANGLE [about PX PY]"));
}

proptest! {
    #[test]
    fn the_rotation_is_rigid_in_xy_and_keeps_z(
        degrees in -720.0f32..720.0,
        px in -10.0f32..10.0,
        py in -10.0f32..10.0,
    ) {
        let m = matrix(&format!("rotate-2d {degrees}deg about {px} {py}"));
        // Orthonormal linear block with det +1 (a rotation, not a mirror).
        let linear = glam::Mat3::from_mat4(m);
        prop_assert!((linear.determinant() - 1.0).abs() < 1e-5);
        prop_assert!((linear.transpose() * linear).abs_diff_eq(Mat3::IDENTITY, 1e-5));
        // z row and column untouched, bottom row affine.
        prop_assert_eq!(m.row(2), Vec4::Z);
        prop_assert_eq!(m.row(3), Vec4::W);
        // The centre is fixed.
        let centre = m.transform_point3(Vec3::new(px, py, 0.0));
        prop_assert!(centre.abs_diff_eq(Vec3::new(px, py, 0.0), 1e-4), "{:?}", centre);
        // Turning by −angle undoes it.
        let back = matrix(&format!("rotate-2d {}deg about {px} {py}", -degrees));
        prop_assert!((back * m).abs_diff_eq(Mat4::IDENTITY, 1e-4));
    }
}

#[test]
fn a_quarter_turn_matches_the_rotate_z_quarter_turn() {
    assert!(matrix("rotate-2d 90deg").abs_diff_eq(Mat4::from_rotation_z(FRAC_PI_2), 1e-6));
}
