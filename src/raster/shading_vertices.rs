//! What the shader needs of each vertex, once per frame: its world position and
//! its world unit normal.
//!
//! The shader's per-triangle load used to project its three corners and transform
//! and normalise their normals itself, and a triangle is loaded once per tile it
//! shows in and again after its cache slot is taken: on the Stanford bunny
//! (69,451 triangles, 35k vertices, 960×720, 4 samples a pixel) 113,283 loads a
//! frame, so each vertex was transformed about ten times. Here each vertex is
//! transformed once, in parallel, by the very operations the load ran (four
//! vertices to the lanes of [`corner_lanes`](super::corner_lanes)' functions, each
//! lane the scalar glam result for its vertex), so the load's values are the same
//! bits.

use glam::{Mat3, Mat4, Vec3, Vec4};
use rayon::prelude::*;

use super::corner_lanes;
use super::lanes::Vec3x4;
use super::pool::Pool;

/// One mesh's vertices as the shader sees them; a list is empty when the draw
/// item's shading does not use it.
#[derive(Debug, Default)]
pub(crate) struct ShadingVertices {
    /// `model.project_point3(position)` of each vertex, as the `Vec4` whose x, y, z
    /// it is ([`corner_lanes::project`]).
    pub world: Vec<Vec4>,
    /// `(normal_matrix · normal).normalize_or_zero()` of each vertex.
    pub normals: Vec<Vec3>,
}

static WORLDS: Pool<Vec4> = Pool::new();
static NORMALS: Pool<Vec3> = Pool::new();

impl Drop for ShadingVertices {
    fn drop(&mut self) {
        WORLDS.give(std::mem::take(&mut self.world));
        NORMALS.give(std::mem::take(&mut self.normals));
    }
}

/// Vertices per parallel job, as in the vertex stage.
const VERTICES_PER_JOB: usize = 16 * 1024;

impl ShadingVertices {
    /// World positions of `positions` under `model` (when `with_positions`) and
    /// world unit normals of `normals` under `normal_matrix` (when `with_normals`).
    /// Each output depends on its own vertex only, so not on the thread count.
    pub fn new(
        (positions, model, with_positions): (&[Vec3], &Mat4, bool),
        (normals, normal_matrix, with_normals): (&[Vec3], &Mat3, bool),
    ) -> Self {
        let mut out = Self::default();
        // Every element is written below, so recycled lists are not cleared first.
        if with_positions {
            out.world = WORLDS.take_overwritten(positions.len(), Vec4::ZERO);
            in_jobs(positions, &mut out.world, |positions, world| {
                for (position, world) in positions.iter().zip(world) {
                    *world = corner_lanes::project(model, *position);
                }
            });
        }
        if with_normals {
            out.normals = NORMALS.take_overwritten(normals.len(), Vec3::ZERO);
            in_jobs(normals, &mut out.normals, |normals, units| world_units(normal_matrix, normals, units));
        }
        out
    }
}

impl ShadingVertices {
    /// The world positions of vertices `source`: computed once for the frame, or
    /// now (the same operations) when they were not.
    #[inline(always)]
    pub fn world(&self, source: [usize; 3], positions: &[Vec3], model: &Mat4) -> [Vec4; 3] {
        if self.world.is_empty() {
            source.map(|i| corner_lanes::project(model, positions[i]))
        } else {
            source.map(|i| self.world[i])
        }
    }

    /// The world unit normals of vertices `source`, one per lane: computed once for
    /// the frame, or now (the same operations in lanes) when they were not.
    #[inline(always)]
    pub fn unit_normals(&self, source: [usize; 3], normals: &[Vec3], normal_matrix: &Mat3) -> Vec3x4 {
        if self.normals.is_empty() {
            let normals = corner_lanes::from_vectors(source.map(|i| normals[i]));
            corner_lanes::transform(normal_matrix, normals).normalize_or_zero()
        } else {
            corner_lanes::from_vectors(source.map(|i| self.normals[i]))
        }
    }
}

