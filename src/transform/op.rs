//! The transform vocabulary shared by `gimbal matrix` and scene files.
//!
//! An op is one string of words separated by whitespace, the op's name
//! first:
//!
//! | op | meaning |
//! |---|---|
//! | `translate X Y Z` | [`atomic::translation`] |
//! | `scale S`, `scale X Y Z` | [`atomic::scaling`] (uniform or per axis) |
//! | `shear xy\|xz\|yx\|yz\|zx\|zy S` | [`atomic::shearing`]; `shear xy S` is x' = x + S·y |
//! | `reflect xy\|xz\|yz` | [`atomic::reflection`] through the plane |
//! | `rotate-x A`, `rotate-y A`, `rotate-z A` | [`atomic::rotation_about`] |
//! | `euler ORDER A1 A2 A3 [extrinsic\|intrinsic]` | [`Euler`]; A1 about ORDER's first letter; extrinsic by default |
//! | `rotate-2d A [about PX PY]` | [`planar::rotation`] / [`planar::rotation_about_point`] in the xy plane ([`planar::embed_in_xy`]); z untouched |
//! | `axis X Y Z A [through PX PY PZ]` | [`axis_angle::rotation_about_line`] |
//! | `quat X Y Z W` | [`Quaternion`], scalar last; must be unit within [`QUAT_UNIT_TOLERANCE`] |
//! | `matrix M00 M01 … M33` | sixteen numbers, row by row |
//! | `perspective FOVY ASPECT NEAR FAR` | [`projection::perspective`] |
//! | `ortho L R B T N F` | [`projection::orthographic`] |
//! | `basis UX UY UZ VX VY VZ WX WY WZ [EX EY EZ]` | [`Basis3::child_to_parent`] |
//!
//! **Numbers** are decimal (`1`, `-0.5`, `2e-3`); `nan` and `inf` are
//! rejected. **Angles** carry a unit, `30deg` or `0.5rad`; the unit may also
//! stand as its own word (`30 deg`), which reads the same. A bare number
//! where an angle belongs is an error asking for the unit.
//!
//! Ops compose in the order listed, the first applied first: `[A, B, C]`
//! gives `M = C · B · A` ([`compose`]).
//!
//! ```
//! use gimbal::transform::op::{compose, Op};
//! use glam::Vec3;
//!
//! let ops: Vec<Op> = ["rotate-z 90deg", "translate 1 0 0"]
//!     .iter()
//!     .map(|text| text.parse())
//!     .collect::<Result<_, _>>()?;
//! let m = compose(&ops)?;
//! // (1, 0, 0) turns to (0, 1, 0), then moves to (1, 1, 0).
//! assert!(m.transform_point3(Vec3::X).abs_diff_eq(Vec3::new(1.0, 1.0, 0.0), 1e-6));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;
use std::str::FromStr;

use glam::{Mat4, Vec3};

use super::atomic::{self, Plane, Shear};
use super::axis_angle;
use super::basis::Basis3;
use super::euler::{Euler, Order, RotationAxes};
use super::general::mat4_from_rows;
use super::planar;
use super::projection;
use super::quaternion::Quaternion;
use super::{Axis, TransformError, ensure_finite, finite_matrix, trig};

/// One op keyword: its name, the usage line error messages print, and its
/// parser. [`OPS`] is the only place an op's keyword is written; the names,
/// the usage lines, [`Op::name`] and the error suggestions all read it.
pub struct OpSyntax {
    /// The keyword, the op string's first word.
    pub name: &'static str,
    /// The usage line, as printed in error messages.
    pub usage: &'static str,
    parse: fn(&Words) -> Result<Op, OpError>,
}

const TRANSLATE: OpSyntax =
    OpSyntax { name: "translate", usage: "translate X Y Z", parse: |w| w.parse_translate() };
const SCALE: OpSyntax =
    OpSyntax { name: "scale", usage: "scale S | scale X Y Z", parse: |w| w.parse_scale() };
