//! gimbal: a CPU software rasterizer that proves every transformation of a
//! lecture on 2D and 3D graphics with golden images.
//!
//! # Conventions
//!
//! | what | convention |
//! |---|---|
//! | vectors | column vectors, `p' = M p`; ops `[A, B, C]` make `M = C · B · A` |
//! | world | right-handed, +Y up, the camera looks down −Z |
//! | clip depth | `0 ≤ z ≤ w` (glam's `perspective_rh`) |
//! | storage | glam `Mat4`, column-major; printed row by row as the lecture writes |
//! | angles | radians in the Rust API; scene files and the CLI say `deg` or `rad` |
//! | quaternions | `[x, y, z, w]`, `w` scalar; `p * q` applies `q` first; `v ↦ q v q⁻¹` |
//! | pixels | pixel `(x, y)` has its centre at `(x + 0.5, y + 0.5)`; row 0 is the top |
//! | fill rule | top-left: a pixel centre on a shared edge belongs to exactly one triangle |
//! | color | lighting in linear RGB; PNGs are 8-bit sRGB with alpha |
//!
//! Output is deterministic: the same scene gives the same bytes whatever the
//! number of threads. Transcendental functions go through [`libm`] (see
//! [`transform::trig`]) so results do not depend on the platform's C library.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod atomic_write;
pub mod camera;
pub mod color;
pub mod encode;
pub mod figure;
pub mod golden;
pub mod input_file;
pub mod keyword;
pub mod light;
pub mod mesh;
pub mod number;
pub mod output_plan;
pub mod overlay;
pub mod passes;
pub mod raster;
pub mod scene;
pub mod text;
pub mod texture;
pub mod transform;
pub mod vector;

#[cfg(test)]
mod test_random;
