//! `gimbal matrix` run as a real process: its output for several ops,
//! `--apply` in both spellings, `--latex`, and each kind of error.

use std::process::{Command, Output};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).output().expect("the gimbal binary runs")
}

/// Runs `gimbal matrix ARGS`, expects success, returns stdout.
fn matrix_ok(args: &[&str]) -> String {
    let output = gimbal(&[&["matrix"], args].concat());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "gimbal matrix {args:?} failed: {stderr}");
    assert!(stderr.is_empty(), "unexpected stderr: {stderr}");
    String::from_utf8(output.stdout).expect("utf-8 output")
}

/// Runs `gimbal matrix ARGS`, expects exit code 1 and no stdout, returns stderr.
fn matrix_err(args: &[&str]) -> String {
    let output = gimbal(&[&["matrix"], args].concat());
    assert_eq!(output.status.code(), Some(1), "gimbal matrix {args:?} should fail with exit code 1");
    assert!(output.stdout.is_empty(), "no matrix on failure");
    let stderr = String::from_utf8(output.stderr).expect("utf-8 output");
    assert!(stderr.starts_with("error: "), "{stderr}");
    stderr
}

/// The numbers of the output, line by line.
fn numbers(stdout: &str) -> Vec<Vec<f32>> {
    stdout
        .lines()
        .map(|line| line.split_whitespace().map(|word| word.parse().expect("a number")).collect())
        .collect()
}

#[test]
fn translation_prints_four_rows_with_columns_aligned() {
    let out = matrix_ok(&["translate 1 -2 3.5"]);
    // Each column is right-aligned to its own widest entry; two spaces apart.
    let expected = "\
1.0000  0.0000  0.0000   1.0000
0.0000  1.0000  0.0000  -2.0000
0.0000  0.0000  1.0000   3.5000
0.0000  0.0000  0.0000   1.0000
";
    assert_eq!(out, expected);
}

#[test]
fn the_applied_point_aligns_with_the_first_three_columns() {
    let out = matrix_ok(&["--apply", "1,2,3", "translate 1000 -1000 0"]);
    let expected = concat!(
        "   1.0000     0.0000  0.0000   1000.0000\n",
        "   0.0000     1.0000  0.0000  -1000.0000\n",
        "   0.0000     0.0000  1.0000      0.0000\n",
        "   0.0000     0.0000  0.0000      1.0000\n",
        "1001.0000  -998.0000  3.0000\n",
    );
    assert_eq!(out, expected);
}

#[test]
fn ops_compose_in_the_order_given() {
    // Rotate (1, 0, 0) to (0, 1, 0), then move it to (1, 1, 0).
    let out = matrix_ok(&["--apply", "1,0,0", "rotate-z 90deg", "translate 1 0 0"]);
    assert_eq!(
        numbers(&out),
        vec![
            vec![0.0, -1.0, 0.0, 1.0],
            vec![1.0, 0.0, 0.0, 0.0],
            vec![0.0, 0.0, 1.0, 0.0],
            vec![0.0, 0.0, 0.0, 1.0],
            vec![1.0, 1.0, 0.0],
        ]
    );
    // -0 never appears (cos 90° and sin 180° round to tiny negatives).
    assert!(!out.contains("-0.0000"), "{out}");
}

#[test]
fn apply_accepts_negative_values_in_both_spellings() {
    let separate = matrix_ok(&["--apply", "-1,-1,0", "scale 2", "translate 0 0 -1"]);
    let joined = matrix_ok(&["--apply=-1,-1,0", "scale 2", "translate 0 0 -1"]);
    assert_eq!(separate, joined);
    assert_eq!(numbers(&separate)[4], vec![-2.0, -2.0, -1.0]);
}

#[test]
fn apply_performs_the_homogeneous_divide() {
    // O = 2 in the corner halves the point (erratum 5).
    let out = matrix_ok(&["--apply", "2,4,6", "matrix 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 2"]);
    assert_eq!(numbers(&out)[4], vec![1.0, 2.0, 3.0]);
}

