//! A run of Phong pixels of one material along a sample row, shaded in groups of
//! four lanes (eight with AVX2) whichever triangle each lane lies on.
//!
//! A run starts at a sample whose triangle [`Shader::span_kind`] calls
//! [`SpanKind::Phong`] and goes on while the ids are of untextured Phong triangles
//! of the same material key: every lane of a group then shades with one material,
//! and lane `i` is bit for bit [`Shader::shade`] of its own sample (see
//! [`Shader::phong_group`]). What becomes of a group's colors is the caller's: the
//! one-sample resolve encodes them into pixels, the multi-sample one keeps them in
//! linear light to average.

use super::lanes::Vec3x4;
#[cfg(target_arch = "x86_64")]
use super::lanes::{F8, Vec3s};
use super::shade::{PhongSamples, Shader, SpanKind};
use super::tile::EMPTY;

/// A sample row as the runs read it: the fixed-point x of its first sample, the step
/// between samples, and the row's fixed-point y.
pub(super) type SampleRow = (i64, i64, i64);

/// How a resolve shades Phong runs: four lanes ([`NoWide`], [`groups4`]) or eight
/// (`pulp::x86::V3`, inside its AVX2 copy, [`groups8`]).
pub(super) trait PhongLanes: Copy {
    /// The AVX2 token, if this is the eight-lane copy.
    #[cfg(target_arch = "x86_64")]
    fn wide(self) -> Option<pulp::x86::V3>;
}

/// The baseline's four-lane Phong runs.
#[derive(Clone, Copy)]
pub(super) struct NoWide;

impl PhongLanes for NoWide {
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn wide(self) -> Option<pulp::x86::V3> {
        None
    }
}

#[cfg(target_arch = "x86_64")]
impl PhongLanes for pulp::x86::V3 {
    #[inline(always)]
    fn wide(self) -> Option<pulp::x86::V3> {
        Some(self)
    }
}

/// Shades the run that starts at `column` of `ids_row` (its triangle loaded by
/// [`Shader::span_kind`]) four samples at a time; `emit(start, count, rgb)` receives
/// each group, lanes `0..count` being samples `start..start + count` (the lanes past
/// the run repeat its last sample and are to be dropped). Returns the run's end.
#[inline(always)]
pub(super) fn groups4(
    shader: &mut Shader,
    ids_row: &[u32],
    column: usize,
    (first_x, step, y): SampleRow,
    mut emit: impl FnMut(usize, usize, Vec3x4),
) -> usize {
    let material = shader.phong_material(ids_row[column]);
    let end = run_end(shader, ids_row, column);
    let last = end - 1;
    let mut start = column;
    while start < end {
        let columns = [0, 1, 2, 3].map(|i| (start + i).min(last));
        let ids = columns.map(|column| ids_row[column]);
        let x = columns.map(|column| first_x + column as i64 * step);
        emit(start, (end - start).min(4), shader.phong_group(&material, ids, x, y));
        start += 4;
    }
    end
}

/// [`groups4`] eight samples at a time (AVX2, [`Shader::phong_samples8`]), two
/// groups shaded as one [`Pair`](super::lane_pair::Pair) while the run has more than eight left.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(super) fn groups8(
    simd: pulp::x86::V3,
    shader: &mut Shader,
    ids_row: &[u32],
    column: usize,
    (first_x, step, y): SampleRow,
    mut emit: impl FnMut(usize, usize, Vec3s<F8>),
) -> usize {
    let (avx, avx2) = (simd.avx, simd.avx2);
    // Before the scan, which may load another triangle into the first one's slot.
    let material = shader.phong_material(ids_row[column]);
    let end = run_end8(simd, shader, ids_row, column);
    // Invariant: sample positions lie inside the image (< 2¹⁴·2⁸ fixed-point units
    // plus a step), so they and their steps fit i32.
    let lane_steps = avx2._mm256_mullo_epi32(
        avx._mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
        avx._mm256_set1_epi32(step as i32),
    );
    let mut start = column;
    while start < end {
        // Two groups at a time while the run has more than eight samples left,
        // shaded as one pair: two independent dependency chains interleaved (see
        // `lane_pair`).
        let first = group8(simd, shader, ids_row, (start, end), (first_x, step, y), lane_steps);
        let (shaded, groups) = if start + 8 < end {
            let second = group8(simd, shader, ids_row, (start + 8, end), (first_x, step, y), lane_steps);
            (shader.phong_shade(&material, PhongSamples::pair(first, second)).halves(), 2)
        } else {
            let alone = shader.phong_shade(&material, first);
            ([alone, alone], 1)
        };
        // One call of `emit`, which then inlines into this AVX2 copy (called twice,
        // it was left out of line, its intrinsics each a call).
        for (k, rgb) in shaded.into_iter().take(groups).enumerate() {
            let at = start + 8 * k;
            emit(at, (end - at).min(8), rgb);
        }
        start += 8 * groups;
    }
    end
}

