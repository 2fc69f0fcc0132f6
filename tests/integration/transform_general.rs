//! The general 4×4 form (assemble, split, apply, erratum 5), the projections
//! built through its P row, and K M⁻¹.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_3, PI};

use gimbal::transform::TransformError;
use gimbal::transform::general::{
    GeneralForm, mat3_from_rows, mat4_from_rows, transform_direction, transform_point,
};
use gimbal::transform::linear_map::{linear_map_2d, linear_map_3d};
use gimbal::transform::projection::{frustum, orthographic, perspective};
use glam::camera::rh::proj::directx;
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use proptest::prelude::*;

/// Asserts that two glam values agree within `eps` in every component.
macro_rules! assert_near {
    ($a:expr, $b:expr, $eps:expr) => {{
        let (a, b, eps) = ($a, $b, $eps);
        assert!(a.abs_diff_eq(b, eps), "{a:?}\n  is not within {eps} of\n{b:?}");
    }};
}

// ---- the form itself ----

#[test]
fn blocks_land_where_the_lecture_draws_them() {
    let form = GeneralForm {
        linear: mat3_from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]),
        translation: Vec3::new(10.0, 11.0, 12.0),
        perspective: Vec3::new(13.0, 14.0, 15.0),
        overall: 16.0,
    };
    let expected = mat4_from_rows([
        [1.0, 2.0, 3.0, 10.0],
        [4.0, 5.0, 6.0, 11.0],
        [7.0, 8.0, 9.0, 12.0],
        [13.0, 14.0, 15.0, 16.0],
    ]);
    assert_eq!(form.to_matrix(), expected);
    assert_eq!(expected.row(3), Vec4::new(13.0, 14.0, 15.0, 16.0));
    assert_eq!(expected.col(3), Vec4::new(10.0, 11.0, 12.0, 16.0));
}

#[test]
fn identity_form_is_the_identity_matrix() {
    assert_eq!(GeneralForm::IDENTITY.to_matrix(), Mat4::IDENTITY);
    assert_eq!(GeneralForm::from_matrix(Mat4::IDENTITY), GeneralForm::IDENTITY);
}

fn finite() -> impl Strategy<Value = f32> {
    -100.0f32..100.0
}

proptest! {
    #[test]
    fn split_then_assemble_is_the_identity(entries in prop::array::uniform16(finite())) {
        let m = Mat4::from_cols_array(&entries);
        prop_assert_eq!(GeneralForm::from_matrix(m).to_matrix(), m);
    }

    #[test]
    fn assemble_then_split_is_the_identity(
        l in prop::array::uniform9(finite()),
        t in prop::array::uniform3(finite()),
        p in prop::array::uniform3(finite()),
        o in finite(),
    ) {
        let form = GeneralForm {
            linear: Mat3::from_cols_array(&l),
            translation: Vec3::from_array(t),
            perspective: Vec3::from_array(p),
            overall: o,
        };
        prop_assert_eq!(GeneralForm::from_matrix(form.to_matrix()), form);
    }
}

// ---- applying it ----

#[test]
fn points_get_translated_directions_do_not() {
    let m = GeneralForm {
        linear: Mat3::from_diagonal(Vec3::new(2.0, 2.0, 2.0)),
        translation: Vec3::new(1.0, 0.0, -1.0),
        ..GeneralForm::IDENTITY
    }
    .to_matrix();
    assert_eq!(transform_point(&m, Vec3::new(1.0, 2.0, 3.0)), Ok(Vec3::new(3.0, 4.0, 5.0)));
    assert_eq!(transform_direction(&m, Vec3::new(1.0, 2.0, 3.0)), Vec3::new(2.0, 4.0, 6.0));
}

#[test]
fn erratum_5_the_corner_divides_points_by_o() {
    for o in [2.0f32, 4.0, 0.5, -1.0] {
        let m = GeneralForm { overall: o, ..GeneralForm::IDENTITY }.to_matrix();
        let p = Vec3::new(4.0, -8.0, 2.0);
        // Not "scaled by O": divided by it.
        assert_eq!(transform_point(&m, p), Ok(p / o), "O = {o}");
    }
    // O = 2 with a translation: the translation is halved too.
    let m = GeneralForm { overall: 2.0, translation: Vec3::new(2.0, 0.0, 0.0), ..GeneralForm::IDENTITY }
        .to_matrix();
    assert_eq!(transform_point(&m, Vec3::new(4.0, 4.0, 4.0)), Ok(Vec3::new(3.0, 2.0, 2.0)));
}