const SHEAR: OpSyntax =
    OpSyntax { name: "shear", usage: "shear xy|xz|yx|yz|zx|zy S", parse: |w| w.parse_shear() };
const REFLECT: OpSyntax =
    OpSyntax { name: "reflect", usage: "reflect xy|xz|yz", parse: |w| w.parse_reflect() };
const ROTATE_X: OpSyntax =
    OpSyntax { name: "rotate-x", usage: "rotate-x ANGLE", parse: |w| w.parse_rotate(Axis::X) };
const ROTATE_Y: OpSyntax =
    OpSyntax { name: "rotate-y", usage: "rotate-y ANGLE", parse: |w| w.parse_rotate(Axis::Y) };
const ROTATE_Z: OpSyntax =
    OpSyntax { name: "rotate-z", usage: "rotate-z ANGLE", parse: |w| w.parse_rotate(Axis::Z) };
const ROTATE_2D: OpSyntax =
    OpSyntax { name: "rotate-2d", usage: "rotate-2d ANGLE [about PX PY]", parse: |w| w.parse_rotate_2d() };
const EULER: OpSyntax = OpSyntax {
    name: "euler",
    usage: "euler ORDER A1 A2 A3 [extrinsic|intrinsic]",
    parse: |w| w.parse_euler(),
};
const AXIS: OpSyntax =
    OpSyntax { name: "axis", usage: "axis X Y Z ANGLE [through PX PY PZ]", parse: |w| w.parse_axis() };
const QUAT: OpSyntax = OpSyntax { name: "quat", usage: "quat X Y Z W", parse: |w| w.parse_quat() };
const MATRIX: OpSyntax = OpSyntax {
    name: "matrix",
    usage: "matrix M00 M01 ... M33 (16 numbers, row by row)",
    parse: |w| w.parse_matrix(),
};
const PERSPECTIVE: OpSyntax = OpSyntax {
    name: "perspective",
    usage: "perspective FOVY ASPECT NEAR FAR",
    parse: |w| w.parse_perspective(),
};
const ORTHO: OpSyntax =
    OpSyntax { name: "ortho", usage: "ortho LEFT RIGHT BOTTOM TOP NEAR FAR", parse: |w| w.parse_ortho() };
const BASIS: OpSyntax = OpSyntax {
    name: "basis",
    usage: "basis UX UY UZ VX VY VZ WX WY WZ [EX EY EZ]",
    parse: |w| w.parse_basis(),
};

/// The whole vocabulary, in the order of the table above.
pub const OPS: [OpSyntax; 15] = [
    TRANSLATE,
    SCALE,
    SHEAR,
    REFLECT,
    ROTATE_X,
    ROTATE_Y,
    ROTATE_Z,
    ROTATE_2D,
    EULER,
    AXIS,
    QUAT,
    MATRIX,
    PERSPECTIVE,
    ORTHO,
    BASIS,
];

/// Every op keyword, in the order of the vocabulary table above.
pub const OP_NAMES: &[&str] = &{
    let mut names = [""; OPS.len()];
    let mut i = 0;
    while i < OPS.len() {
        names[i] = OPS[i].name;
        i += 1;
    }
    names
};

fn syntax(name: &str) -> Option<&'static OpSyntax> {
    OPS.iter().find(|op| op.name == name)
}

/// `quat X Y Z W` must satisfy `| |q| − 1 | ≤ QUAT_UNIT_TOLERANCE`: a
/// non-unit quaternion is almost always a typo, so it is refused rather than
/// silently normalized.
pub const QUAT_UNIT_TOLERANCE: f32 = 1e-4;

/// The usage line of an op, as printed in error messages.
///
/// ```
/// assert_eq!(gimbal::transform::op::usage("translate"), Some("translate X Y Z"));
/// ```
pub fn usage(name: &str) -> Option<&'static str> {
    syntax(name).map(|op| op.usage)
}

