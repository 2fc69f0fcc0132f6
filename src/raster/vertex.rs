//! The vertex stage: every vertex of a mesh to clip space, once, and (when it is
//! inside every clip plane) straight on to snapped screen coordinates.
//!
//! Triangles whose three vertices are all inside then need no per-triangle
//! transform at all; only the rare clipped ones go back to `clip`.

use glam::{Mat4, Vec3, Vec4};
use rayon::prelude::*;

use super::clip::{self, Outcode};
use super::pool::Pool;
use super::viewport::{Viewport, snap};

/// A vertex after the perspective divide: fixed-point pixel position (8 fractional
/// bits), NDC depth and 1/w for perspective-correct interpolation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ScreenVertex {
    /// Fixed-point pixel x.
    pub x: i32,
    /// Fixed-point pixel y (down).
    pub y: i32,
    /// NDC depth, 0..=1.
    pub z: f32,
    /// 1 / clip w.
    pub inv_w: f32,
}

/// One mesh's vertices in clip space and, where valid, on screen.
#[derive(Debug, Default)]
pub(crate) struct ClipVertices {
    /// Clip-space positions.
    pub clip: Vec<Vec4>,
    /// Screen positions; meaningful only where `outcode` is empty (the default elsewhere).
    pub screen: Vec<ScreenVertex>,
    /// Which clip planes each vertex is outside of.
    pub outcode: Vec<Outcode>,
}

static CLIPS: Pool<Vec4> = Pool::new();
static SCREENS: Pool<ScreenVertex> = Pool::new();
static OUTCODES: Pool<Outcode> = Pool::new();

impl Drop for ClipVertices {
    fn drop(&mut self) {
        CLIPS.give(std::mem::take(&mut self.clip));
        SCREENS.give(std::mem::take(&mut self.screen));
        OUTCODES.give(std::mem::take(&mut self.outcode));
    }
}

/// Vertices per parallel job: large enough to amortise the task, small enough to balance.
const VERTICES_PER_JOB: usize = 16 * 1024;

/// Projects a clip-space vertex known to be inside every plane (so `w > 0` and the
/// result lies in the guard band) to the screen.
#[inline]
pub(crate) fn to_screen(viewport: &Viewport, clip: Vec4) -> ScreenVertex {
    let (x, y, z) = viewport.divide_and_map(clip);
    ScreenVertex { x: snap(x), y: snap(y), z, inv_w: 1.0 / clip.w }
}

/// Transforms every position by `model_view_projection`, classifies it against the
/// clip planes and projects the inside ones. Parallel over fixed-size runs of
/// vertices; each output depends on its input only, so the result does not depend
/// on the thread count.
pub(crate) fn transform(
    positions: &[Vec3],
    model_view_projection: Mat4,
    viewport: &Viewport,
) -> ClipVertices {
    transform_on(positions, model_view_projection, viewport, super::simd::wide_setup())
}

/// [`transform`] eight vertices at a time in AVX2 lanes with `wide`
/// ([`super::vertex_lanes`]), one at a time without (the tests run both).
pub(crate) fn transform_on(
    positions: &[Vec3],
    model_view_projection: Mat4,
    viewport: &Viewport,
    wide: Option<super::simd::Avx2>,
) -> ClipVertices {
    let count = positions.len();
    // Every element of the three lists is written below, so recycled ones are not
    // cleared first.
    let mut out = ClipVertices {
        clip: CLIPS.take_overwritten(count, Vec4::ZERO),
        screen: SCREENS.take_overwritten(count, ScreenVertex::default()),
        outcode: OUTCODES.take_overwritten(count, Outcode::EMPTY),
    };
    let guard = viewport.guard_band();
    positions
        .par_chunks(VERTICES_PER_JOB)
        .zip(out.clip.par_chunks_mut(VERTICES_PER_JOB))
        .zip(out.screen.par_chunks_mut(VERTICES_PER_JOB))
        .zip(out.outcode.par_chunks_mut(VERTICES_PER_JOB))
        // One run of vertices per task, so no thread waits for a long unsplit run.
        .with_max_len(1)
        .for_each(|(((positions, clips), screens), outcodes)| {
            let one = |position: Vec3| {
                let clip = model_view_projection * position.extend(1.0);
                let outcode = clip::outcode(clip, guard);
                // The default where the vertex is outside, as a cleared list had it.
                let screen =
                    if outcode.is_empty() { to_screen(viewport, clip) } else { ScreenVertex::default() };
                (clip, screen, outcode)
            };
            match wide {
                // Eight at a time in AVX2 lanes, entered once per job.
                #[cfg(target_arch = "x86_64")]
                Some(simd) => simd.vectorize(WideRun {
                    simd,
                    positions,
                    mvp: &model_view_projection,
                    viewport,
                    out: (clips, screens, outcodes),
                    one,
                }),
                _ => {
                    // Invariant: the four slices have the same length (same chunking of equal lengths).
                    for (((position, clip), screen), outcode) in
                        positions.iter().zip(clips).zip(screens).zip(outcodes)
                    {
                        (*clip, *screen, *outcode) = one(*position);
                    }
                }
            }
        });
    out
}