#[test]
fn corner_does_not_touch_directions() {
    let m = GeneralForm { overall: 2.0, ..GeneralForm::IDENTITY }.to_matrix();
    assert_eq!(transform_direction(&m, Vec3::new(1.0, 2.0, 3.0)), Vec3::new(1.0, 2.0, 3.0));
}

#[test]
fn perspective_row_divides_by_the_dot_product() {
    // P = (0, 0, 1), O = 0: w = z, so (x, y, z) ↦ (x/z, y/z, 1).
    let m = GeneralForm { perspective: Vec3::Z, overall: 0.0, ..GeneralForm::IDENTITY }.to_matrix();
    assert_eq!(transform_point(&m, Vec3::new(2.0, 4.0, 2.0)), Ok(Vec3::new(1.0, 2.0, 1.0)));
}

#[test]
fn points_sent_to_infinity_are_errors() {
    let m = GeneralForm { overall: 0.0, ..GeneralForm::IDENTITY }.to_matrix();
    assert_eq!(transform_point(&m, Vec3::ONE), Err(TransformError::PointAtInfinity { w: 0.0 }));
    let projective = GeneralForm { perspective: Vec3::Z, overall: 0.0, ..GeneralForm::IDENTITY }.to_matrix();
    assert!(matches!(
        transform_point(&projective, Vec3::new(1.0, 1.0, 0.0)),
        Err(TransformError::PointAtInfinity { .. })
    ));
    assert!(matches!(
        transform_point(&Mat4::IDENTITY, Vec3::new(f32::NAN, 0.0, 0.0)),
        Err(TransformError::NotFinite { .. })
    ));
}

// ---- projections ----

#[test]
fn perspective_matches_glam() {
    for (fovy, aspect, near, far) in
        [(FRAC_PI_3, 1.5, 0.1, 100.0), (FRAC_PI_2, 1.0, 1.0, 10.0), (0.2, 0.5, 3.0, 4.0)]
    {
        let ours = perspective(fovy, aspect, near, far).unwrap();
        assert_near!(ours, directx::perspective(fovy, aspect, near, far), 1e-5);
    }
}

#[test]
fn perspective_uses_the_p_row_and_a_zero_corner() {
    let form = GeneralForm::from_matrix(perspective(FRAC_PI_2, 2.0, 1.0, 3.0).unwrap());
    assert_eq!(form.perspective, Vec3::new(0.0, 0.0, -1.0));
    assert_eq!(form.overall, 0.0);
    // fovy = 90°: cot 45° = 1, so the x scale is 1/aspect and the y scale 1.
    assert!((form.linear.x_axis.x - 0.5).abs() < 1e-6);
    assert!((form.linear.y_axis.y - 1.0).abs() < 1e-6);
}

#[test]
fn perspective_maps_near_to_depth_0_and_far_to_depth_1() {
    let m = perspective(FRAC_PI_3, 1.0, 0.5, 50.0).unwrap();
    assert!(transform_point(&m, Vec3::new(0.0, 0.0, -0.5)).unwrap().z.abs() < 1e-6);
    assert!((transform_point(&m, Vec3::new(0.0, 0.0, -50.0)).unwrap().z - 1.0).abs() < 1e-5);
    // A point at the top of the field of view lands on y = 1.
    let top = trig_tan(FRAC_PI_3 / 2.0) * 10.0;
    assert!((transform_point(&m, Vec3::new(0.0, top, -10.0)).unwrap().y - 1.0).abs() < 1e-5);
}

fn trig_tan(x: f32) -> f32 {
    gimbal::transform::trig::tan(x)
}

#[test]
fn frustum_matches_glam_and_the_symmetric_perspective() {
    let ours = frustum(-1.0, 3.0, -2.0, 0.5, 1.0, 20.0).unwrap();
    assert_near!(ours, directx::frustum(-1.0, 3.0, -2.0, 0.5, 1.0, 20.0), 1e-6);
    let (near, fovy, aspect) = (0.5f32, 1.0f32, 1.6f32);
    let half_height = near * trig_tan(fovy / 2.0);
    let half_width = half_height * aspect;
    let symmetric = frustum(-half_width, half_width, -half_height, half_height, near, 9.0).unwrap();
    assert_near!(symmetric, perspective(fovy, aspect, near, 9.0).unwrap(), 1e-5);
}

