//! Euler angles: the twelve orders in both frames against glam and the
//! lecture's elemental matrices, the round trip through the matrix, and
//! gimbal lock.

use std::f32::consts::{FRAC_PI_2, PI};

use gimbal::transform::TransformError;
use gimbal::transform::atomic;
use gimbal::transform::euler::{
    Axis, Euler, GIMBAL_LOCK_TOLERANCE, Order, RotationAxes, elemental_rotation, yaw_pitch_roll,
};
use gimbal::transform::quaternion::Quaternion;
use glam::{EulerRot, Mat3, Vec3};
use proptest::prelude::*;

/// Entries of rotation matrices are at most 1; three `f32` products leave
/// errors of a few tens of ulps of 1.0 (1 ulp ≈ 1.2e-7).
const MATRIX_TOLERANCE: f32 = 1e-5;

const AXES: [RotationAxes; 2] = [RotationAxes::Extrinsic, RotationAxes::Intrinsic];

/// glam's name for our order and axes. glam's `EulerRot::XYZ` is intrinsic
/// `Rx(a)·Ry(b)·Rz(c)` and `XYZEx` extrinsic `Rz(c)·Ry(b)·Rx(a)` (its docs),
/// with the angles given in the order of the letters, as ours.
fn glam_rot(order: Order, axes: RotationAxes) -> EulerRot {
    use EulerRot::*;
    let (intrinsic, extrinsic) = match order {
        Order::Xyz => (XYZ, XYZEx),
        Order::Xzy => (XZY, XZYEx),
        Order::Yxz => (YXZ, YXZEx),
        Order::Yzx => (YZX, YZXEx),
        Order::Zxy => (ZXY, ZXYEx),
        Order::Zyx => (ZYX, ZYXEx),
        Order::Xyx => (XYX, XYXEx),
        Order::Xzx => (XZX, XZXEx),
        Order::Yxy => (YXY, YXYEx),
        Order::Yzy => (YZY, YZYEx),
        Order::Zxz => (ZXZ, ZXZEx),
        Order::Zyz => (ZYZ, ZYZEx),
    };
    match axes {
        RotationAxes::Intrinsic => intrinsic,
        RotationAxes::Extrinsic => extrinsic,
    }
}

fn glam_elemental(axis: Axis, angle: f32) -> Mat3 {
    match axis {
        Axis::X => Mat3::from_rotation_x(angle),
        Axis::Y => Mat3::from_rotation_y(angle),
        Axis::Z => Mat3::from_rotation_z(angle),
    }
}

fn euler(order: Order, axes: RotationAxes, angles: [f32; 3]) -> Euler {
    Euler::new(order, axes, angles).unwrap()
}

/// The difference between two angles, brought into (−π, π].
fn angle_difference(a: f32, b: f32) -> f32 {
    let d = (a - b).rem_euclid(2.0 * PI);
    if d > PI { d - 2.0 * PI } else { d }
}

#[test]
fn elemental_rotations_are_the_lecture_matrices() {
    let (s, c) = (0.6f32, 0.8f32); // an angle with sin 0.6, cos 0.8
    let angle = s.atan2(c);
    let close =
        |m: Mat3, rows: [[f32; 3]; 3]| m.abs_diff_eq(Mat3::from_cols_array_2d(&rows).transpose(), 1e-6);
    assert!(close(elemental_rotation(Axis::X, angle), [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]));
    assert!(close(elemental_rotation(Axis::Y, angle), [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]));
    assert!(close(elemental_rotation(Axis::Z, angle), [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]));
}

#[test]
fn a_single_nonzero_angle_is_the_atomic_rotation_bit_for_bit() {
    // `euler xyz a 0 0` and `rotate-x a` must render identically.
    for angle in [-2.0f32, 0.3, 1.0] {
        for axes in AXES {
            assert_eq!(euler(Order::Xyz, axes, [angle, 0.0, 0.0]).to_matrix(), atomic::rotation_x(angle));
            assert_eq!(euler(Order::Zyz, axes, [0.0, angle, 0.0]).to_matrix(), atomic::rotation_y(angle));
            assert_eq!(euler(Order::Xyz, axes, [0.0, 0.0, angle]).to_matrix(), atomic::rotation_z(angle));
        }
    }
}