/// [`super::vertex_lanes::transform_run`]'s arguments, for [`pulp::x86::V3::vectorize`].
#[cfg(target_arch = "x86_64")]
struct WideRun<'a, F> {
    simd: super::simd::Avx2,
    positions: &'a [Vec3],
    mvp: &'a Mat4,
    viewport: &'a Viewport,
    out: (&'a mut [Vec4], &'a mut [ScreenVertex], &'a mut [Outcode]),
    one: F,
}

#[cfg(target_arch = "x86_64")]
impl<F: Fn(Vec3) -> (Vec4, ScreenVertex, Outcode)> pulp::NullaryFnOnce for WideRun<'_, F> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        super::vertex_lanes::transform_run(
            self.simd,
            self.positions,
            self.mvp,
            self.viewport,
            self.out,
            self.one,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_random::Random;

    /// The vertex stage one vertex at a time into fresh lists (before).
    fn old_transform(positions: &[Vec3], mvp: Mat4, viewport: &Viewport) -> ClipVertices {
        let guard = viewport.guard_band();
        let mut out = ClipVertices::default();
        for position in positions {
            let clip = mvp * position.extend(1.0);
            let outcode = clip::outcode(clip, guard);
            out.clip.push(clip);
            out.outcode.push(outcode);
            out.screen.push(if outcode.is_empty() {
                to_screen(viewport, clip)
            } else {
                ScreenVertex::default()
            });
        }
        out
    }

    /// The same vertices, bit for bit.
    fn check_same(new: &ClipVertices, old: &ClipVertices) {
        let clips =
            |v: &ClipVertices| v.clip.iter().map(|c| c.to_array().map(f32::to_bits)).collect::<Vec<_>>();
        assert!(clips(new) == clips(old));
        assert!(new.outcode == old.outcode);
        let screens = |v: &ClipVertices| {
            v.screen.iter().map(|s| (s.x, s.y, s.z.to_bits(), s.inv_w.to_bits())).collect::<Vec<_>>()
        };
        assert!(screens(new) == screens(old));
    }

    /// Recycled lists and both lane widths (eight vertices at a time with AVX2,
    /// one at a time) against the old loop into fresh lists.
    #[test]
    fn recycled_lists_give_the_vertices_fresh_ones_do() {
        let mut random = Random(0x7E47_1CE5);
        let viewport = Viewport::new(320, 200).unwrap();
        let projection = glam::camera::rh::proj::directx::perspective(0.9, 1.6, 0.5, 4.0);
        let mvp = projection * Mat4::from_translation(Vec3::new(0.0, 0.0, -2.0));
        // Sizes up and down, so recycled lists are longer, shorter or as long, full
        // of another mesh's vertices (inside ones where this one's are outside).
        let (mut inside, mut outside) = (0, 0);
        for count in [40_000, 1_000, 70_000, 70_000, 5, 33_333] {
            let spread = [0.5, 3.0, 100.0][random.below(3) as usize];
            // Now and then a non-finite coordinate, or one whose clip position overflows.
            let specials = [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e38, -3e37, 0.0, -0.0];
            let positions: Vec<Vec3> = (0..count)
                .map(|i| {
                    let mut c = || random.float(-spread, spread);
                    let mut p = Vec3::new(c(), c(), c());
                    if i % 97 == 0 {
                        p[i % 3] = specials[i / 97 % specials.len()];
                    }
                    p
                })
                .collect();
            let old = old_transform(&positions, mvp, &viewport);
            for wide in super::super::tile_walk::lane_widths() {
                check_same(&transform_on(&positions, mvp, &viewport, wide), &old);
            }
            let new = transform(&positions, mvp, &viewport);
            check_same(&new, &old);
            inside += new.outcode.iter().filter(|o| o.is_empty()).count();
            outside += new.outcode.iter().filter(|o| !o.is_empty()).count();
        }
        // Both kinds, many times: outside vertices are where a recycled list keeps
        // another mesh's screen positions unless they are written.
        assert!(inside > 10_000 && outside > 10_000, "{inside} {outside}");
    }
}
