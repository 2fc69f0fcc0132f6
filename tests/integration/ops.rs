//! The op vocabulary: every op parses to the matrix the library builds (and
//! glam agrees), ops compose first-applied-first, and every kind of bad op
//! string gets an error naming the op, the word and what was expected.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_3, PI};

use gimbal::transform::atomic::{self, Plane, Shear};
use gimbal::transform::basis::Basis3;
use gimbal::transform::euler::{Euler, Order, RotationAxes};
use gimbal::transform::op::{OP_NAMES, Op, OpError, ShearAxes, compose, usage};
use gimbal::transform::quaternion::Quaternion;
use gimbal::transform::{Axis, projection, trig};
use glam::{EulerRot, Mat4, Quat, Vec3, Vec4};
use proptest::prelude::*;

/// Asserts that two glam values agree within `eps` in every component.
macro_rules! assert_near {
    ($a:expr, $b:expr, $eps:expr) => {{
        let (a, b, eps) = ($a, $b, $eps);
        assert!(a.abs_diff_eq(b, eps), "{a:?}\n  is not within {eps} of\n{b:?}");
    }};
}

fn matrix(text: &str) -> Mat4 {
    let op: Op = text.parse().unwrap_or_else(|e| panic!("`{text}` should parse: {e}"));
    op.matrix().unwrap_or_else(|e| panic!("`{text}` should have a matrix: {e}"))
}

fn error(text: &str) -> OpError {
    match text.parse::<Op>() {
        Ok(op) => panic!("`{text}` should not parse, got {op:?}"),
        Err(e) => e,
    }
}

/// Asserts that `text` fails with a message containing every one of `parts`,
/// and that the message quotes the op.
fn assert_error(text: &str, parts: &[&str]) {
    let e = error(text);
    assert_eq!(e.op, text);
    let message = e.to_string();
    assert!(message.starts_with(&format!("in `{text}`: ")), "{message}");
    for part in parts {
        assert!(message.contains(part), "`{text}`: expected {part:?} in {message:?}");
    }
}

/// One valid example per op keyword. A new keyword in `OP_NAMES` without an
/// example here fails `every_op_name_has_a_working_example`.
fn example(name: &str) -> Option<&'static str> {
    Some(match name {
        "translate" => "translate 1 -2 3",
        "scale" => "scale 2 3 4",
        "shear" => "shear xz 0.5",
        "reflect" => "reflect yz",
        "rotate-x" => "rotate-x 30deg",
        "rotate-y" => "rotate-y 0.5rad",
        "rotate-z" => "rotate-z -45deg",
        "rotate-2d" => "rotate-2d 30deg about 1 -2",
        "euler" => "euler zyx 10deg 20deg 30deg intrinsic",
        "axis" => "axis 1 1 0 60deg through 1 2 3",
        "quat" => "quat 0 0 0.6 0.8",
        "matrix" => "matrix 1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1",
        "perspective" => "perspective 60deg 1.5 0.1 100",
        "ortho" => "ortho -2 2 -1 1 0.1 10",
        "basis" => "basis 0 1 0 -1 0 0 0 0 1 5 6 7",
        _ => return None,
    })
}

// ---- the vocabulary is complete ----

#[test]
fn every_op_name_has_a_working_example() {
    for name in OP_NAMES {
        let text = example(name).unwrap_or_else(|| panic!("no example for `{name}`"));
        let op: Op = text.parse().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(op.name(), *name, "`{text}`");
        assert!(op.matrix().unwrap().is_finite());
        let line = usage(name).unwrap_or_else(|| panic!("no usage for `{name}`"));
        assert!(line.starts_with(name), "{line}");
    }
}

#[test]
fn op_names_are_exactly_issue_2s_vocabulary() {
    let expected = [
        "translate",
        "scale",
        "shear",
        "reflect",
        "rotate-x",
        "rotate-y",
        "rotate-z",
        "rotate-2d", // issue 5: the lecture's 2D rotation, about the origin or a point
        "euler",
        "axis",
        "quat",
        "matrix",
        "perspective",
        "ortho",
        "basis",
    ];
    assert_eq!(OP_NAMES, expected);
    assert_eq!(usage("rotate"), None);
}

// ---- each op's matrix ----