#[test]
fn the_issue_s_zyx_example_in_both_frames() {
    let (a, b, c) = (0.3f32, -0.7, 1.1);
    let rx = elemental_rotation(Axis::X, c);
    let ry = elemental_rotation(Axis::Y, b);
    let rz = elemental_rotation(Axis::Z, a);
    assert_eq!(euler(Order::Zyx, RotationAxes::Extrinsic, [a, b, c]).to_mat3(), rx * ry * rz);
    assert_eq!(euler(Order::Zyx, RotationAxes::Intrinsic, [a, b, c]).to_mat3(), rz * ry * rx);
    assert_eq!(RotationAxes::default(), RotationAxes::Extrinsic);
}

#[test]
fn extrinsic_rotates_about_fixed_axes_first_letter_first() {
    // Extrinsic zyx 90° 90° 0: z-quarter-turn takes x to y, then the fixed
    // y-quarter-turn leaves y alone.
    let m = euler(Order::Zyx, RotationAxes::Extrinsic, [FRAC_PI_2, FRAC_PI_2, 0.0]).to_mat3();
    assert!((m * Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    // Intrinsic zyx 90° 90° 0 is Rz(90°)·Ry(90°): Ry takes z to x, then Rz takes x to y.
    let m = euler(Order::Zyx, RotationAxes::Intrinsic, [FRAC_PI_2, FRAC_PI_2, 0.0]).to_mat3();
    assert!((m * Vec3::Z).abs_diff_eq(Vec3::Y, 1e-6));
}

#[test]
fn every_order_and_axes_matches_glam() {
    let angles = [0.4f32, -1.2, 2.3];
    for order in Order::ALL {
        for axes in AXES {
            let ours = euler(order, axes, angles).to_mat3();
            let glams = Mat3::from_euler(glam_rot(order, axes), angles[0], angles[1], angles[2]);
            assert!(ours.abs_diff_eq(glams, MATRIX_TOLERANCE), "{order} {axes}");
            assert_eq!(euler(order, axes, angles).to_matrix(), glam::Mat4::from_mat3(ours));
        }
    }
}

#[test]
fn orders_parse_and_print_lowercase() {
    for order in Order::ALL {
        let text = order.to_string();
        assert_eq!(text.len(), 3);
        assert_eq!(text.parse::<Order>().unwrap(), order);
        assert_eq!(text.to_uppercase().parse::<Order>().unwrap(), order);
        let [first, _, last] = order.axes();
        assert_eq!(order.is_proper(), first == last);
    }
    assert_eq!(Order::ALL.iter().filter(|o| o.is_proper()).count(), 6);
    let error = "xxz".parse::<Order>().unwrap_err();
    let TransformError::OutOfDomain(message) = error else { panic!("wrong error kind") };
    assert!(message.contains("`xxz`"), "{message}");
    for order in Order::ALL {
        assert!(message.contains(&order.to_string()), "{message}");
    }
    assert_eq!("extrinsic".parse::<RotationAxes>().unwrap(), RotationAxes::Extrinsic);
    assert_eq!("Intrinsic".parse::<RotationAxes>().unwrap(), RotationAxes::Intrinsic);
    assert!("moving".parse::<RotationAxes>().unwrap_err().to_string().contains("`extrinsic` or `intrinsic`"));
    assert_eq!(RotationAxes::Intrinsic.to_string(), "intrinsic");
}

#[test]
fn yaw_pitch_roll_is_intrinsic_yxz_for_a_y_up_world() {
    let e = yaw_pitch_roll(0.5, 0.25, 0.125).unwrap();
    assert_eq!((e.order, e.axes, e.angles), (Order::Yxz, RotationAxes::Intrinsic, [0.5, 0.25, 0.125]));
    let glams = Mat3::from_euler(EulerRot::YXZ, 0.5, 0.25, 0.125);
    assert!(e.to_mat3().abs_diff_eq(glams, MATRIX_TOLERANCE));
    let forward = -Vec3::Z;
    // Positive yaw turns the view towards −X (counter-clockwise from above).
    let yawed = yaw_pitch_roll(FRAC_PI_2, 0.0, 0.0).unwrap().to_mat3() * forward;
    assert!(yawed.abs_diff_eq(-Vec3::X, 1e-6));
    // Positive pitch lifts it towards +Y.
    let pitched = yaw_pitch_roll(0.0, FRAC_PI_2, 0.0).unwrap().to_mat3() * forward;
    assert!(pitched.abs_diff_eq(Vec3::Y, 1e-6));
    // Roll turns about the line of sight: forward stays, +X goes to +Y.
    let rolled = yaw_pitch_roll(0.0, 0.0, FRAC_PI_2).unwrap().to_mat3();
    assert!((rolled * forward).abs_diff_eq(forward, 1e-6));
    assert!((rolled * Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    // Yaw then pitch about the moved x: after a yaw of 90° the right-hand
    // axis is −Z, so pitching lifts the view, now −X, towards +Y.
    let both = yaw_pitch_roll(FRAC_PI_2, FRAC_PI_2, 0.0).unwrap().to_mat3() * forward;
    assert!(both.abs_diff_eq(Vec3::Y, 1e-6));
    assert!(yaw_pitch_roll(f32::NAN, 0.0, 0.0).is_err());
}

#[test]
fn non_finite_angles_and_non_rotations_are_errors() {
    assert!(matches!(
        Euler::new(Order::Xyz, RotationAxes::Extrinsic, [0.0, f32::INFINITY, 0.0]),
        Err(TransformError::NotFinite { .. })
    ));
    let reflection = Mat3::from_diagonal(Vec3::new(-1.0, 1.0, 1.0));
    assert!(matches!(
        Euler::from_matrix(reflection, Order::Zyx, RotationAxes::Extrinsic),
        Err(TransformError::OutOfDomain(_))
    ));
    let scaled = Mat3::from_rotation_y(0.3) * 1.5;
    assert!(matches!(
        Euler::from_matrix(scaled, Order::Zyx, RotationAxes::Extrinsic),
        Err(TransformError::OutOfDomain(_))
    ));
    let mut nan = Mat3::IDENTITY;
    nan.z_axis.z = f32::NAN;
    assert!(matches!(
        Euler::from_matrix(nan, Order::Zxz, RotationAxes::Intrinsic),
        Err(TransformError::NotFinite { .. })
    ));
}

/// The middle angles at which each kind of order locks.
fn lock_angles(order: Order) -> [f32; 2] {
    if order.is_proper() { [0.0, PI] } else { [FRAC_PI_2, -FRAC_PI_2] }
}

#[test]
fn gimbal_lock_is_reported_and_the_angles_rebuild_the_matrix() {
    let outer = [(0.7f32, -0.4f32), (0.0, 0.0), (-2.9, 2.8), (1.0, 1.0), (3.0, -3.0)];
    for order in Order::ALL {
        for axes in AXES {
            for middle in lock_angles(order) {
                for (first, third) in outer {
                    let original = euler(order, axes, [first, middle, third]).to_mat3();
                    let d = Euler::from_matrix(original, order, axes).unwrap();
                    let context = format!("{order} {axes} [{first}, {middle}, {third}]");
                    let lock = d.gimbal_lock.unwrap_or_else(|| panic!("no lock reported for {context}"));
                    let (lost, kept) = match axes {
                        RotationAxes::Intrinsic => (2, 0),
                        RotationAxes::Extrinsic => (0, 2),
                    };
                    assert_eq!(lock.lost_angle, lost, "{context}");
                    assert_eq!(d.euler.angles[lost], 0.0, "{context}");
                    assert_eq!(lock.middle_angle, d.euler.angles[1], "{context}");
                    assert_eq!(lock.sum_or_difference, d.euler.angles[kept], "{context}");
                    assert!(angle_difference(lock.middle_angle, middle).abs() < 1e-5, "{context}");
                    let rebuilt = d.euler.to_mat3();
                    assert!(
                        rebuilt.abs_diff_eq(original, MATRIX_TOLERANCE),
                        "{context}: {rebuilt} vs {original}"
                    );
                    // The combined angle is the sum or the difference the
                    // convention names (of the original kept and lost angles).
                    let (kept_original, lost_original) =
                        if kept == 0 { (first, third) } else { (third, first) };
                    let expected = if lock.convention.contains("sum") {
                        kept_original + lost_original
                    } else {
                        assert!(lock.convention.contains("difference"), "{}", lock.convention);
                        kept_original - lost_original
                    };
                    assert!(
                        angle_difference(lock.sum_or_difference, expected).abs() < 1e-4,
                        "{context}: {} vs {expected} ({})",
                        lock.sum_or_difference,
                        lock.convention
                    );
                }
            }
        }
    }
}

#[test]
fn near_but_outside_the_lock_there_is_no_lock() {
    // 0.01 rad from the lock, |cos| or |sin| of the middle ≈ 0.01 ≫ the tolerance.
    const { assert!(GIMBAL_LOCK_TOLERANCE < 1e-3) };
    for order in Order::ALL {
        for axes in AXES {
            let middle = if order.is_proper() { 0.01 } else { FRAC_PI_2 - 0.01 };
            let original = euler(order, axes, [0.5, middle, -0.25]).to_mat3();
            let d = Euler::from_matrix(original, order, axes).unwrap();
            assert!(d.gimbal_lock.is_none(), "{order} {axes}");
            assert!(d.euler.to_mat3().abs_diff_eq(original, MATRIX_TOLERANCE), "{order} {axes}");
        }
    }
}

#[test]
fn just_inside_the_tolerance_the_lock_is_reported_and_rebuilds_within_its_bound() {
    // Half the tolerance away from the lock: |cos| or |sin| of the middle ≈ 5e-6.
    let offset = GIMBAL_LOCK_TOLERANCE / 2.0;
    for order in Order::ALL {
        for axes in AXES {
            let middle = if order.is_proper() { PI - offset } else { -FRAC_PI_2 + offset };
            let original = euler(order, axes, [1.3, middle, -0.6]).to_mat3();
            let d = Euler::from_matrix(original, order, axes).unwrap();
            assert!(d.gimbal_lock.is_some(), "{order} {axes}");
            let bound = 2.0 * GIMBAL_LOCK_TOLERANCE + MATRIX_TOLERANCE;
            assert!(d.euler.to_mat3().abs_diff_eq(original, bound), "{order} {axes}");
        }
    }
}

#[test]
fn euler_matrices_equal_products_of_elemental_quaternions() {
    let angles = [0.9f32, -0.35, 2.2];
    let elemental = |axis: Axis, angle: f32| match axis {
        Axis::X => Quaternion::from_rotation_x(angle),
        Axis::Y => Quaternion::from_rotation_y(angle),
        Axis::Z => Quaternion::from_rotation_z(angle),
    };
    for order in Order::ALL {
        let axes = order.axes();
        let [q1, q2, q3] = [0, 1, 2].map(|n| elemental(axes[n], angles[n]));
        // Extrinsic: first angle applied first, so q3 q2 q1 (the lecture's concatenation).
        let extrinsic = Quaternion::concatenate(&[q1, q2, q3]).to_mat3();
        assert!(
            euler(order, RotationAxes::Extrinsic, angles).to_mat3().abs_diff_eq(extrinsic, MATRIX_TOLERANCE)
        );
        let intrinsic = (q1 * q2 * q3).to_mat3();
        assert!(
            euler(order, RotationAxes::Intrinsic, angles).to_mat3().abs_diff_eq(intrinsic, MATRIX_TOLERANCE)
        );
    }
}

#[test]
fn identity_is_a_lock_for_proper_orders_only() {
    for order in Order::ALL {
        let d = Euler::from_matrix(Mat3::IDENTITY, order, RotationAxes::Intrinsic).unwrap();
        assert_eq!(d.gimbal_lock.is_some(), order.is_proper(), "{order}");
        assert!(d.euler.angles.iter().all(|a| a.abs() < 1e-7), "{order}: {:?}", d.euler.angles);
    }
}

fn tait_bryan_angles() -> impl Strategy<Value = [f32; 3]> {
    (-PI + 0.01..PI - 0.01, -FRAC_PI_2 + 0.1..FRAC_PI_2 - 0.1, -PI + 0.01..PI - 0.01)
        .prop_map(|(a, b, c)| [a, b, c])
}

fn proper_angles() -> impl Strategy<Value = [f32; 3]> {
    (-PI + 0.01..PI - 0.01, 0.1f32..PI - 0.1, -PI + 0.01..PI - 0.01).prop_map(|(a, b, c)| [a, b, c])
}

fn any_angles() -> impl Strategy<Value = [f32; 3]> {
    (-2.0 * PI..2.0 * PI, -2.0 * PI..2.0 * PI, -2.0 * PI..2.0 * PI).prop_map(|(a, b, c)| [a, b, c])
}

fn order_and_axes() -> impl Strategy<Value = (Order, RotationAxes)> {
    (prop::sample::select(Order::ALL.to_vec()), prop::sample::select(AXES.to_vec()))
}

proptest! {
    #[test]
    fn matches_glam_for_random_angles((order, axes) in order_and_axes(), angles in any_angles()) {
        let ours = euler(order, axes, angles).to_mat3();
        let glams = Mat3::from_euler(glam_rot(order, axes), angles[0], angles[1], angles[2]);
        prop_assert!(ours.abs_diff_eq(glams, MATRIX_TOLERANCE));
    }

    #[test]
    fn is_the_product_of_glam_elementals((order, axes) in order_and_axes(), angles in any_angles()) {
        let turns = order.axes();
        let [r1, r2, r3] = [0, 1, 2].map(|n| glam_elemental(turns[n], angles[n]));
        let expected = match axes {
            RotationAxes::Extrinsic => r3 * r2 * r1,
            RotationAxes::Intrinsic => r1 * r2 * r3,
        };
        prop_assert!(euler(order, axes, angles).to_mat3().abs_diff_eq(expected, MATRIX_TOLERANCE));
    }

    #[test]
    fn euler_matrices_are_rotations((order, axes) in order_and_axes(), angles in any_angles()) {
        let r = euler(order, axes, angles).to_mat3();
        prop_assert!((r.transpose() * r).abs_diff_eq(Mat3::IDENTITY, MATRIX_TOLERANCE));
        prop_assert!(r.inverse().abs_diff_eq(r.transpose(), MATRIX_TOLERANCE));
        prop_assert!((r.determinant() - 1.0).abs() < MATRIX_TOLERANCE);
        // R⁻¹ is the reversed order with negated angles in the same axes.
        let [a, b, c] = angles;
        let inverse = euler(order.reversed(), axes, [-c, -b, -a]).to_mat3();
        prop_assert!(inverse.abs_diff_eq(r.transpose(), MATRIX_TOLERANCE));
    }

    #[test]
    fn intrinsic_abc_is_extrinsic_cba(order in prop::sample::select(Order::ALL.to_vec()), angles in any_angles()) {
        let [a, b, c] = angles;
        let intrinsic = euler(order, RotationAxes::Intrinsic, [a, b, c]).to_mat3();
        let extrinsic = euler(order.reversed(), RotationAxes::Extrinsic, [c, b, a]).to_mat3();
        prop_assert_eq!(intrinsic, extrinsic);
    }

    #[test]
    fn matrix_to_euler_to_matrix((order, axes) in order_and_axes(), angles in any_angles()) {
        let original = euler(order, axes, angles).to_mat3();
        let d = Euler::from_matrix(original, order, axes).unwrap();
        prop_assert_eq!((d.euler.order, d.euler.axes), (order, axes));
        prop_assert!(d.euler.to_mat3().abs_diff_eq(original, MATRIX_TOLERANCE));
        let [first, middle, third] = d.euler.angles;
        prop_assert!(first > -PI && first <= PI && third > -PI && third <= PI);
        if order.is_proper() {
            prop_assert!((0.0..=PI).contains(&middle));
        } else {
            prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&middle));
        }
        // Through Euler::convert, from another order and axes.
        let other = euler(Order::Yzy, RotationAxes::Extrinsic, angles).to_mat3();
        let converted = euler(Order::Yzy, RotationAxes::Extrinsic, angles).convert(order, axes).unwrap();
        prop_assert!(converted.euler.to_mat3().abs_diff_eq(other, MATRIX_TOLERANCE));
    }

    #[test]
    fn canonical_tait_bryan_angles_come_back(
        order in prop::sample::select(Order::ALL[..6].to_vec()),
        axes in prop::sample::select(AXES.to_vec()),
        angles in tait_bryan_angles(),
    ) {
        let d = Euler::from_matrix(euler(order, axes, angles).to_mat3(), order, axes).unwrap();
        prop_assert!(d.gimbal_lock.is_none());
        for n in 0..3 {
            // At least 0.1 rad from the lock the angles are conditioned within
            // a factor 1/sin(0.1) ≈ 10 of the matrix entries' rounding.
            prop_assert!((d.euler.angles[n] - angles[n]).abs() < 1e-5, "{:?} vs {angles:?}", d.euler.angles);
        }
    }

    #[test]
    fn canonical_proper_angles_come_back(
        order in prop::sample::select(Order::ALL[6..].to_vec()),
        axes in prop::sample::select(AXES.to_vec()),
        angles in proper_angles(),
    ) {
        let d = Euler::from_matrix(euler(order, axes, angles).to_mat3(), order, axes).unwrap();
        prop_assert!(d.gimbal_lock.is_none());
        for n in 0..3 {
            // At least 0.1 rad from the lock the angles are conditioned within
            // a factor 1/sin(0.1) ≈ 10 of the matrix entries' rounding.
            prop_assert!((d.euler.angles[n] - angles[n]).abs() < 1e-5, "{:?} vs {angles:?}", d.euler.angles);
        }
    }

    #[test]
    fn lock_at_random_outer_angles((order, axes) in order_and_axes(), first in -PI..PI, third in -PI..PI, which in 0usize..2) {
        let middle = lock_angles(order)[which];
        let original = euler(order, axes, [first, middle, third]).to_mat3();
        let d = Euler::from_matrix(original, order, axes).unwrap();
        prop_assert!(d.gimbal_lock.is_some());
        prop_assert!(d.euler.to_mat3().abs_diff_eq(original, MATRIX_TOLERANCE));
    }
}
