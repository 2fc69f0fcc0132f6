//! Change of basis (the lecture's worked examples, erratum 3), the aligned
//! orthonormal frame, and look-at against glam.

use gimbal::transform::TransformError;
use gimbal::transform::basis::{Basis2, Basis3};
use gimbal::transform::orthonormal::{look_at, orthonormal_basis_along};
use glam::camera::rh::view::look_at_mat4;
use glam::{Mat3, Mat4, Vec2, Vec3};
use proptest::prelude::*;

/// Asserts that two glam values agree within `eps` in every component.
macro_rules! assert_near {
    ($a:expr, $b:expr, $eps:expr) => {{
        let (a, b, eps) = ($a, $b, $eps);
        assert!(a.abs_diff_eq(b, eps), "{a:?}\n  is not within {eps} of\n{b:?}");
    }};
}

fn lecture_basis() -> Basis2 {
    Basis2 { u: Vec2::new(3.0 / 5.0, 4.0 / 5.0), v: Vec2::new(-4.0 / 5.0, 3.0 / 5.0), origin: Vec2::ZERO }
}

#[test]
fn lecture_parent_to_child_example() {
    // p_P = (2/5, 11/5) ↦ p_C = (2, 1), through the rows uᵀ, vᵀ.
    let m = lecture_basis().parent_to_child().unwrap();
    assert_near!(m.transform_point2(Vec2::new(2.0 / 5.0, 11.0 / 5.0)), Vec2::new(2.0, 1.0), 1e-6);
    assert_near!(m.row(0), Vec3::new(0.6, 0.8, 0.0), 1e-7);
    assert_near!(m.row(1), Vec3::new(-0.8, 0.6, 0.0), 1e-7);
}

#[test]
fn lecture_child_to_parent_example() {
    // p_C = (2, 1) ↦ p_P = (2/5, 11/5), through the columns u, v.
    let m = lecture_basis().child_to_parent();
    assert_near!(m.transform_point2(Vec2::new(2.0, 1.0)), Vec2::new(2.0 / 5.0, 11.0 / 5.0), 1e-6);
    assert_eq!(m.col(0), Vec3::new(0.6, 0.8, 0.0));
    assert_eq!(m.col(1), Vec3::new(-0.8, 0.6, 0.0));
}

#[test]
fn lecture_child_to_parent_with_origin_erratum_3() {
    // The matrix [0 1 2; −1 0 2; 0 0 1]: columns u = (0, −1), v = (1, 0), e = (2, 2).
    let basis = Basis2 { u: Vec2::new(0.0, -1.0), v: Vec2::new(1.0, 0.0), origin: Vec2::new(2.0, 2.0) };
    let m = basis.child_to_parent();
    assert_eq!(m.row(0), Vec3::new(0.0, 1.0, 2.0));
    assert_eq!(m.row(1), Vec3::new(-1.0, 0.0, 2.0));
    assert_eq!(m.row(2), Vec3::new(0.0, 0.0, 1.0));
    assert_eq!(m * Vec3::new(-1.0, -1.0, 1.0), Vec3::new(1.0, 3.0, 1.0));
    // And back.
    assert_eq!(basis.parent_to_child().unwrap().transform_point2(Vec2::new(1.0, 3.0)), Vec2::new(-1.0, -1.0));
}

#[test]
fn general_2d_basis_goes_through_the_inverse() {
    let basis = Basis2 { u: Vec2::new(2.0, 0.0), v: Vec2::new(1.0, 1.0), origin: Vec2::new(1.0, 0.0) };
    assert!(!basis.is_orthonormal(1e-3));
    // p = e + 1·u + 2·v = (5, 2).
    assert_eq!(basis.child_to_parent().transform_point2(Vec2::new(1.0, 2.0)), Vec2::new(5.0, 2.0));
    assert_near!(
        basis.parent_to_child().unwrap().transform_point2(Vec2::new(5.0, 2.0)),
        Vec2::new(1.0, 2.0),
        1e-6
    );
}

#[test]
fn the_3d_matrix_is_u_v_w_e_over_0_0_0_1() {
    let basis = Basis3 {
        u: Vec3::new(1.0, 2.0, 3.0),
        v: Vec3::new(4.0, 5.0, 6.0),
        w: Vec3::new(7.0, 8.0, 10.0),
        origin: Vec3::new(-1.0, -2.0, -3.0),
    };
    let m = basis.child_to_parent();
    assert_eq!(m.col(0), basis.u.extend(0.0));
    assert_eq!(m.col(1), basis.v.extend(0.0));
    assert_eq!(m.col(2), basis.w.extend(0.0));
    assert_eq!(m.col(3), basis.origin.extend(1.0));
    // General basis: parent→child is the inverse.
    assert_near!(basis.parent_to_child().unwrap(), m.inverse(), 1e-4);
}