/// Which coordinate gains a multiple of which other in a one-factor shear:
/// `Xy` is x' = x + S·y (the lecture's `s_x1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShearAxes {
    /// x gains S·y (`s_x1`).
    Xy,
    /// x gains S·z (`s_x2`).
    Xz,
    /// y gains S·x (`s_y1`).
    Yx,
    /// y gains S·z (`s_y2`).
    Yz,
    /// z gains S·x (`s_z1`).
    Zx,
    /// z gains S·y (`s_z2`).
    Zy,
}

impl ShearAxes {
    /// All six, as the `shear` op spells them.
    pub const ALL: [(&'static str, ShearAxes); 6] = [
        ("xy", ShearAxes::Xy),
        ("xz", ShearAxes::Xz),
        ("yx", ShearAxes::Yx),
        ("yz", ShearAxes::Yz),
        ("zx", ShearAxes::Zx),
        ("zy", ShearAxes::Zy),
    ];

    /// The op word for this pair: `xy`, `xz`, ...
    pub fn keyword(self) -> &'static str {
        match self {
            ShearAxes::Xy => "xy",
            ShearAxes::Xz => "xz",
            ShearAxes::Yx => "yx",
            ShearAxes::Yz => "yz",
            ShearAxes::Zx => "zx",
            ShearAxes::Zy => "zy",
        }
    }

    /// The [`Shear`] with only this factor set.
    pub fn with_factor(self, factor: f32) -> Shear {
        let zero = Shear::default();
        match self {
            ShearAxes::Xy => Shear { xy: factor, ..zero },
            ShearAxes::Xz => Shear { xz: factor, ..zero },
            ShearAxes::Yx => Shear { yx: factor, ..zero },
            ShearAxes::Yz => Shear { yz: factor, ..zero },
            ShearAxes::Zx => Shear { zx: factor, ..zero },
            ShearAxes::Zy => Shear { zy: factor, ..zero },
        }
    }
}

/// One parsed op string, such as `rotate-x 30deg`. Angles are radians.
#[derive(Debug, Clone, PartialEq)]
pub enum Op {
    /// `translate X Y Z`.
    Translate(Vec3),
    /// `scale S` (all three equal) or `scale X Y Z`.
    Scale(Vec3),
    /// `shear AB S`.
    Shear {
        /// Which coordinate gains a multiple of which.
        axes: ShearAxes,
        /// The factor S.
        factor: f32,
    },
    /// `reflect xy|xz|yz`.
    Reflect(Plane),
    /// `rotate-x|rotate-y|rotate-z A`.
    Rotate {
        /// The coordinate axis.
        axis: Axis,
        /// The angle, radians.
        angle: f32,
    },
    /// `rotate-2d A [about PX PY]`: the lecture's 2D rotation (about the
    /// origin, or about the point P) acting on x and y, z untouched.
    Rotate2d {
        /// The angle, radians, counter-clockwise seen from +z.
        angle: f32,
        /// The centre of rotation in the xy plane (the origin when not given).
        about: glam::Vec2,
    },
    /// `euler ORDER A1 A2 A3 [extrinsic|intrinsic]`.
    Euler(Euler),
    /// `axis X Y Z A [through PX PY PZ]`.
    AxisAngle {
        /// The axis direction (any nonzero length).
        axis: Vec3,
        /// The angle, radians.
        angle: f32,
        /// A point on the axis (the origin when not given).
        through: Vec3,
    },
    /// `quat X Y Z W`.
    Quat(Quaternion),
    /// `matrix M00 … M33`.
    Matrix(Mat4),
    /// `perspective FOVY ASPECT NEAR FAR`.
    Perspective {
        /// Vertical field of view, radians.
        fovy: f32,
        /// Width / height.
        aspect: f32,
        /// Near plane distance.
        near: f32,
        /// Far plane distance.
        far: f32,
    },
    /// `ortho L R B T N F`.
    Ortho {
        /// Left bound.
        left: f32,
        /// Right bound.
        right: f32,
        /// Bottom bound.
        bottom: f32,
        /// Top bound.
        top: f32,
        /// Near distance.
        near: f32,
        /// Far distance.
        far: f32,
    },
    /// `basis U V W [E]`: child → parent.
    Basis(Basis3),
}