#[test]
fn frustum_corners_land_on_the_clip_cube_corners() {
    let m = frustum(-1.0, 3.0, -2.0, 0.5, 1.0, 20.0).unwrap();
    assert_near!(transform_point(&m, Vec3::new(3.0, 0.5, -1.0)).unwrap(), Vec3::new(1.0, 1.0, 0.0), 1e-6);
    assert_near!(transform_point(&m, Vec3::new(-1.0, -2.0, -1.0)).unwrap(), Vec3::new(-1.0, -1.0, 0.0), 1e-6);
    // On the far plane the frustum is 20× larger.
    assert_near!(transform_point(&m, Vec3::new(60.0, 10.0, -20.0)).unwrap(), Vec3::new(1.0, 1.0, 1.0), 1e-5);
}

#[test]
fn orthographic_matches_glam_and_maps_the_box() {
    let ours = orthographic(-2.0, 4.0, -1.0, 1.0, 0.5, 10.0).unwrap();
    assert_near!(ours, directx::orthographic(-2.0, 4.0, -1.0, 1.0, 0.5, 10.0), 1e-6);
    assert_near!(transform_point(&ours, Vec3::new(4.0, 1.0, -0.5)).unwrap(), Vec3::new(1.0, 1.0, 0.0), 1e-6);
    assert_near!(
        transform_point(&ours, Vec3::new(-2.0, -1.0, -10.0)).unwrap(),
        Vec3::new(-1.0, -1.0, 1.0),
        1e-6
    );
    let form = GeneralForm::from_matrix(ours);
    assert_eq!((form.perspective, form.overall), (Vec3::ZERO, 1.0));
}

#[test]
fn projections_reject_bad_domains() {
    let bad_perspectives = [
        (0.0, 1.0, 0.1, 10.0),
        (PI, 1.0, 0.1, 10.0),
        (-0.5, 1.0, 0.1, 10.0),
        (1.0, 0.0, 0.1, 10.0),
        (1.0, -1.0, 0.1, 10.0),
        (1.0, 1.0, 0.0, 10.0),
        (1.0, 1.0, -1.0, 10.0),
        (1.0, 1.0, 10.0, 10.0),
        (1.0, 1.0, 10.0, 5.0),
        (f32::NAN, 1.0, 0.1, 10.0),
        (1.0, 1.0, 0.1, f32::INFINITY),
    ];
    for (fovy, aspect, near, far) in bad_perspectives {
        assert!(
            perspective(fovy, aspect, near, far).is_err(),
            "perspective({fovy}, {aspect}, {near}, {far})"
        );
    }
    assert!(frustum(1.0, 1.0, -1.0, 1.0, 1.0, 2.0).is_err());
    assert!(frustum(-1.0, 1.0, 2.0, 2.0, 1.0, 2.0).is_err());
    assert!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 2.0).is_err());
    assert!(frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 2.0).is_err());
    assert!(frustum(-1.0, f32::NAN, -1.0, 1.0, 1.0, 2.0).is_err());
    assert!(orthographic(0.0, 0.0, -1.0, 1.0, 0.0, 1.0).is_err());
    assert!(orthographic(-1.0, 1.0, 1.0, 1.0, 0.0, 1.0).is_err());
    assert!(orthographic(-1.0, 1.0, -1.0, 1.0, 3.0, 3.0).is_err());
    assert!(orthographic(-1.0, 1.0, -1.0, 1.0, f32::NEG_INFINITY, 3.0).is_err());
    // The error names the problem.
    let message = perspective(1.0, 1.0, 5.0, 2.0).unwrap_err().to_string();
    assert!(message.contains("near must be < far"), "{message}");
}

#[test]
fn a_tiny_frustum_errors_instead_of_overflowing() {
    // 2n / (r − l) overflows f32: an error, not an infinite matrix.
    assert!(matches!(frustum(0.0, 1e-38, -1.0, 1.0, 1e30, 1e31), Err(TransformError::NotFinite { .. })));
}

// ---- K M⁻¹ ----

#[test]
fn linear_map_2d_sends_u_to_x_and_v_to_y() {
    let (u, v) = (Vec2::new(1.0, 2.0), Vec2::new(3.0, -1.0));
    let (x, y) = (Vec2::new(0.0, 5.0), Vec2::new(-2.0, 1.0));
    let m = linear_map_2d(u, v, x, y).unwrap();
    assert_near!(m.transform_vector2(u), x, 1e-5);
    assert_near!(m.transform_vector2(v), y, 1e-5);
    // Homogeneous 2D form: no translation, bottom row (0, 0, 1).
    assert_eq!(m.row(2), Vec3::new(0.0, 0.0, 1.0));
    assert_eq!(m.z_axis, Vec3::Z);
}