#[test]
fn translate_and_scale() {
    assert_eq!(matrix("translate 1 -2 3"), Mat4::from_translation(Vec3::new(1.0, -2.0, 3.0)));
    assert_eq!(matrix("scale 2"), Mat4::from_scale(Vec3::splat(2.0)));
    assert_eq!(matrix("scale 2 3 -1"), Mat4::from_scale(Vec3::new(2.0, 3.0, -1.0)));
    // Whitespace of any kind separates words.
    assert_eq!(matrix("  translate\t1  2\n3 "), Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)));
    assert_eq!(matrix("translate 1e1 -0.5 .25"), Mat4::from_translation(Vec3::new(10.0, -0.5, 0.25)));
}

#[test]
fn each_shear_pair_sets_its_lecture_factor() {
    let zero = Shear::default();
    let cases = [
        ("xy", Shear { xy: 2.0, ..zero }),
        ("xz", Shear { xz: 2.0, ..zero }),
        ("yx", Shear { yx: 2.0, ..zero }),
        ("yz", Shear { yz: 2.0, ..zero }),
        ("zx", Shear { zx: 2.0, ..zero }),
        ("zy", Shear { zy: 2.0, ..zero }),
    ];
    for (pair, shear) in cases {
        assert_eq!(matrix(&format!("shear {pair} 2")), atomic::shearing(shear), "{pair}");
    }
    // `shear xy S`: x' = x + S·y.
    assert_eq!(matrix("shear xy 2").transform_point3(Vec3::new(1.0, 3.0, 0.0)), Vec3::new(7.0, 3.0, 0.0));
}

#[test]
fn reflect_each_plane() {
    assert_eq!(matrix("reflect xy"), atomic::reflection(Plane::Xy));
    assert_eq!(matrix("reflect xz"), atomic::reflection(Plane::Xz));
    assert_eq!(matrix("reflect yz"), Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)));
}

#[test]
fn rotations_take_degrees_or_radians() {
    assert_near!(matrix("rotate-x 90deg"), Mat4::from_rotation_x(FRAC_PI_2), 1e-6);
    assert_near!(matrix("rotate-y 0.5rad"), Mat4::from_rotation_y(0.5), 1e-6);
    assert_near!(matrix("rotate-z -30deg"), Mat4::from_rotation_z(-PI / 6.0), 1e-6);
    assert_eq!(matrix("rotate-z 0.5rad"), atomic::rotation_z(0.5));
    assert_eq!(matrix("rotate-z 45deg"), atomic::rotation_z(trig::radians(45.0)));
}

#[test]
fn a_unit_may_be_its_own_word() {
    assert_eq!(matrix("rotate-x 30 deg"), matrix("rotate-x 30deg"));
    assert_eq!(matrix("rotate-y 2 rad"), matrix("rotate-y 2rad"));
    assert_eq!(
        matrix("euler xyz 10 deg 20 deg 30 deg intrinsic"),
        matrix("euler xyz 10deg 20deg 30deg intrinsic")
    );
    assert_eq!(matrix("axis 0 0 1 90 deg through 1 0 0"), matrix("axis 0 0 1 90deg through 1 0 0"));
}

#[test]
fn euler_frames_follow_issue_2() {
    let (a, b, c) = (0.3f32, -0.7f32, 1.1f32);
    let extrinsic = matrix("euler zyx 0.3rad -0.7rad 1.1rad");
    // Extrinsic is the default: Rx(c)·Ry(b)·Rz(a).
    let fixed_axes = atomic::rotation_x(c) * atomic::rotation_y(b) * atomic::rotation_z(a);
    assert_near!(extrinsic, fixed_axes, 1e-6);
    assert_eq!(extrinsic, matrix("euler zyx 0.3rad -0.7rad 1.1rad extrinsic"));
    // Intrinsic (yaw-pitch-roll): Rz(a)·Ry(b)·Rx(c); glam's intrinsic ZYX agrees.
    let intrinsic = matrix("euler zyx 0.3rad -0.7rad 1.1rad intrinsic");
    assert_near!(intrinsic, atomic::rotation_z(a) * atomic::rotation_y(b) * atomic::rotation_x(c), 1e-6);
    assert_near!(intrinsic, Mat4::from_euler(EulerRot::ZYX, a, b, c), 1e-5);
    // A proper order.
    let proper = matrix("euler zxz 0.3rad -0.7rad 1.1rad");
    assert_near!(proper, atomic::rotation_z(c) * atomic::rotation_x(b) * atomic::rotation_z(a), 1e-6);
}

