//! `gimbal matrix [--latex] [--apply X,Y,Z] OP...`: compose transform ops
//! and print the 4×4 matrix row by row, as the lecture writes matrices.
//!
//! Plain output: four lines of four numbers with four decimals, each column
//! right-aligned to its widest entry, `-0.0000` printed as `0.0000`; with
//! `--apply`, a fifth line with the transformed point (after the homogeneous
//! divide). `--latex` prints the same numbers without trailing zeros in a
//! `bmatrix`, and the point as a column `bmatrix`. Errors name the op (by
//! position and text) and the offending word; the exit code is then 1.

use std::fmt::Write as _;
use std::process::ExitCode;

use anyhow::Context as _;
use gimbal::transform::general::transform_point;
use gimbal::transform::op::{Op, compose};
use glam::{Mat4, Vec3};

/// Arguments of `gimbal matrix`.
#[derive(Debug, clap::Args)]
#[command(after_help = "\
Ops (one quoted argument each; angles carry a unit, 30deg or 0.5rad):
  translate X Y Z                scale S | scale X Y Z
  shear xy|xz|yx|yz|zx|zy S      reflect xy|xz|yz
  rotate-x|rotate-y|rotate-z A   euler ORDER A1 A2 A3 [extrinsic|intrinsic]
  axis X Y Z A [through PX PY PZ]  rotate-2d A [about PX PY]
  quat X Y Z W                   matrix M00 M01 ... M33 (row by row)
  perspective FOVY ASPECT NEAR FAR
  ortho LEFT RIGHT BOTTOM TOP NEAR FAR
  basis UX UY UZ VX VY VZ WX WY WZ [EX EY EZ]

Example: gimbal matrix --apply 1,0,0 \"rotate-z 90deg\" \"translate 1 0 0\"")]
pub struct MatrixArgs {
    /// Print a LaTeX `bmatrix` instead of plain rows.
    #[arg(long)]
    pub latex: bool,

    /// Also print the point X,Y,Z transformed by the matrix (after the
    /// homogeneous divide); negative values work: `--apply -1,-1,0`.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = parse_point)]
    pub apply: Option<Vec3>,

    /// Ops, applied in the order given (the first is applied first), each
    /// one argument such as "rotate-x 30deg".
    #[arg(required = true, value_name = "OP")]
    pub ops: Vec<String>,
}

/// Parses `X,Y,Z` into a point: three finite numbers.
fn parse_point(text: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("expected three numbers X,Y,Z separated by commas, got `{text}`"));
    }
    let mut coordinates = [0.0f32; 3];
    for (coordinate, part) in coordinates.iter_mut().zip(&parts) {
        let value: f32 = part.parse().map_err(|_| format!("`{part}` is not a number (in `{text}`)"))?;
        if !value.is_finite() {
            return Err(format!("`{part}` is not a finite number (in `{text}`)"));
        }
        *coordinate = value;
    }
    Ok(Vec3::from_array(coordinates))
}

/// Runs `gimbal matrix`.
pub fn run(args: MatrixArgs) -> anyhow::Result<ExitCode> {
    let ops = args
        .ops
        .iter()
        .enumerate()
        .map(|(index, text)| {
            text.parse::<Op>().with_context(|| format!("op {} of {}", index + 1, args.ops.len()))
        })
        .collect::<anyhow::Result<Vec<Op>>>()?;
    let matrix = compose(&ops).context("composing the ops")?;
    let point = match args.apply {
        Some(p) => Some(
            transform_point(&matrix, p)
                .with_context(|| format!("applying the matrix to ({}, {}, {})", p.x, p.y, p.z))?,
        ),
        None => None,
    };
    let text = if args.latex { latex(&matrix, point) } else { plain(&matrix, point) };
    print!("{text}");
    Ok(ExitCode::SUCCESS)
}

/// `x` with four decimals, `-0.0000` printed as `0.0000`.
fn fixed(x: f32) -> String {
    let text = format!("{x:.4}");
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// `x` with up to four decimals and no trailing zeros: `0.5`, `-0.866`, `1`.
fn compact(x: f32) -> String {
    let text = fixed(x);
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The matrix row by row, each column right-aligned to its widest entry,
/// then the applied point on one more line, aligned with the first three
/// columns.
fn plain(matrix: &Mat4, point: Option<Vec3>) -> String {
    let mut lines: Vec<Vec<String>> = (0..4).map(|r| matrix.row(r).to_array().map(fixed).to_vec()).collect();
    if let Some(p) = point {
        lines.push(p.to_array().map(fixed).to_vec());
    }
    let mut widths = [0usize; 4];
    for line in &lines {
        for (width, cell) in widths.iter_mut().zip(line) {
            *width = (*width).max(cell.len());
        }
    }
    let mut out = String::new();
    for line in &lines {
        let cells: Vec<String> =
            line.iter().zip(widths).map(|(cell, width)| format!("{cell:>width$}")).collect();
        let _ = writeln!(out, "{}", cells.join("  "));
    }
    out
}

/// A LaTeX `bmatrix`, and the applied point as a column `bmatrix`.
fn latex(matrix: &Mat4, point: Option<Vec3>) -> String {
    let mut out = String::from("\\begin{bmatrix}\n");
    for r in 0..4 {
        let cells = matrix.row(r).to_array().map(compact);
        let end = if r < 3 { " \\\\" } else { "" };
        let _ = writeln!(out, "  {}{end}", cells.join(" & "));
    }
    out.push_str("\\end{bmatrix}\n");
    if let Some(p) = point {
        let cells = p.to_array().map(compact);
        let _ = writeln!(out, "\\begin{{bmatrix}} {} \\end{{bmatrix}}", cells.join(" \\\\ "));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zero_prints_as_zero() {
        assert_eq!(fixed(-0.0), "0.0000");
        assert_eq!(fixed(-0.00001), "0.0000");
        assert_eq!(fixed(-0.5), "-0.5000");
        assert_eq!(compact(-0.0), "0");
        assert_eq!(compact(0.5), "0.5");
        assert_eq!(compact(-12.0), "-12");
    }

    #[test]
    fn point_parser_rejects_bad_points() {
        assert_eq!(parse_point("-1,-1,0"), Ok(Vec3::new(-1.0, -1.0, 0.0)));
        assert!(parse_point("1,2").unwrap_err().contains("three numbers"));
        assert!(parse_point("1,x,2").unwrap_err().contains("`x` is not a number"));
        assert!(parse_point("1,nan,2").unwrap_err().contains("finite"));
    }
}