#[test]
fn linear_map_onto_the_axes_is_the_inverse_basis() {
    // K = I: K M⁻¹ = M⁻¹ sends u to e_x, v to e_y (step 1 of the lecture).
    let (u, v) = (Vec2::new(2.0, 0.0), Vec2::new(0.0, 4.0));
    let m = linear_map_2d(u, v, Vec2::X, Vec2::Y).unwrap();
    assert_eq!(m, Mat3::from_scale(Vec2::new(0.5, 0.25)));
}

#[test]
fn linear_map_rejects_dependent_vectors() {
    let dependent = TransformError::Dependent { what: "u and v" };
    assert_eq!(
        linear_map_2d(Vec2::new(1.0, 2.0), Vec2::new(-2.0, -4.0), Vec2::X, Vec2::Y),
        Err(dependent.clone())
    );
    assert_eq!(linear_map_2d(Vec2::ZERO, Vec2::Y, Vec2::X, Vec2::Y), Err(dependent.clone()));
    // Nearly parallel (angle 1e-7 rad): below the relative tolerance.
    assert_eq!(linear_map_2d(Vec2::new(1.0, 0.0), Vec2::new(1.0, 1e-7), Vec2::X, Vec2::Y), Err(dependent));
    assert!(matches!(
        linear_map_3d(Vec3::X, Vec3::Y, Vec3::new(1.0, 1.0, 0.0), Vec3::X, Vec3::Y, Vec3::Z),
        Err(TransformError::Dependent { .. })
    ));
    assert!(matches!(
        linear_map_2d(Vec2::X, Vec2::Y, Vec2::new(f32::NAN, 0.0), Vec2::Y),
        Err(TransformError::NotFinite { .. })
    ));
}

#[test]
fn dependence_is_judged_relative_to_length() {
    // Short but perpendicular vectors are independent.
    let m = linear_map_2d(Vec2::new(1e-3, 0.0), Vec2::new(0.0, 1e-3), Vec2::X, Vec2::Y).unwrap();
    assert_near!(m, Mat3::from_scale(Vec2::splat(1000.0)), 1e-2);
    // Long vectors whose length product overflows f32 are still independent.
    let m = linear_map_2d(Vec2::new(1e20, 0.0), Vec2::new(0.0, 1e20), Vec2::X, Vec2::Y).unwrap();
    assert_near!(m, Mat3::from_scale(Vec2::splat(1e-20)), 1e-26);
    let m = linear_map_3d(Vec3::X * 1e15, Vec3::Y * 1e15, Vec3::Z * 1e15, Vec3::X, Vec3::Y, Vec3::Z).unwrap();
    assert_near!(m, Mat4::from_scale(Vec3::splat(1e-15)), 1e-21);
}

fn vec3() -> impl Strategy<Value = Vec3> {
    prop::array::uniform3(-10.0f32..10.0).prop_map(Vec3::from_array)
}

fn vec2() -> impl Strategy<Value = Vec2> {
    prop::array::uniform2(-10.0f32..10.0).prop_map(Vec2::from_array)
}

proptest! {
    #[test]
    fn k_m_inverse_sends_u_to_x_and_v_to_y(u in vec2(), v in vec2(), x in vec2(), y in vec2()) {
        // Well-conditioned inputs only: |sin(u, v)| > 0.1.
        prop_assume!(u.perp_dot(v).abs() > 0.1 * u.length() * v.length() && u.length() > 0.1 && v.length() > 0.1);
        let m = linear_map_2d(u, v, x, y).unwrap();
        assert_near!(m.transform_vector2(u), x, 1e-3);
        assert_near!(m.transform_vector2(v), y, 1e-3);
    }

    #[test]
    fn k_m_inverse_in_3d(u in vec3(), v in vec3(), w in vec3(), x in vec3(), y in vec3(), z in vec3()) {
        let volume = u.dot(v.cross(w)).abs();
        prop_assume!(volume > 0.2 * u.length() * v.length() * w.length() && u.length() > 0.1 && v.length() > 0.1 && w.length() > 0.1);
        let m = linear_map_3d(u, v, w, x, y, z).unwrap();
        assert_near!(m.transform_vector3(u), x, 1e-3);
        assert_near!(m.transform_vector3(v), y, 1e-3);
        assert_near!(m.transform_vector3(w), z, 1e-3);
        let form = GeneralForm::from_matrix(m);
        prop_assert_eq!((form.translation, form.perspective, form.overall), (Vec3::ZERO, Vec3::ZERO, 1.0));
    }
}