/// An op string could not be parsed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("in `{op}`: {message}")]
pub struct OpError {
    /// The whole op string.
    pub op: String,
    /// What was wrong and what was expected.
    pub message: String,
}

impl Op {
    /// The op's keyword, one of [`OP_NAMES`].
    pub fn name(&self) -> &'static str {
        let syntax = match self {
            Op::Translate(_) => TRANSLATE,
            Op::Scale(_) => SCALE,
            Op::Shear { .. } => SHEAR,
            Op::Reflect(_) => REFLECT,
            Op::Rotate { axis: Axis::X, .. } => ROTATE_X,
            Op::Rotate { axis: Axis::Y, .. } => ROTATE_Y,
            Op::Rotate { axis: Axis::Z, .. } => ROTATE_Z,
            Op::Rotate2d { .. } => ROTATE_2D,
            Op::Euler(_) => EULER,
            Op::AxisAngle { .. } => AXIS,
            Op::Quat(_) => QUAT,
            Op::Matrix(_) => MATRIX,
            Op::Perspective { .. } => PERSPECTIVE,
            Op::Ortho { .. } => ORTHO,
            Op::Basis(_) => BASIS,
        };
        syntax.name
    }

    /// The op's matrix.
    ///
    /// Parsed ops always succeed here (parsing checks this); ops built in
    /// code may fail: a non-unit quaternion, a singular basis, a bad
    /// projection, NaN.
    pub fn matrix(&self) -> Result<Mat4, TransformError> {
        let m = match self {
            Op::Translate(t) => atomic::translation(*t),
            Op::Scale(s) => atomic::scaling(*s),
            Op::Shear { axes, factor } => atomic::shearing(axes.with_factor(*factor)),
            Op::Reflect(plane) => atomic::reflection(*plane),
            Op::Rotate { axis, angle } => atomic::rotation_about(*axis, *angle),
            Op::Rotate2d { angle, about } => planar::embed_in_xy(if *about == glam::Vec2::ZERO {
                planar::rotation(*angle)
            } else {
                planar::rotation_about_point(*angle, *about)
            }),
            Op::Euler(euler) => euler.to_matrix(),
            Op::AxisAngle { axis, angle, through } => {
                axis_angle::rotation_about_line(*axis, *angle, *through)?
            }
            Op::Quat(q) => unit_quaternion_matrix(*q)?,
            Op::Matrix(m) => *m,
            Op::Perspective { fovy, aspect, near, far } => {
                projection::perspective(*fovy, *aspect, *near, *far)?
            }
            Op::Ortho { left, right, bottom, top, near, far } => {
                projection::orthographic(*left, *right, *bottom, *top, *near, *far)?
            }
            Op::Basis(basis) => {
                // A singular frame has no inverse: refuse it here, where the
                // user wrote it, rather than at the first camera that needs one.
                basis.parent_to_child()?;
                basis.child_to_parent()
            }
        };
        finite_matrix("the op's matrix", m)
    }
}

