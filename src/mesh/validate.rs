//! Checking a mesh against the guarantees documented on [`Mesh`].

use super::Mesh;

/// A mesh breaks one of [`Mesh`]'s guarantees; the text says which and where.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("invalid mesh: {0}")]
pub struct InvalidMesh(pub String);

/// How far from 1 a normal's length may be and still count as unit.
pub const UNIT_TOLERANCE: f32 = 1e-5;

/// Unit within [`UNIT_TOLERANCE`]; false for NaN.
fn is_unit(n: glam::Vec3) -> bool {
    (n.length() - 1.0).abs() <= UNIT_TOLERANCE
}

impl Mesh {
    /// Checks every guarantee of [`Mesh`], and that normals are unit (within
    /// [`UNIT_TOLERANCE`]) and part materials exist. Loaders and primitives always pass;
    /// use it on meshes built by hand.
    ///
    /// ```
    /// let mut mesh = gimbal::mesh::primitives::cube();
    /// assert!(mesh.validate().is_ok());
    /// mesh.indices[0] = 999;
    /// assert!(mesh.validate().unwrap_err().to_string().contains("index 999"));
    /// ```
    pub fn validate(&self) -> Result<(), InvalidMesh> {
        let fail = |text: String| Err(InvalidMesh(text));
        let vertices = self.positions.len();
        if self.normals.len() != vertices {
            return fail(format!("{} normals for {vertices} positions", self.normals.len()));
        }
        if !self.uvs.is_empty() && self.uvs.len() != vertices {
            return fail(format!("{} uvs for {vertices} positions", self.uvs.len()));
        }
        if !self.indices.len().is_multiple_of(3) {
            return fail(format!("{} indices is not a multiple of 3", self.indices.len()));
        }
        if let Some((at, index)) = self.indices.iter().enumerate().find(|&(_, &i)| i as usize >= vertices) {
            return fail(format!("index {index} at position {at} is not below {vertices}"));
        }
        if let Some(i) = self.positions.iter().position(|p| !p.is_finite()) {
            return fail(format!("position {i} is not finite"));
        }
        if let Some(i) = self.uvs.iter().position(|uv| !uv.is_finite()) {
            return fail(format!("uv {i} is not finite"));
        }
        if !self.colors.is_empty() && self.colors.len() != vertices {
            return fail(format!("{} colors for {vertices} positions", self.colors.len()));
        }
        if let Some(i) = self.colors.iter().position(|c| !c.is_finite()) {
            return fail(format!("color {i} is not finite"));
        }
        let mut element_indices = self.lines.iter().flatten().chain(&self.points);
        if let Some(index) = element_indices.find(|&&i| i as usize >= vertices) {
            return fail(format!("line or point index {index} is not below {vertices}"));
        }
        if let Some(i) = self.normals.iter().position(|n| !is_unit(*n)) {
            return fail(format!("normal {i} = {} is not unit", self.normals[i]));
        }
        self.validate_parts()
    }

    fn validate_parts(&self) -> Result<(), InvalidMesh> {
        let mut next = 0u64;
        for (i, part) in self.parts.iter().enumerate() {
            if u64::from(part.first_triangle) != next {
                return Err(InvalidMesh(format!(
                    "part {i} starts at triangle {}, not {next}",
                    part.first_triangle
                )));
            }
            next += u64::from(part.triangle_count);
            if part.material.is_some_and(|m| m >= self.materials.len()) {
                return Err(InvalidMesh(format!("part {i} names a material that does not exist")));
            }
        }
        if next != self.triangle_count() as u64 {
            return Err(InvalidMesh(format!("parts cover {next} of {} triangles", self.triangle_count())));
        }
        Ok(())
    }
}