#[test]
fn orthonormal_3d_basis_uses_the_rows() {
    let basis = Basis3 { u: Vec3::Y, v: Vec3::Z, w: Vec3::X, origin: Vec3::new(1.0, 2.0, 3.0) };
    assert!(basis.is_orthonormal(1e-6));
    let m = basis.parent_to_child().unwrap();
    assert_eq!(m.row(0), glam::Vec4::new(0.0, 1.0, 0.0, -2.0));
    assert_eq!(m.row(1), glam::Vec4::new(0.0, 0.0, 1.0, -3.0));
    assert_eq!(m.row(2), glam::Vec4::new(1.0, 0.0, 0.0, -1.0));
}

#[test]
fn general_bases_of_any_scale_invert() {
    // Long axes: the length products overflow f32, the inverse does not.
    let long =
        Basis3 { u: Vec3::X * 1e20, v: Vec3::new(1e20, 1e20, 0.0), w: Vec3::Z * 1e20, origin: Vec3::ONE };
    let m = long.parent_to_child().unwrap();
    assert_near!(
        m.transform_point3(long.child_to_parent().transform_point3(Vec3::new(1.0, 2.0, 3.0))),
        Vec3::new(1.0, 2.0, 3.0),
        1e-5
    );
    let short = Basis2 { u: Vec2::new(1e-20, 0.0), v: Vec2::new(1e-20, 2e-20), origin: Vec2::ZERO };
    let m = short.parent_to_child().unwrap();
    assert_near!(m.transform_point2(Vec2::new(2e-20, 2e-20)), Vec2::new(1.0, 1.0), 1e-5);
}

#[test]
fn singular_bases_are_errors() {
    let flat = Basis3 { u: Vec3::X, v: Vec3::Y, w: Vec3::new(1.0, 1.0, 0.0), origin: Vec3::ZERO };
    assert_eq!(flat.parent_to_child(), Err(TransformError::Singular { what: "the basis (u, v, w)" }));
    let collinear = Basis2 { u: Vec2::new(1.0, 1.0), v: Vec2::new(2.0, 2.0), origin: Vec2::ZERO };
    assert_eq!(collinear.parent_to_child(), Err(TransformError::Singular { what: "the basis (u, v)" }));
    let nan = Basis3 { origin: Vec3::new(f32::NAN, 0.0, 0.0), ..Basis3::IDENTITY };
    assert!(matches!(nan.parent_to_child(), Err(TransformError::NotFinite { .. })));
}

fn vec3() -> impl Strategy<Value = Vec3> {
    prop::array::uniform3(-10.0f32..10.0).prop_map(Vec3::from_array)
}

proptest! {
    #[test]
    fn parent_to_child_after_child_to_parent_is_identity(u in vec3(), v in vec3(), w in vec3(), e in vec3()) {
        let volume = u.dot(v.cross(w)).abs();
        prop_assume!(volume > 0.2 * u.length() * v.length() * w.length() && u.length() > 0.5 && v.length() > 0.5 && w.length() > 0.5);
        let basis = Basis3 { u, v, w, origin: e };
        let round_trip = basis.parent_to_child().unwrap() * basis.child_to_parent();
        assert_near!(round_trip, Mat4::IDENTITY, 1e-3);
    }

    #[test]
    fn rotated_frames_are_inverted_by_their_rows(angle in -6.0f32..6.0, e in vec3()) {
        let r = Mat3::from_rotation_y(angle) * Mat3::from_rotation_x(0.3 * angle);
        let basis = Basis3 { u: r.x_axis, v: r.y_axis, w: r.z_axis, origin: e };
        prop_assert!(basis.is_orthonormal(1e-5));
        let m = basis.parent_to_child().unwrap();
        assert_near!(Mat3::from_mat4(m), r.transpose(), 1e-6);
        assert_near!(m * basis.child_to_parent(), Mat4::IDENTITY, 1e-4);
    }

    #[test]
    fn aligned_basis_is_orthonormal_right_handed_and_along_a(a in vec3()) {
        prop_assume!(a.length() > 1e-3);
        let (u, v, w) = orthonormal_basis_along(a).unwrap();
        assert_near!(w, a.normalize(), 1e-6);
        for (x, y) in [(u, v), (u, w), (v, w)] {
            prop_assert!(x.dot(y).abs() < 1e-5);
        }
        for x in [u, v, w] {
            prop_assert!((x.length() - 1.0).abs() < 1e-5);
        }
        assert_near!(u.cross(v), w, 1e-5);
    }
}

#[test]
fn aligned_basis_is_robust_along_and_near_every_axis() {
    // The lecture's warning: t must not be (nearly) collinear with w. Axes
    // and near-axis vectors are where a fixed t would fail.
    let directions = [
        Vec3::X,
        Vec3::Y,
        Vec3::Z,
        -Vec3::X,
        -Vec3::Y,
        -Vec3::Z,
        Vec3::new(1.0, 1e-7, 0.0),
        Vec3::new(1e-7, 1e-7, -1.0),
        Vec3::new(0.0, 1e-30, 1e-30),
        Vec3::new(3e38, 3e38, 0.0),
        Vec3::ONE,
    ];
    for a in directions {
        let (u, v, w) = orthonormal_basis_along(a).unwrap();
        assert_near!(u.cross(v), w, 1e-6);
        assert!(u.dot(w).abs() < 1e-6 && v.dot(w).abs() < 1e-6, "{a:?}");
        assert!(u.is_finite() && v.is_finite() && w.is_finite(), "{a:?}");
    }
}