#[test]
fn axis_rotates_about_a_line() {
    assert_near!(matrix("axis 0 0 2 90deg"), atomic::rotation_z(FRAC_PI_2), 1e-6);
    let axis = Vec3::new(1.0, 2.0, -2.0);
    assert_near!(
        matrix("axis 1 2 -2 40deg"),
        Mat4::from_axis_angle(axis.normalize(), trig::radians(40.0)),
        1e-6
    );
    // A half turn about the vertical line through (1, 0, 0) sends the origin to (2, 0, 0).
    let m = matrix("axis 0 1 0 180deg through 1 0 0");
    assert_near!(m.transform_point3(Vec3::ZERO), Vec3::new(2.0, 0.0, 0.0), 1e-6);
    assert_near!(m.transform_point3(Vec3::new(1.0, 5.0, 0.0)), Vec3::new(1.0, 5.0, 0.0), 1e-6);
}

#[test]
fn quat_is_scalar_last_and_matches_glam() {
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let m = matrix(&format!("quat 0 0 {h} {h}"));
    assert_near!(m, atomic::rotation_z(FRAC_PI_2), 1e-6);
    let q = Quat::from_xyzw(0.48, 0.6, 0.0, 0.64);
    assert_near!(matrix("quat 0.48 0.6 0 0.64"), Mat4::from_quat(q), 1e-6);
    assert_eq!(matrix("quat 0 0 0 1"), Mat4::IDENTITY);
    // Within the tolerance of 1e-4 on |q| is accepted.
    assert!("quat 0 0 0 1.00005".parse::<Op>().is_ok());
}

#[test]
fn matrix_reads_sixteen_numbers_row_by_row() {
    let m = matrix("matrix 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16");
    assert_eq!(m.row(0), Vec4::new(1.0, 2.0, 3.0, 4.0));
    assert_eq!(m.row(3), Vec4::new(13.0, 14.0, 15.0, 16.0));
    assert_eq!(
        matrix("matrix 1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1"),
        Mat4::from_translation(Vec3::new(5.0, 6.0, 7.0))
    );
}

#[test]
fn projections() {
    assert_eq!(
        matrix("perspective 60deg 1.5 0.1 100"),
        projection::perspective(FRAC_PI_3, 1.5, 0.1, 100.0).unwrap()
    );
    assert_eq!(
        matrix("ortho -2 2 -1 1 0.1 10"),
        projection::orthographic(-2.0, 2.0, -1.0, 1.0, 0.1, 10.0).unwrap()
    );
}

#[test]
fn basis_is_child_to_parent_with_optional_origin() {
    let basis = Basis3 { u: Vec3::Y, v: -Vec3::X, w: Vec3::Z, origin: Vec3::new(5.0, 6.0, 7.0) };
    assert_eq!(matrix("basis 0 1 0 -1 0 0 0 0 1 5 6 7"), basis.child_to_parent());
    assert_eq!(matrix("basis 0 1 0 -1 0 0 0 0 1"), Basis3 { origin: Vec3::ZERO, ..basis }.child_to_parent());
    // General (non-orthonormal) bases are allowed.
    assert_eq!(matrix("basis 2 0 0 0 3 0 0 0 4").transform_point3(Vec3::ONE), Vec3::new(2.0, 3.0, 4.0));
}

// ---- composition ----

#[test]
fn ops_compose_first_applied_first() {
    let ops: Vec<Op> = ["rotate-z 90deg", "translate 1 0 0"].iter().map(|t| t.parse().unwrap()).collect();
    let m = compose(&ops).unwrap();
    assert_eq!(m, ops[1].matrix().unwrap() * ops[0].matrix().unwrap());
    assert_near!(m.transform_point3(Vec3::X), Vec3::new(1.0, 1.0, 0.0), 1e-6);
    // The other order: translate first, then rotate.
    let reversed: Vec<Op> = ops.into_iter().rev().collect();
    assert_near!(compose(&reversed).unwrap().transform_point3(Vec3::X), Vec3::new(0.0, 2.0, 0.0), 1e-6);
    assert_eq!(compose(&[]).unwrap(), Mat4::IDENTITY);
}

#[test]
fn compose_reports_overflow_and_bad_ops_built_in_code() {
    let huge: Op = "scale 1e30".parse().unwrap();
    assert!(compose(&[huge.clone(), huge]).is_err());
    assert!(Op::Quat(gimbal::transform::quaternion::Quaternion::new(0.0, 0.0, 0.0, 2.0)).matrix().is_err());
    assert!(Op::Matrix(Mat4::NAN).matrix().is_err());
}

// ---- errors ----