/// The canonical op string: parsing it gives back an equal [`Op`]. Angles
/// are written in radians and numbers with the shortest digits that read
/// back to the same `f32`, so the round trip is exact.
///
/// ```
/// use gimbal::transform::op::Op;
/// let op: Op = "rotate-x 90deg".parse()?;
/// assert_eq!(op.to_string(), "rotate-x 1.5707964rad");
/// assert_eq!(op.to_string().parse::<Op>()?, op);
/// # Ok::<(), gimbal::transform::op::OpError>(())
/// ```
impl fmt::Display for Op {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.name();
        match self {
            Op::Translate(t) => write!(f, "{name} {} {} {}", t.x, t.y, t.z),
            Op::Scale(s) if s.x == s.y && s.y == s.z => write!(f, "{name} {}", s.x),
            Op::Scale(s) => write!(f, "{name} {} {} {}", s.x, s.y, s.z),
            Op::Shear { axes, factor } => write!(f, "{name} {} {factor}", axes.keyword()),
            Op::Reflect(plane) => write!(f, "{name} {}", plane_keyword(*plane)),
            Op::Rotate { angle, .. } => write!(f, "{name} {angle}rad"),
            Op::Rotate2d { angle, about } => {
                write!(f, "{name} {angle}rad")?;
                if *about != glam::Vec2::ZERO {
                    write!(f, " about {} {}", about.x, about.y)?;
                }
                Ok(())
            }
            Op::Euler(e) => {
                let [a, b, c] = e.angles;
                write!(f, "{name} {} {a}rad {b}rad {c}rad {}", e.order, e.axes)
            }
            Op::AxisAngle { axis, angle, through } => {
                write!(f, "{name} {} {} {} {angle}rad", axis.x, axis.y, axis.z)?;
                if *through != Vec3::ZERO {
                    write!(f, " through {} {} {}", through.x, through.y, through.z)?;
                }
                Ok(())
            }
            Op::Quat(q) => write!(f, "{name} {} {} {} {}", q.x, q.y, q.z, q.w),
            Op::Matrix(m) => {
                f.write_str(name)?;
                for r in 0..4 {
                    for entry in m.row(r).to_array() {
                        write!(f, " {entry}")?;
                    }
                }
                Ok(())
            }
            Op::Perspective { fovy, aspect, near, far } => {
                write!(f, "{name} {fovy}rad {aspect} {near} {far}")
            }
            Op::Ortho { left, right, bottom, top, near, far } => {
                write!(f, "{name} {left} {right} {bottom} {top} {near} {far}")
            }
            Op::Basis(b) => {
                f.write_str(name)?;
                for v in [b.u, b.v, b.w, b.origin] {
                    write!(f, " {} {} {}", v.x, v.y, v.z)?;
                }
                Ok(())
            }
        }
    }
}

/// The rotation matrix of `q`, which must be unit within
/// [`QUAT_UNIT_TOLERANCE`].
fn unit_quaternion_matrix(q: Quaternion) -> Result<Mat4, TransformError> {
    ensure_finite("the quaternion", &[q.x, q.y, q.z, q.w])?;
    let norm = q.norm();
    if norm == 0.0 {
        return Err(TransformError::ZeroQuaternion);
    }
    if (norm - 1.0).abs() > QUAT_UNIT_TOLERANCE {
        return Err(TransformError::NonUnitQuaternion { norm });
    }
    Ok(q.to_mat4())
}

/// Composes ops in the order listed: `[A, B, C]` gives `C · B · A`.
///
/// Errors: the first op whose matrix fails, or a product that overflows.
pub fn compose(ops: &[Op]) -> Result<Mat4, TransformError> {
    let m = ops.iter().try_fold(Mat4::IDENTITY, |m, op| Ok::<_, TransformError>(op.matrix()? * m))?;
    if !m.is_finite() {
        return Err(TransformError::OutOfDomain(
            "the composed matrix overflows f32 (an entry became infinite or NaN)".to_string(),
        ));
    }
    Ok(m)
}

impl FromStr for Op {
    type Err = OpError;

    fn from_str(text: &str) -> Result<Self, OpError> {
        let words = Words::split(text)?;
        let op = words.parse()?;
        // Every parsed op has a matrix: report domain errors (a zero axis, a
        // bad frustum) here, naming the op, rather than later.
        op.matrix().map_err(|error| words.error(error.to_string()))?;
        Ok(op)
    }
}

/// The nearest of `choices` to `word` by edit distance (ties: the first).
fn nearest<'a>(word: &str, choices: &[&'a str]) -> Option<&'a str> {
    choices.iter().copied().min_by_key(|choice| strsim::levenshtein(word, choice))
}

