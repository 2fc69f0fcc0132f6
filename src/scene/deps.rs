//! TEMPORARY adapter over pieces being written on other branches (quaternions,
//! Euler angles, mesh loading, primitives). Everything the scene module needs
//! from them goes through here, so the merge changes this file only.

use std::path::Path;

use glam::{Mat4, Vec3};

use crate::mesh::Mesh;
use crate::transform::TransformError;
use crate::transform::op::Op;

/// The rotation type of rotation keys.
pub type Quat = glam::Quat;

/// A unit quaternion from an axis (any length but zero) and an angle in radians.
pub fn quat_from_axis_angle(axis: Vec3, angle: f32) -> Result<Quat, TransformError> {
    let length = axis.length();
    if !axis.is_finite() || !angle.is_finite() {
        return Err(TransformError::NotFinite { what: "the rotation axis and angle" });
    }
    if length == 0.0 {
        return Err(TransformError::ZeroVector { what: "the rotation axis" });
    }
    Ok(Quat::from_axis_angle(axis / length, angle))
}

/// A quaternion `[x, y, z, w]` that must be unit length (within 1e-4).
pub fn quat_from_xyzw(q: [f32; 4]) -> Result<Quat, TransformError> {
    let quat = Quat::from_array(q);
    let norm = quat.length();
    if !norm.is_finite() {
        return Err(TransformError::NotFinite { what: "the quaternion" });
    }
    if norm == 0.0 {
        return Err(TransformError::ZeroQuaternion);
    }
    if (norm - 1.0).abs() > 1e-4 {
        return Err(TransformError::NonUnitQuaternion { norm });
    }
    Ok(quat / norm)
}

/// The rotation of a rotation matrix as a quaternion.
pub fn quat_from_matrix(rotation: Mat4) -> Quat {
    Quat::from_mat4(&rotation)
}

/// SLERP with the shortest-arc flip and the near-parallel fallback.
pub fn slerp(p: Quat, q: Quat, t: f32) -> Quat {
    p.slerp(q, t)
}

/// Normalized LERP along the shorter arc.
pub fn nlerp(p: Quat, q: Quat, t: f32) -> Quat {
    let q = if p.dot(q) < 0.0 { -q } else { q };
    (p * (1.0 - t) + q * t).normalize()
}

/// The lecture's LERP: `((1−t)p + tq) / |(1−t)p + tq|`.
pub fn lerp(p: Quat, q: Quat, t: f32) -> Quat {
    (p * (1.0 - t) + q * t).normalize()
}

/// The rotation matrix of a unit quaternion.
pub fn quat_matrix(q: Quat) -> Mat4 {
    Mat4::from_quat(q)
}

/// Whether `text` names one of the twelve Euler orders.
pub fn is_euler_order(text: &str) -> bool {
    const ORDERS: [&str; 12] = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];
    ORDERS.contains(&text)
}

/// The matrix of Euler angles (radians) in `order`, extrinsic or intrinsic,
/// exactly as the `euler` op builds it.
pub fn euler_matrix(order: &str, intrinsic: bool, angles: [f32; 3]) -> Result<Mat4, TransformError> {
    let frame = if intrinsic { "intrinsic" } else { "extrinsic" };
    // Rust prints f32 as the shortest string that parses back to the same
    // value, so this round trip is exact.
    let text = format!("euler {order} {}rad {}rad {}rad {frame}", angles[0], angles[1], angles[2]);
    let op: Op = text.parse().map_err(|e: crate::transform::op::OpError| TransformError::OutOfDomain(e.to_string()))?;
    op.matrix()
}

/// Loads an OBJ file.
pub fn load_obj(path: &Path) -> Result<Mesh, String> {
    Err(format!("cannot load {}: OBJ loading is not merged yet", path.display()))
}

/// The names `primitive = "..."` accepts.
pub const PRIMITIVE_NAMES: &[&str] = &["cube", "uv_sphere", "icosphere", "torus", "airplane", "arrow", "letter_f"];

/// A built-in mesh by name.
pub fn primitive(name: &str) -> Option<Mesh> {
    PRIMITIVE_NAMES.contains(&name).then(tetrahedron)
}

/// Stand-in for the primitives until they merge.
fn tetrahedron() -> Mesh {
    let positions = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
    Mesh { normals: positions.iter().map(|_| Vec3::Y).collect(), positions, indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], ..Mesh::default() }
}