#[test]
fn unknown_ops_suggest_the_nearest_name() {
    assert_error("rotat-x 30deg", &["unknown op `rotat-x`", "did you mean `rotate-x`?", "translate, scale"]);
    assert_error("translat 1 2 3", &["did you mean `translate`?"]);
    assert_error("persp 1 2 3 4", &["unknown op `persp`"]);
    assert_error("", &["empty"]);
    assert_error("   ", &["empty"]);
}

#[test]
fn wrong_arity_says_what_the_op_takes() {
    assert_error("translate 1 2", &["`translate` takes 3 values", "translate X Y Z", "got 2"]);
    assert_error("scale 1 2", &["takes 1 or 3 values", "got 2"]);
    assert_error("shear xy", &["takes 2 values"]);
    assert_error("reflect", &["takes 1 value ", "got 0"]);
    assert_error("rotate-x", &["takes 1 value"]);
    assert_error("rotate-x 1deg 2deg", &["takes 1 value", "got 2"]);
    assert_error("euler xyz 1deg 2deg", &["takes 4 or 5 values"]);
    assert_error("axis 0 0 1 30deg through", &["takes 4 or 8 values", "got 5"]);
    assert_error("quat 0 0 1", &["takes 4 values"]);
    assert_error("matrix 1 2 3", &["takes 16 values", "got 3"]);
    assert_error("perspective 60deg 1 0.1", &["takes 4 values"]);
    assert_error("ortho 1 2 3 4 5", &["takes 6 values"]);
    assert_error("basis 1 0 0 0 1 0 0 0 1 1", &["takes 9 or 12 values", "got 10"]);
}

#[test]
fn bad_numbers_name_the_word_and_the_coordinate() {
    assert_error("translate 1 x 3", &["`x` is not a number", "expected Y", "translate X Y Z"]);
    assert_error("translate 1 2 nan", &["`nan` is not a finite number", "expected Z"]);
    assert_error("scale inf", &["`inf` is not a finite number"]);
    assert_error("scale 1e39", &["`1e39` is out of range for f32"]);
    assert_error("matrix 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 one", &["`one` is not a number", "M33"]);
}

#[test]
fn angles_need_a_unit() {
    assert_error("rotate-x 30", &["`30` has no unit", "`30deg` or `30rad`"]);
    assert_error("rotate-y 30grad", &["`30grad` is not an angle", "`30deg` or `0.5rad`"]);
    assert_error("rotate-z deg", &["`deg` is not an angle"]);
    assert_error("rotate-z nandeg", &["not finite"]);
    assert_error("euler xyz 1deg 2 3deg", &["`2` has no unit"]);
    assert_error("perspective 60 1 0.1 10", &["`60` has no unit"]);
    assert_error("axis 0 0 1 90", &["`90` has no unit"]);
}

#[test]
fn bad_keywords_suggest_the_nearest_choice() {
    assert_error("reflect xw", &["`xw` is not a coordinate plane", "did you mean `xy`?", "xy, xz, yz"]);
    assert_error("shear xx 2", &["`xx` is not a shear pair", "xy, xz, yx, yz, zx, zy"]);
    assert_error("euler xyy 1deg 2deg 3deg", &["`xyy` is not an Euler order", "did you mean", "zxz"]);
    assert_error(
        "euler xyz 1deg 2deg 3deg fixed",
        &["`fixed` is not an Euler axes choice", "extrinsic, intrinsic"],
    );
    assert_error("axis 0 0 1 30deg thru 1 2 3", &["`thru`", "did you mean `through`?"]);
}

#[test]
fn non_unit_and_zero_quaternions_say_their_norm() {
    assert_error("quat 0 0 0 2", &["norm 2", "unit quaternion", "0.0001"]);
    assert_error("quat 1 1 1 1", &["norm 2"]);
    assert_error("quat 0 0 0 0", &["norm 0"]);
    assert_error("quat 0 0 0 1.001", &["norm 1.001"]);
}

#[test]
fn domain_errors_are_reported_at_parse_time() {
    assert_error("axis 0 0 0 30deg", &["zero length"]);
    assert_error("perspective 200deg 1 0.1 10", &["fovy"]);
    assert_error("perspective 60deg 1 10 1", &["near must be < far"]);
    assert_error("perspective 60deg 0 1 10", &["aspect"]);
    assert_error("ortho 1 1 0 1 0 1", &["zero width"]);
    assert_error("basis 1 0 0 0 1 0 1 1 0", &["singular"]);
}

// ---- properties ----

fn coordinate() -> impl Strategy<Value = f32> {
    -1.0e6f32..1.0e6
}

