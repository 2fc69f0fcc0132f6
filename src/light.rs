//! Lights: directional and point lights plus an ambient term, in linear RGB.

use glam::Vec3;

/// One light source. Colors are linear RGB already multiplied by intensity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Light {
    /// Parallel rays travelling along `direction` (world space; need not be unit).
    Directional {
        /// The direction the light travels, from the light towards the scene.
        direction: Vec3,
        /// Linear RGB radiance times intensity.
        color: Vec3,
    },
    /// A point light at `position`, without distance falloff (figures want even light).
    Point {
        /// World-space position.
        position: Vec3,
        /// Linear RGB radiance times intensity.
        color: Vec3,
    },
}

/// All the light in a frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting {
    /// Ambient light, linear RGB, added to every lit surface times its ambient color.
    pub ambient: Vec3,
    /// The light sources.
    pub lights: Vec<Light>,
}

impl Default for Lighting {
    /// A soft key light from the upper left front, a little fill, some ambient.
    fn default() -> Self {
        Self {
            ambient: Vec3::splat(0.12),
            lights: vec![
                Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
                Light::Directional { direction: Vec3::new(0.8, -0.2, 0.4), color: Vec3::splat(0.18) },
            ],
        }
    }
}
