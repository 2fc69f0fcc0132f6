//! Axis-aligned bounds of a mesh and the transform that fits it in the unit box.

use glam::{Mat4, Vec3, Vec4};

use super::Mesh;

/// An axis-aligned box, `min ≤ max` componentwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The smallest x, y and z.
    pub min: Vec3,
    /// The largest x, y and z.
    pub max: Vec3,
}

impl Bounds {
    /// The smallest box holding every point, or `None` for no points.
    ///
    /// ```
    /// use glam::Vec3;
    /// let b = gimbal::mesh::Bounds::of_points(&[Vec3::new(1.0, -2.0, 0.0), Vec3::new(-1.0, 4.0, 2.0)]).unwrap();
    /// assert_eq!((b.min, b.max), (Vec3::new(-1.0, -2.0, 0.0), Vec3::new(1.0, 4.0, 2.0)));
    /// assert_eq!((b.center(), b.size()), (Vec3::new(0.0, 1.0, 1.0), Vec3::new(2.0, 6.0, 2.0)));
    /// ```
    pub fn of_points(points: &[Vec3]) -> Option<Bounds> {
        let (&first, rest) = points.split_first()?;
        let start = Bounds { min: first, max: first };
        Some(rest.iter().fold(start, |b, &p| Bounds { min: b.min.min(p), max: b.max.max(p) }))
    }

    /// The middle of the box.
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// The side lengths, `max − min`.
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// The longest side length.
    pub fn largest_side(&self) -> f32 {
        self.size().max_element()
    }

    /// The axis-aligned box around this box's eight corners after `matrix`
    /// (an affine placement such as a model matrix; the homogeneous row is ignored).
    ///
    /// ```
    /// use gimbal::mesh::Bounds;
    /// use glam::{Mat4, Vec3};
    /// let unit = Bounds { min: Vec3::ZERO, max: Vec3::ONE };
    /// let turned = unit.transformed(&Mat4::from_rotation_z(std::f32::consts::FRAC_PI_2));
    /// assert!((turned.min - Vec3::new(-1.0, 0.0, 0.0)).length() < 1e-6);
    /// assert!((turned.max - Vec3::new(0.0, 1.0, 1.0)).length() < 1e-6);
    /// ```
    pub fn transformed(&self, matrix: &Mat4) -> Bounds {
        let corner = |i: u32| {
            let pick = |bit: u32, lo: f32, hi: f32| if i & bit == 0 { lo } else { hi };
            let local = Vec3::new(
                pick(1, self.min.x, self.max.x),
                pick(2, self.min.y, self.max.y),
                pick(4, self.min.z, self.max.z),
            );
            matrix.transform_point3(local)
        };
        (1..8).map(corner).fold(Bounds { min: corner(0), max: corner(0) }, |b, p| Bounds {
            min: b.min.min(p),
            max: b.max.max(p),
        })
    }
}

impl Mesh {
    /// The bounds of every position (used by triangles or not), `None` for a mesh with
    /// no positions.
    pub fn bounds(&self) -> Option<Bounds> {
        Bounds::of_points(&self.positions)
    }

    /// The model matrix that places this mesh in the *unit box*: its bounds' centre at the
    /// origin and its longest side of length 1 (so it lies within −0.5..0.5 on every
    /// axis), by a uniform scale after a translation: `M = S(1/longest) · T(−centre)`.
    /// The mesh itself is not moved. A mesh with no positions gets the identity; one
    /// whose positions all coincide is only translated.
    ///
    /// ```
    /// use glam::Vec3;
    /// let cube = gimbal::mesh::primitives::cube(); // −1..1
    /// let m = cube.fit_to_unit_box();
    /// assert_eq!(m.transform_point3(Vec3::ONE), Vec3::splat(0.5));
    /// assert_eq!(m.transform_point3(-Vec3::ONE), Vec3::splat(-0.5));
    /// ```
    pub fn fit_to_unit_box(&self) -> Mat4 {
        let Some(bounds) = self.bounds() else { return Mat4::IDENTITY };
        let largest = bounds.largest_side();
        let scale = if largest > 0.0 && (1.0 / largest).is_finite() { 1.0 / largest } else { 1.0 };
        let center = bounds.center();
        // Columns of S·T: the scale on the diagonal, −scale·centre as the translation.
        Mat4::from_cols(
            Vec4::new(scale, 0.0, 0.0, 0.0),
            Vec4::new(0.0, scale, 0.0, 0.0),
            Vec4::new(0.0, 0.0, scale, 0.0),
            (-center * scale).extend(1.0),
        )
    }
}
