//! A low-poly airplane for yaw, pitch and roll figures.

use glam::Vec3;

use super::builder::Builder;
use crate::mesh::{Material, Mesh};

/// The fuselage's square cross-sections `(z, half side)` behind the nose at z = −1.
const FUSELAGE_RINGS: [(f32, f32); 3] = [(-0.7, 0.11), (0.0, 0.13), (0.85, 0.05)];
const NOSE: Vec3 = Vec3::new(0.0, 0.0, -1.0);

/// The starboard (+X) wing's planform `(x, z)`, swept back, and its thickness in y
/// (a low wing, below the fuselage's centre line).
const WING: [[f32; 2]; 4] = [[0.05, -0.3], [1.0, 0.0], [1.0, 0.15], [0.05, 0.1]];
const WING_Y: (f32, f32) = (-0.06, -0.02);
/// The horizontal stabilizer's planform `(x, z)` (one piece through the tail) and y.
const STABILIZER: [[f32; 2]; 5] = [[-0.35, 0.75], [0.0, 0.6], [0.35, 0.75], [0.35, 0.86], [-0.35, 0.86]];
const STABILIZER_Y: (f32, f32) = (0.0, 0.03);
/// The fin's side outline `(z, y)` and half thickness in x.
const FIN: [[f32; 2]; 4] = [[0.5, 0.03], [0.84, 0.03], [0.88, 0.4], [0.75, 0.4]];
const FIN_HALF_X: f32 = 0.015;

/// A low-poly airplane, nose along −Z (flying where the default camera looks), wings
/// along ±X, fin up +Y, spanning −1..1 in x and z. Every piece is a closed convex solid
/// with flat normals and its own part and material, colored like navigation lights:
///
/// | part | material | color |
/// |---|---|---|
/// | `fuselage`, `stabilizer` | `fuselage` | light grey |
/// | `wing_port` (−X, the pilot's left) | `port` | red |
/// | `wing_starboard` (+X, right) | `starboard` | green |
/// | `fin` | `fin` | orange |
///
/// So yaw turns the nose, pitch raises it, roll tips the fin sideways, and a mirror
/// image would swap red and green.
///
/// ```
/// let plane = gimbal::mesh::primitives::airplane();
/// let names: Vec<&str> = plane.parts().iter().map(|p| p.name.as_str()).collect();
/// assert_eq!(names, ["fuselage", "wing_port", "wing_starboard", "stabilizer", "fin"]);
/// assert_eq!(plane.bounds().unwrap().min.z, -1.0);
/// ```
pub fn airplane() -> Mesh {
    let mut b = Builder::default();
    let grey = b.material(painted("fuselage", Vec3::new(0.8, 0.8, 0.82)));
    let red = b.material(painted("port", Vec3::new(0.8, 0.05, 0.05)));
    let green = b.material(painted("starboard", Vec3::new(0.05, 0.6, 0.1)));
    let orange = b.material(painted("fin", Vec3::new(0.95, 0.5, 0.05)));

    b.convex_solid(&fuselage());
    b.end_part("fuselage", Some(grey));
    b.convex_solid(&prism(&WING.map(|[x, z]| Vec3::new(-x, 0.0, z)), Vec3::Y, WING_Y));
    b.end_part("wing_port", Some(red));
    b.convex_solid(&prism(&WING.map(|[x, z]| Vec3::new(x, 0.0, z)), Vec3::Y, WING_Y));
    b.end_part("wing_starboard", Some(green));
    b.convex_solid(&prism(&STABILIZER.map(|[x, z]| Vec3::new(x, 0.0, z)), Vec3::Y, STABILIZER_Y));
    b.end_part("stabilizer", Some(grey));
    b.convex_solid(&prism(&FIN.map(|[z, y]| Vec3::new(0.0, y, z)), Vec3::X, (-FIN_HALF_X, FIN_HALF_X)));
    b.end_part("fin", Some(orange));
    b.finish()
}

fn painted(name: &str, color: Vec3) -> Material {
    Material { name: name.to_string(), diffuse: color, ambient: color, ..Material::default() }
}

/// The fuselage's faces: a pyramid nose, square sections tapering to a flat tail.
/// Consecutive sections are axis-aligned squares, so each side face is a planar trapezoid.
fn fuselage() -> Vec<Vec<Vec3>> {
    let section = |(z, half): (f32, f32)| {
        [[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]].map(|[x, y]| Vec3::new(x * half, y * half, z))
    };
    let sections = FUSELAGE_RINGS.map(section);
    let mut faces = Vec::new();
    for k in 0..4 {
        let next = (k + 1) % 4;
        faces.push(vec![NOSE, sections[0][k], sections[0][next]]);
        for pair in sections.windows(2) {
            faces.push(vec![pair[0][k], pair[0][next], pair[1][next], pair[1][k]]);
        }
    }
    faces.push(sections[2].to_vec());
    faces
}

/// A prism: `outline` (a convex polygon in the plane through the origin perpendicular
/// to `axis`) swept from `axis · span.0` to `axis · span.1`. Faces only; the builder
/// orients them.
fn prism(outline: &[Vec3], axis: Vec3, span: (f32, f32)) -> Vec<Vec<Vec3>> {
    let bottom: Vec<Vec3> = outline.iter().map(|&p| p + axis * span.0).collect();
    let top: Vec<Vec3> = outline.iter().map(|&p| p + axis * span.1).collect();
    let mut faces = vec![bottom.clone(), top.clone()];
    for k in 0..outline.len() {
        let next = (k + 1) % outline.len();
        faces.push(vec![bottom[k], bottom[next], top[next], top[k]]);
    }
    faces
}