#[test]
fn perspective_and_euler_and_quat_print_their_matrices() {
    let out = matrix_ok(&["perspective 90deg 2 1 3"]);
    let rows = numbers(&out);
    assert_eq!(rows[0], vec![0.5, 0.0, 0.0, 0.0]);
    assert_eq!(rows[1], vec![0.0, 1.0, 0.0, 0.0]);
    assert_eq!(rows[2], vec![0.0, 0.0, -1.5, -1.5]);
    assert_eq!(rows[3], vec![0.0, 0.0, -1.0, 0.0]);
    let euler = matrix_ok(&["euler zyx 90deg 0deg 0deg"]);
    let quat = matrix_ok(&["quat 0 0 0.70710678 0.70710678"]);
    assert_eq!(euler, quat);
    assert_eq!(numbers(&euler)[0], vec![0.0, -1.0, 0.0, 0.0]);
}

#[test]
fn latex_prints_a_bmatrix() {
    let out = matrix_ok(&["--latex", "scale 2 0.5 1", "translate 1 0 -3"]);
    assert_eq!(
        out,
        "\\begin{bmatrix}\n  2 & 0 & 0 & 1 \\\\\n  0 & 0.5 & 0 & 0 \\\\\n  0 & 0 & 1 & -3 \\\\\n  0 & 0 & 0 & 1\n\\end{bmatrix}\n"
    );
    let applied = matrix_ok(&["--latex", "--apply", "1,1,1", "translate 1 0 -3"]);
    assert!(applied.ends_with("\\begin{bmatrix} 2 \\\\ 1 \\\\ -2 \\end{bmatrix}\n"), "{applied}");
}

#[test]
fn unknown_op_suggests_the_nearest() {
    let stderr = matrix_err(&["rotate-x 10deg", "rotat-z 30deg"]);
    assert!(stderr.contains("op 2 of 2"), "{stderr}");
    assert!(stderr.contains("`rotat-z 30deg`"), "{stderr}");
    assert!(stderr.contains("did you mean `rotate-z`?"), "{stderr}");
}

#[test]
fn wrong_arity_bad_number_and_missing_unit() {
    let arity = matrix_err(&["translate 1 2"]);
    assert!(arity.contains("`translate` takes 3 values") && arity.contains("got 2"), "{arity}");
    let number = matrix_err(&["translate 1 two 3"]);
    assert!(number.contains("`two` is not a number") && number.contains("expected Y"), "{number}");
    let nan = matrix_err(&["scale nan"]);
    assert!(nan.contains("`nan` is not a finite number"), "{nan}");
    let unit = matrix_err(&["rotate-x 30"]);
    assert!(unit.contains("`30` has no unit") && unit.contains("`30deg` or `30rad`"), "{unit}");
}

#[test]
fn non_unit_quaternion_states_its_norm() {
    let stderr = matrix_err(&["quat 0 0 0 2"]);
    assert!(stderr.contains("`quat 0 0 0 2`") && stderr.contains("norm 2"), "{stderr}");
}

#[test]
fn a_point_sent_to_infinity_is_an_error() {
    let stderr = matrix_err(&["--apply", "1,1,0", "perspective 90deg 1 1 10"]);
    assert!(stderr.contains("applying the matrix to (1, 1, 0)") && stderr.contains("infinity"), "{stderr}");
}

#[test]
fn bad_apply_and_missing_ops_are_usage_errors() {
    let output = gimbal(&["matrix", "--apply", "1,2", "scale 2"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("three numbers"));
    let output = gimbal(&["matrix", "--apply=1,inf,2", "scale 2"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("finite"));
    let output = gimbal(&["matrix"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("<OP>"));
}

#[test]
fn an_overflowing_product_is_an_error() {
    let stderr = matrix_err(&["scale 1e30", "scale 1e30"]);
    assert!(stderr.contains("composing the ops") && stderr.contains("overflows"), "{stderr}");
}

#[test]
fn help_lists_every_op() {
    let output = gimbal(&["matrix", "--help"]);
    assert!(output.status.success());
    let help = String::from_utf8(output.stdout).expect("utf-8 help");
    for name in gimbal::transform::op::OP_NAMES {
        assert!(help.contains(name), "`{name}` missing from help:\n{help}");
    }
}