#[test]
fn aligned_basis_rejects_zero_and_nan() {
    assert!(matches!(orthonormal_basis_along(Vec3::ZERO), Err(TransformError::ZeroVector { .. })));
    assert!(matches!(
        orthonormal_basis_along(Vec3::new(f32::NAN, 1.0, 0.0)),
        Err(TransformError::NotFinite { .. })
    ));
}

// ---- look-at ----

#[test]
fn look_at_matches_glam() {
    let cases = [
        (Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y),
        (Vec3::new(3.0, 2.0, -4.0), Vec3::new(0.5, 0.0, 1.0), Vec3::Y),
        (Vec3::new(-2.0, 7.0, 1.0), Vec3::new(1.0, -1.0, 2.0), Vec3::new(0.2, 1.0, -0.3)),
        (Vec3::new(1.0, 1.0, 1.0), Vec3::ZERO, Vec3::Z),
    ];
    for (eye, target, up) in cases {
        let ours = look_at(eye, target, up).unwrap();
        assert_near!(ours, look_at_mat4(eye, target, up.normalize()), 1e-5);
    }
}

#[test]
fn look_at_puts_the_target_on_the_negative_z_axis() {
    let eye = Vec3::new(4.0, 3.0, 0.0);
    let view = look_at(eye, Vec3::ZERO, Vec3::Y).unwrap();
    assert_near!(view.transform_point3(Vec3::ZERO), Vec3::new(0.0, 0.0, -5.0), 1e-5);
    assert_near!(view.transform_point3(eye), Vec3::ZERO, 1e-6);
    assert!((view.determinant() - 1.0).abs() < 1e-5);
}

#[test]
fn look_at_rejects_degenerate_cameras() {
    let eye = Vec3::new(0.0, 5.0, 0.0);
    assert!(matches!(look_at(eye, Vec3::ZERO, Vec3::Y), Err(TransformError::Dependent { .. })));
    assert!(matches!(look_at(eye, Vec3::ZERO, -Vec3::Y), Err(TransformError::Dependent { .. })));
    assert!(matches!(look_at(eye, eye, Vec3::Y), Err(TransformError::ZeroVector { .. })));
    assert!(matches!(look_at(eye, Vec3::ZERO, Vec3::ZERO), Err(TransformError::ZeroVector { .. })));
    assert!(matches!(look_at(Vec3::NAN, Vec3::ZERO, Vec3::Y), Err(TransformError::NotFinite { .. })));
}

proptest! {
    #[test]
    fn planar_parent_to_child_after_child_to_parent_is_identity(
        u in prop::array::uniform2(-10.0f32..10.0),
        v in prop::array::uniform2(-10.0f32..10.0),
        e in prop::array::uniform2(-10.0f32..10.0),
    ) {
        let (u, v) = (Vec2::from_array(u), Vec2::from_array(v));
        prop_assume!(u.perp_dot(v).abs() > 0.2 * u.length() * v.length() && u.length() > 0.5 && v.length() > 0.5);
        let basis = Basis2 { u, v, origin: Vec2::from_array(e) };
        assert_near!(basis.parent_to_child().unwrap() * basis.child_to_parent(), Mat3::IDENTITY, 1e-4);
    }

    #[test]
    fn planar_rotated_frames_are_inverted_by_their_rows(angle in -6.0f32..6.0, e in prop::array::uniform2(-10.0f32..10.0)) {
        let r = glam::Mat2::from_angle(angle);
        let basis = Basis2 { u: r.x_axis, v: r.y_axis, origin: Vec2::from_array(e) };
        prop_assert!(basis.is_orthonormal(1e-5));
        let m = basis.parent_to_child().unwrap();
        assert_near!(m.row(0).truncate(), r.x_axis, 1e-7);
        assert_near!(m.row(1).truncate(), r.y_axis, 1e-7);
        assert_near!(m * basis.child_to_parent(), Mat3::IDENTITY, 1e-4);
    }
}

#[test]
fn look_at_tolerates_an_up_vector_slightly_off_the_view_direction() {
    let eye = Vec3::new(0.0, 5.0, 0.0);
    // sin(angle) ≈ 1e-5 < PARALLEL_TOLERANCE: refused.
    assert!(look_at(eye, Vec3::ZERO, Vec3::new(1e-5, 1.0, 0.0)).is_err());
    // sin(angle) ≈ 1e-3: accepted, and still agrees with glam.
    let up = Vec3::new(1e-3, 1.0, 0.0);
    assert_near!(look_at(eye, Vec3::ZERO, up).unwrap(), look_at_mat4(eye, Vec3::ZERO, up.normalize()), 1e-4);
}