/// An op string split into its name and value words, with the unit words
/// `deg` / `rad` glued to the number before them (`30 deg` → `30deg`).
struct Words<'a> {
    /// The whole op string, for error messages.
    text: &'a str,
    /// The op's name (the first word).
    name: &'a str,
    /// The words after the name.
    values: Vec<String>,
}

impl<'a> Words<'a> {
    fn split(text: &'a str) -> Result<Self, OpError> {
        let mut words = text.split_whitespace();
        let Some(name) = words.next() else {
            return Err(OpError {
                op: text.to_string(),
                message: format!("the op is empty; expected one of {}", OP_NAMES.join(", ")),
            });
        };
        let mut values: Vec<String> = Vec::new();
        for word in words {
            match values.last_mut() {
                Some(previous) if is_unit(word) && previous.parse::<f32>().is_ok() => previous.push_str(word),
                _ => values.push(word.to_string()),
            }
        }
        Ok(Self { text, name, values })
    }

    fn error(&self, message: String) -> OpError {
        OpError { op: self.text.to_string(), message }
    }

    fn usage(&self) -> &'static str {
        usage(self.name).unwrap_or("")
    }

    /// Fails unless the number of values is one of `allowed`.
    fn expect_count(&self, allowed: &[usize]) -> Result<(), OpError> {
        if allowed.contains(&self.values.len()) {
            return Ok(());
        }
        let counts: Vec<String> = allowed.iter().map(|n| n.to_string()).collect();
        Err(self.error(format!(
            "`{}` takes {} value{} after its name (`{}`), but got {}",
            self.name,
            counts.join(" or "),
            if allowed == [1] { "" } else { "s" },
            self.usage(),
            self.values.len()
        )))
    }

    /// Value `index` (0-based, after the name) as a finite number; `what`
    /// names it for the error.
    fn number(&self, index: usize, what: &str) -> Result<f32, OpError> {
        let word = &self.values[index];
        let value: f32 = word.parse().map_err(|_| {
            self.error(format!("`{word}` is not a number; expected {what} (`{}`)", self.usage()))
        })?;
        if !value.is_finite() {
            if crate::number::non_finite_problem(word) == crate::number::NumberProblem::OutOfRange {
                return Err(self.error(format!(
                    "`{word}` is out of range for f32 (at most ±3.4e38); expected {what} (`{}`)",
                    self.usage()
                )));
            }
            return Err(self.error(format!(
                "`{word}` is not a finite number; expected {what} as a finite number (`{}`)",
                self.usage()
            )));
        }
        Ok(value)
    }

    fn vec3(&self, first: usize, what: [&str; 3]) -> Result<Vec3, OpError> {
        Ok(Vec3::new(
            self.number(first, what[0])?,
            self.number(first + 1, what[1])?,
            self.number(first + 2, what[2])?,
        ))
    }

    /// Value `index` as an angle with a unit, in radians.
    fn angle(&self, index: usize, what: &str) -> Result<f32, OpError> {
        let word = &self.values[index];
        let (number, to_radians): (&str, fn(f32) -> f32) = if let Some(n) = word.strip_suffix("deg") {
            (n, trig::radians)
        } else if let Some(n) = word.strip_suffix("rad") {
            (n, |r| r)
        } else if word.parse::<f32>().is_ok() {
            return Err(self.error(format!(
                "the angle `{word}` has no unit; write `{word}deg` or `{word}rad` ({what} in `{}`)",
                self.usage()
            )));
        } else {
            return Err(self.error(format!(
                "`{word}` is not an angle; expected {what} such as `30deg` or `0.5rad` (`{}`)",
                self.usage()
            )));
        };
        let value: f32 = number.parse().map_err(|_| {
            self.error(format!(
                "`{word}` is not an angle; expected {what} such as `30deg` or `0.5rad` (`{}`)",
                self.usage()
            ))
        })?;
        let radians = to_radians(value);
        if !radians.is_finite()
            && crate::number::non_finite_problem(number) == crate::number::NumberProblem::OutOfRange
        {
            return Err(self.error(format!(
                "the angle `{word}` is out of range for f32 (at most ±3.4e38); expected {what}"
            )));
        }
        if !radians.is_finite() {
            return Err(self.error(format!("the angle `{word}` is not finite; expected {what}")));
        }
        Ok(radians)
    }

    /// Value `index` as one of the keywords in `choices`.
    fn keyword<T: Copy>(&self, index: usize, what: &str, choices: &[(&str, T)]) -> Result<T, OpError> {
        let word = self.values[index].as_str();
        if let Some((_, value)) = choices.iter().find(|(name, _)| *name == word) {
            return Ok(*value);
        }
        let names: Vec<&str> = choices.iter().map(|(name, _)| *name).collect();
        let hint = nearest(word, &names).map(|n| format!("did you mean `{n}`? ")).unwrap_or_default();
        Err(self.error(format!("`{word}` is not {what}; {hint}expected one of {}", names.join(", "))))
    }

    fn parse(&self) -> Result<Op, OpError> {
        match syntax(self.name) {
            Some(op) => (op.parse)(self),
            None => {
                let unknown = self.name;
                let hint =
                    nearest(unknown, OP_NAMES).map(|n| format!("did you mean `{n}`? ")).unwrap_or_default();
                Err(self
                    .error(format!("unknown op `{unknown}`; {hint}expected one of {}", OP_NAMES.join(", "))))
            }
        }
    }

    fn parse_translate(&self) -> Result<Op, OpError> {
        self.expect_count(&[3])?;
        Ok(Op::Translate(self.vec3(0, ["X", "Y", "Z"])?))
    }

    fn parse_reflect(&self) -> Result<Op, OpError> {
        self.expect_count(&[1])?;
        Ok(Op::Reflect(self.keyword(0, "a coordinate plane", &PLANES)?))
    }

    fn parse_scale(&self) -> Result<Op, OpError> {
        self.expect_count(&[1, 3])?;
        if self.values.len() == 1 {
            Ok(Op::Scale(Vec3::splat(self.number(0, "the factor S")?)))
        } else {
            Ok(Op::Scale(self.vec3(0, ["X", "Y", "Z"])?))
        }
    }

    fn parse_shear(&self) -> Result<Op, OpError> {
        self.expect_count(&[2])?;
        let pairs = ShearAxes::ALL;
        let axes = self.keyword(0, "a shear pair", &pairs)?;
        Ok(Op::Shear { axes, factor: self.number(1, "the factor S")? })
    }

    fn parse_rotate(&self, axis: Axis) -> Result<Op, OpError> {
        self.expect_count(&[1])?;
        Ok(Op::Rotate { axis, angle: self.angle(0, "the angle")? })
    }

    fn parse_rotate_2d(&self) -> Result<Op, OpError> {
        self.expect_count(&[1, 4])?;
        let angle = self.angle(0, "the angle")?;
        let about = if self.values.len() == 4 {
            self.keyword(1, "the keyword `about`", &[("about", ())])?;
            glam::Vec2::new(self.number(2, "PX")?, self.number(3, "PY")?)
        } else {
            glam::Vec2::ZERO
        };
        Ok(Op::Rotate2d { angle, about })
    }

    fn parse_euler(&self) -> Result<Op, OpError> {
        self.expect_count(&[4, 5])?;
        let word = self.values[0].as_str();
        let order: Order = word.parse().map_err(|_| {
            let orders: Vec<String> = Order::ALL.iter().map(Order::to_string).collect();
            let names: Vec<&str> = orders.iter().map(String::as_str).collect();
            let hint = nearest(word, &names).map(|n| format!("did you mean `{n}`? ")).unwrap_or_default();
            self.error(format!("`{word}` is not an Euler order; {hint}expected one of {}", names.join(", ")))
        })?;
        let angles = [self.angle(1, "A1")?, self.angle(2, "A2")?, self.angle(3, "A3")?];
        let axes = if self.values.len() == 5 {
            let axes = [("extrinsic", RotationAxes::Extrinsic), ("intrinsic", RotationAxes::Intrinsic)];
            self.keyword(4, "an Euler axes choice", &axes)?
        } else {
            RotationAxes::Extrinsic
        };
        let euler = Euler::new(order, axes, angles).map_err(|error| self.error(error.to_string()))?;
        Ok(Op::Euler(euler))
    }

    fn parse_axis(&self) -> Result<Op, OpError> {
        self.expect_count(&[4, 8])?;
        let axis = self.vec3(0, ["the axis X", "the axis Y", "the axis Z"])?;
        let angle = self.angle(3, "the angle")?;
        let through = if self.values.len() == 8 {
            self.keyword(4, "the keyword `through`", &[("through", ())])?;
            self.vec3(5, ["PX", "PY", "PZ"])?
        } else {
            Vec3::ZERO
        };
        Ok(Op::AxisAngle { axis, angle, through })
    }

    fn parse_quat(&self) -> Result<Op, OpError> {
        self.expect_count(&[4])?;
        let [x, y, z] = self.vec3(0, ["X", "Y", "Z"])?.to_array();
        let w = self.number(3, "W (the scalar part)")?;
        let q = Quaternion::new(x, y, z, w);
        let norm = q.norm();
        if (norm - 1.0).abs() > QUAT_UNIT_TOLERANCE {
            return Err(self.error(format!(
                "the quaternion ({x}, {y}, {z}, {w}) has norm {norm}, but a rotation needs a unit \
                 quaternion (norm 1 within {QUAT_UNIT_TOLERANCE}){}",
                if norm > 0.0 { format!("; divide each component by {norm}") } else { String::new() }
            )));
        }
        Ok(Op::Quat(q))
    }

    fn parse_matrix(&self) -> Result<Op, OpError> {
        self.expect_count(&[16])?;
        let mut rows = [[0.0; 4]; 4];
        for (index, entry) in rows.iter_mut().flatten().enumerate() {
            *entry = self.number(index, &format!("M{}{}", index / 4, index % 4))?;
        }
        Ok(Op::Matrix(mat4_from_rows(rows)))
    }

    fn parse_perspective(&self) -> Result<Op, OpError> {
        self.expect_count(&[4])?;
        Ok(Op::Perspective {
            fovy: self.angle(0, "FOVY")?,
            aspect: self.number(1, "ASPECT")?,
            near: self.number(2, "NEAR")?,
            far: self.number(3, "FAR")?,
        })
    }

    fn parse_ortho(&self) -> Result<Op, OpError> {
        self.expect_count(&[6])?;
        Ok(Op::Ortho {
            left: self.number(0, "LEFT")?,
            right: self.number(1, "RIGHT")?,
            bottom: self.number(2, "BOTTOM")?,
            top: self.number(3, "TOP")?,
            near: self.number(4, "NEAR")?,
            far: self.number(5, "FAR")?,
        })
    }

    fn parse_basis(&self) -> Result<Op, OpError> {
        self.expect_count(&[9, 12])?;
        let u = self.vec3(0, ["UX", "UY", "UZ"])?;
        let v = self.vec3(3, ["VX", "VY", "VZ"])?;
        let w = self.vec3(6, ["WX", "WY", "WZ"])?;
        let origin = if self.values.len() == 12 { self.vec3(9, ["EX", "EY", "EZ"])? } else { Vec3::ZERO };
        Ok(Op::Basis(Basis3 { u, v, w, origin }))
    }
}

/// The coordinate planes as the `reflect` op spells them.
const PLANES: [(&str, Plane); 3] = [("xy", Plane::Xy), ("xz", Plane::Xz), ("yz", Plane::Yz)];

fn plane_keyword(plane: Plane) -> &'static str {
    match plane {
        Plane::Xy => "xy",
        Plane::Xz => "xz",
        Plane::Yz => "yz",
    }
}

fn is_unit(word: &str) -> bool {
    word == "deg" || word == "rad"
}