/// `work` on runs of [`VERTICES_PER_JOB`] inputs and the outputs beside them, one
/// run per parallel task (so no thread waits for a long unsplit run).
fn in_jobs<In: Sync, Out: Send>(inputs: &[In], outputs: &mut [Out], work: impl Fn(&[In], &mut [Out]) + Sync) {
    inputs
        .par_chunks(VERTICES_PER_JOB)
        .zip(outputs.par_chunks_mut(VERTICES_PER_JOB))
        .with_max_len(1)
        .for_each(|(inputs, outputs)| work(inputs, outputs));
}

/// `units[i] = (m · normals[i]).normalize_or_zero()`, four vertices to the lanes.
fn world_units(m: &Mat3, normals: &[Vec3], units: &mut [Vec3]) {
    // Invariant: the two slices have the same length (same chunking of equal lengths).
    for (normals, units) in normals.chunks(4).zip(units.chunks_mut(4)) {
        let mut lanes = [Vec3::ZERO; 4];
        lanes[..normals.len()].copy_from_slice(normals);
        let [a, b, c, d] = lanes;
        let v = Vec3x4 {
            x: Vec4::new(a.x, b.x, c.x, d.x),
            y: Vec4::new(a.y, b.y, c.y, d.y),
            z: Vec4::new(a.z, b.z, c.z, d.z),
        };
        let v = corner_lanes::transform(m, v).normalize_or_zero();
        for (k, unit) in units.iter_mut().enumerate() {
            *unit = Vec3::new(v.x[k], v.y[k], v.z[k]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_random::Random;

    fn bits(v: Vec3) -> [u32; 3] {
        v.to_array().map(f32::to_bits)
    }

    /// Each vertex against glam's scalar code, on lists longer than one job and of
    /// every length mod 4, with zero, tiny and huge normals.
    #[test]
    fn shading_vertices_are_glams_scalar_results_bit_for_bit() {
        let mut random = Random(0x5EAD_0E27);
        for count in [1, 3, 4, 7, 2 * VERTICES_PER_JOB + 5] {
            let mut vector = |scale: f32| {
                Vec3::new(
                    random.float(-scale, scale),
                    random.float(-scale, scale),
                    random.float(-scale, scale),
                )
            };
            let model = glam::camera::rh::proj::directx::perspective(0.9, 1.3, 0.1, 10.0)
                * Mat4::from_cols(
                    vector(2.0).extend(0.0),
                    vector(2.0).extend(0.0),
                    vector(2.0).extend(0.0),
                    vector(5.0).extend(1.0),
                );
            let normal_matrix = Mat3::from_mat4(model).inverse().transpose();
            let specials =
                [Vec3::ZERO, Vec3::new(-0.0, 0.0, -0.0), Vec3::new(1e-30, -1e-25, 3e-20), Vec3::splat(3e19)];
            let positions: Vec<Vec3> = (0..count).map(|_| vector(3.0)).collect();
            let normals: Vec<Vec3> =
                (0..count).map(|i| if i % 11 == 0 { specials[i / 11 % 4] } else { vector(3.0) }).collect();
            let shading = ShadingVertices::new((&positions, &model, true), (&normals, &normal_matrix, true));
            for i in 0..count {
                assert_eq!(
                    bits(shading.world[i].truncate()),
                    bits(model.project_point3(positions[i])),
                    "{i}"
                );
                let want = (normal_matrix * normals[i]).normalize_or_zero();
                assert_eq!(bits(shading.normals[i]), bits(want), "{i} of {count}");
            }
        }
    }

    #[test]
    fn lists_the_shading_does_not_use_stay_empty() {
        let points = [Vec3::X, Vec3::Y];
        let (model, normal_matrix) = (Mat4::IDENTITY, Mat3::IDENTITY);
        let shading = ShadingVertices::new((&points, &model, false), (&points, &normal_matrix, true));
        assert!(shading.world.is_empty() && shading.normals.len() == 2);
        let shading = ShadingVertices::new((&points, &model, true), (&points, &normal_matrix, false));
        assert!(shading.world.len() == 2 && shading.normals.is_empty());
    }
}