/// The samples of the group of eight from `start` on of a run that ends at `end`.
/// Lanes past the run repeat its last triangle; their x goes on past the run (any x
/// gives some value, thrown away). A function, not a closure, for the AVX2 copy
/// (see [`next_change8`]).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn group8(
    simd: pulp::x86::V3,
    shader: &mut Shader,
    ids_row: &[u32],
    (start, end): (usize, usize),
    (first_x, step, y): SampleRow,
    lane_steps: std::arch::x86_64::__m256i,
) -> PhongSamples<F8> {
    let (avx, avx2) = (simd.avx, simd.avx2);
    let ids: [u32; 8] = if start + 8 <= end {
        // A whole group: one load, no clamps.
        ids_row[start..start + 8].try_into().expect("eight ids")
    } else {
        std::array::from_fn(|i| ids_row[(start + i).min(end - 1)])
    };
    let x = avx2._mm256_add_epi32(avx._mm256_set1_epi32((first_x + start as i64 * step) as i32), lane_steps);
    shader.phong_samples8(simd, ids, x, y as i32)
}

/// [`run_end`] for the eight-lane path: the ids that equal the one before them
/// (inside a triangle's span) are passed over eight at a time, each block compared
/// with itself shifted by one, and the first that differs found from the compare's
/// bits; only there is a new id looked at (loaded and its kind and material key
/// checked).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn run_end8(simd: pulp::x86::V3, shader: &mut Shader, ids_row: &[u32], column: usize) -> usize {
    let key = shader.material_key(ids_row[column]);
    let mut end = column + 1;
    loop {
        end = next_change8(simd, ids_row, end);
        match ids_row.get(end) {
            Some(&next) if next != EMPTY && shader.joins_phong_run(next, key) => end += 1,
            _ => return end,
        }
    }
}

/// The first index of `ids` from `end` on (`end ≥ 1`) whose id differs from the one
/// before it, or `ids.len()`. A function, not a closure, so that `inline(always)`
/// holds it in its caller's AVX2 copy: a closure left out of line (as one was in the
/// multi-sample resolve) runs its intrinsics without AVX2, a call each.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn next_change8(simd: pulp::x86::V3, ids: &[u32], mut end: usize) -> usize {
    let len = ids.len();
    // A new id at once (every pixel or two on a dense mesh): no block.
    match ids.get(end) {
        None => return end,
        Some(&id) if id != ids[end - 1] => return end,
        Some(_) => end += 1,
    }
    while end + 8 <= len {
        let same = same_as_before8(simd, ids, end);
        if same != 0xFF {
            return end + (!same).trailing_zeros() as usize;
        }
        end += 8;
    }
    if end < len && len > 8 {
        // The last eight ids, those before `end` masked off.
        let at = len - 8;
        let differs = !same_as_before8(simd, ids, at) & (0xFF << (end - at)) & 0xFF;
        return if differs == 0 { len } else { at + differs.trailing_zeros() as usize };
    }
    while end < len && ids[end] == ids[end - 1] {
        end += 1;
    }
    end
}

/// Bit `i` set where id `at + i` equals id `at + i − 1` (`at ≥ 1`, `at + 8 ≤ len`).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn same_as_before8(simd: pulp::x86::V3, ids: &[u32], at: usize) -> u32 {
    let (avx, avx2) = (simd.avx, simd.avx2);
    let block: [u32; 8] = ids[at..at + 8].try_into().expect("eight ids");
    let before: [u32; 8] = ids[at - 1..at + 7].try_into().expect("eight ids");
    let equal = avx2._mm256_cmpeq_epi32(bytemuck::cast(block), bytemuck::cast(before));
    avx._mm256_movemask_ps(avx._mm256_castsi256_ps(equal)) as u32
}

/// The end of the run of Phong pixels of one material that starts at `column`:
/// the next id that is empty, not Phong or of another material key (loading each
/// new id, see [`Shader::span_kind`]).
#[inline(always)]
fn run_end(shader: &mut Shader, ids_row: &[u32], column: usize) -> usize {
    let key = shader.material_key(ids_row[column]);
    let mut end = column + 1;
    while let Some(&next) = ids_row.get(end) {
        let joins = next == ids_row[end - 1]
            || (next != EMPTY
                && shader.span_kind(next) == SpanKind::Phong
                && shader.material_key(next) == key);
        if !joins {
            break;
        }
        end += 1;
    }
    end
}