proptest! {
    #[test]
    fn printed_numbers_read_back_exactly(x in coordinate(), y in coordinate(), z in coordinate()) {
        // f32's Display is the shortest text that reads back to the same value.
        let op: Op = format!("translate {x} {y} {z}").parse().unwrap();
        prop_assert_eq!(op, Op::Translate(Vec3::new(x, y, z)));
    }

    #[test]
    fn radian_angles_give_the_atomic_rotation_exactly(a in -10.0f32..10.0) {
        prop_assert_eq!(matrix(&format!("rotate-y {a}rad")), atomic::rotation_y(a));
        prop_assert_eq!(matrix(&format!("axis 0 0 1 {a}rad")).is_finite(), true);
    }

    #[test]
    fn arbitrary_text_never_panics_and_never_yields_a_nan_matrix(text in "\\PC{0,60}") {
        if let Ok(op) = text.parse::<Op>() {
            prop_assert!(op.matrix().unwrap().is_finite());
        }
    }

    #[test]
    fn vocabulary_soup_never_panics_and_never_yields_a_nan_matrix(
        name in prop::sample::select(OP_NAMES),
        words in prop::collection::vec(
            prop::sample::select(vec![
                "0", "1", "-2.5", "1e30", "1e-30", "nan", "inf", "30deg", "1rad", "deg", "90", "xy", "zy",
                "zyx", "zxz", "through", "intrinsic", "abc", "-0",
            ]),
            0..17,
        ),
    ) {
        let text = format!("{name} {}", words.join(" "));
        match text.parse::<Op>() {
            Ok(op) => prop_assert!(op.matrix().unwrap().is_finite(), "{}", text),
            Err(e) => prop_assert!(e.to_string().starts_with(&format!("in `{text}`: ")), "{}", e),
        }
    }
}

// ---- printing ----

#[test]
fn every_example_prints_to_a_string_that_parses_back_equal() {
    for name in OP_NAMES {
        let op: Op = example(name).unwrap().parse().unwrap();
        let printed = op.to_string();
        assert!(printed.starts_with(name), "{printed}");
        assert_eq!(printed.parse::<Op>().unwrap(), op, "{printed}");
    }
    assert_eq!("scale 2".parse::<Op>().unwrap().to_string(), "scale 2");
    assert_eq!("translate 1 -2 0.5".parse::<Op>().unwrap().to_string(), "translate 1 -2 0.5");
    assert_eq!("axis 0 0 1 1rad".parse::<Op>().unwrap().to_string(), "axis 0 0 1 1rad");
}

fn printable_op() -> impl Strategy<Value = Op> {
    let v = || prop::array::uniform3(-1.0e4f32..1.0e4).prop_map(Vec3::from_array);
    let angle = || -10.0f32..10.0;
    prop_oneof![
        v().prop_map(Op::Translate),
        v().prop_map(Op::Scale),
        (0usize..6, -5.0f32..5.0).prop_map(|(i, factor)| Op::Shear { axes: ShearAxes::ALL[i].1, factor }),
        (0usize..3, angle())
            .prop_map(|(i, angle)| Op::Rotate { axis: [Axis::X, Axis::Y, Axis::Z][i], angle }),
        (0usize..12, prop::bool::ANY, prop::array::uniform3(angle())).prop_map(|(i, intrinsic, angles)| {
            let axes = if intrinsic { RotationAxes::Intrinsic } else { RotationAxes::Extrinsic };
            Op::Euler(Euler::new(Order::ALL[i], axes, angles).unwrap())
        }),
        (v(), angle(), v())
            .prop_filter("nonzero axis", |(a, _, _)| a.length() > 1e-3)
            .prop_map(|(axis, angle, through)| Op::AxisAngle { axis, angle, through }),
        prop::array::uniform4(-1.0f32..1.0)
            .prop_filter("nonzero", |q| q.iter().any(|c| c.abs() > 0.1))
            .prop_map(|[x, y, z, w]| {
                let n = (x * x + y * y + z * z + w * w).sqrt();
                Op::Quat(Quaternion::new(x / n, y / n, z / n, w / n))
            }),
        prop::array::uniform16(-1.0e4f32..1.0e4).prop_map(|m| Op::Matrix(Mat4::from_cols_array(&m))),
    ]
}

proptest! {
    #[test]
    fn printing_then_parsing_is_the_identity(op in printable_op()) {
        let printed = op.to_string();
        prop_assert_eq!(printed.parse::<Op>().unwrap(), op, "{}", printed);
    }
}
