//! Run-time choice of the instruction set for the per-sample loops.
//!
//! The hot loops (coverage spans, the depth test) are written as plain lane-by-lane
//! code that the compiler vectorises. Built for baseline x86-64 they use SSE2,
//! four lanes; run through [`vectorized`] on a CPU with AVX2 they are compiled a
//! second time with AVX2 enabled (by `pulp`, which keeps the `unsafe` of the
//! target-feature call inside it) and use eight. The results are the same bits
//! either way: the loops use only integer operations, compares, selects and
//! IEEE add and multiply, which round the same in every lane width, and no
//! multiply-add is ever fused (Rust does not contract floating point).
//!
//! Shading Phong runs of the one-sample resolve uses eight lanes where the CPU has
//! AVX2, by default: [`resolve_tile`](super::resolve::resolve_tile) enters pulp's
//! AVX2 copy of the resolve once per tile ([`wide_shading`]), whatever copy the
//! visibility pass runs in, and its Phong runs shade eight pixels at a time with
//! `pulp`'s safe 256-bit intrinsics ([`super::lanes::F8`]; the shading code is
//! generic over the lane type, so the baseline's four glam `Vec4` lanes run the
//! same operations). `GIMBAL_SIMD=baseline` (or `scalar`), or a CPU without AVX2,
//! keeps the four-lane resolve. Phong 1920×1080, one thread (callgrind, four
//! lanes against eight): sphere three frames 603.9M against 426.3M and torus
//! 830.0M against 644.6M (whole runs), bumpy_1m one frame 1077.6M against 922.9M
//! (the tile rows). Later (same session of 2026-12-22), the eight-lane groups got
//! cheaper, same bits: a group of two triangles blends their two broadcast
//! records by lane instead of transposing eight; the sRGB encode reads one packed
//! word per lane; the run's end is found eight ids at a time; the material's
//! constants (the exponent's class, `ambient·Ka`) once per run; the exponent's
//! trailing squarings without tests. Callgrind of the AVX2 resolve, one thread,
//! 18887cc against then: sphere three frames 179.3M → 152.9M, torus three frames
//! 217.2M → 184.9M, bumpy_1m one frame 307.5M → 303.6M. Hoisting the material's
//! constants per triangle (in `load`) instead was a loss on bumpy_1m (328.4M):
//! a dense mesh loads a triangle every pixel or two.
//! Later still (a second session that day, on a Zen 1 EPYC, whose AVX2 splits
//! every 256-bit operation in two, so what counts is the number of vector
//! operations): grey runs (material and lights all grey) light one channel for
//! three and encode it once, same bits; callgrind of a whole one-thread Phong
//! sphere frame, three frames, 244.6M → 222.9M.
//! An earlier eight-lane path, `[f32; 8]` arrays written as loops for the compiler
//! to vectorise, was retired: callgrind of its AVX2 resolve showed 332 of its 341
//! `vmulps` on 128-bit registers and the lanes kept in stack memory between
//! operations, plus per-lane calls to an out-of-line closure, so it executed 14 %
//! more instructions than the four-lane path (resolve 528.8M against 463.8M).
//! Tried and dropped: two eight-lane groups interleaved operation by operation
//! (sixteen pixels, to overlap the two groups' division and square-root
//! latencies) spilled so much that a one-thread Phong sphere took 3.0–3.6 CPU s
//! against 2.1–2.5 s for one group at a time (60 frames, three alternating rounds
//! on a loaded machine).
//!
//! Setup takes eight triangles at a time in AVX2 lanes ([`super::setup_lanes`])
//! under the same switch as the eight-lane shading ([`wide_setup`]): AVX2 by
//! default where the CPU has it, one triangle at a time with `GIMBAL_SIMD=baseline`
//! (or `scalar`). Same bits either way (`setup_equivalence.rs` runs both). On
//! `bumpy_1m` (one thread, 1920×1080, unlit, one frame, callgrind) a whole frame
//! went from 692.8M to 525.8M instructions, setup's ~360 per triangle to ~190;
//! the vertex stage, setup and binning alone (the front end, `setup_stats`) from
//! 73–75 ms to 63–66 ms a frame. Whole frames gained only 2 % (alternating bench
//! runs, 0.979 on one thread and 0.980 on two): what is left of setup's time is
//! writing the 96-byte set-up triangles, 73 MB a frame on that mesh, past every
//! cache (pushing nothing, the front end took 35 ms), and the tiles read them
//! back.
//!
//! The vertex stage takes eight vertices at a time the same way
//! ([`super::vertex_lanes`], same switch, same bits): bumpy_1m's 500k vertices
//! took 7.4–8.1 ms one at a time and take 3.7–3.8 ms (one thread, the stage
//! alone); whole bumpy_1m frames 0.966× (unlit, one thread) and 0.959× (Phong,
//! two threads) in alternating runs.
//!
//! The instruction set is entered once per tile (`tile_row`): one call runs every
//! binned triangle's coverage and depth test and then the resolve, all inlined,
//! with no dispatch per triangle. Entering it per triangle and tile, as before,
//! turned out to cost few instructions (callgrind, one thread, 1920×1080, unlit
//! `bumpy_1m`, one frame: 952M with the entry per triangle, 966M with one per tile;
//! 979M with one per tile row, whose bigger function spills the small-box loop's
//! registers); the per-tile entry is what landed, within ±3 % of the old counts
//! everywhere (sphere unlit, three frames: 241.5M → 249.0M baseline, 219.9M →
//! 216.5M AVX2; bumpy_1m unlit 1067.8M → 1055.9M baseline). Small boxes (most
//! triangles of a dense mesh) stay scalar in both copies: a four-lane row of
//! `[i32; 4]` edge and depth lanes for the compiler to vectorise was tried, and it
//! was scalarised and spilled instead (bumpy_1m unlit 1275M AVX2, 1282M baseline).
//!
//! The visibility pass's baseline copy stays the default, after measuring both
//! copies of the whole tile as they were then (before the eight-lane resolve):
//! the AVX2 copy runs 7–15 % fewer instructions everywhere (three frames: Phong
//! sphere 549M against 646M, Phong torus 780M against 874M, unlit torus 307M
//! against 332M; one frame of bumpy_1m: unlit 966M against 1056M, Phong 1332M
//! against 1467M), but it does not take less time everywhere. CPU seconds of whole
//! one-thread `bench` runs, three rounds back to back (the wall clock of the shared
//! machine swung ±50 % under a load of 5–8): Phong sphere ×60 frames 1.41–1.47 s
//! against 1.47–1.55 s, bumpy_1m unlit ×12 2.19–2.35 against 2.22–2.32, Phong
//! bumpy_1m ×12 2.71–2.86 against 2.71–2.77, and unlit torus ×80 0.82–0.93 against
//! 0.73–0.77: fewer instructions, more time. `GIMBAL_SIMD=avx2` in the environment
//! opts in where the CPU has AVX2; `GIMBAL_SIMD=baseline` (or `scalar`) forces the
//! baseline whatever the default; any other value, or none, is the default. Both
//! paths give the same bytes (a test renders every shading mode through both,
//! naming each path explicitly).

use std::sync::LazyLock;

/// The instruction set chosen for this process, once: `None` for the baseline.
static ARCH: LazyLock<Option<pulp::Arch>> = LazyLock::new(|| {
    let asked = std::env::var_os("GIMBAL_SIMD");
    match asked.as_ref().and_then(|value| value.to_str()) {
        Some("avx2") => Some(pulp::Arch::new()),
        // "baseline", "scalar" and anything else: the default, which is the baseline.
        _ => None,
    }
});

/// The AVX2 token (`pulp`'s x86-64-v3 level; zero-sized): having one proves the CPU has it.
#[cfg(target_arch = "x86_64")]
pub(crate) type Avx2 = pulp::x86::V3;

/// No AVX2 off x86-64: no value.
#[cfg(not(target_arch = "x86_64"))]
#[derive(Debug, Clone, Copy)]
pub(crate) enum Avx2 {}

/// The instruction set of the one-sample resolve's Phong runs, chosen once: AVX2's
/// eight lanes where the CPU has AVX2 (the default), `None` for the baseline's
/// four (`GIMBAL_SIMD=baseline` or `scalar`, or no AVX2).
static WIDE_SHADING: LazyLock<Option<Avx2>> = LazyLock::new(|| {
    let asked = std::env::var_os("GIMBAL_SIMD");
    match asked.as_ref().and_then(|value| value.to_str()) {
        Some("baseline" | "scalar") => None,
        #[cfg(target_arch = "x86_64")]
        _ => pulp::x86::V3::try_new(),
        #[cfg(not(target_arch = "x86_64"))]
        _ => None,
    }
});

/// The AVX2 token when the one-sample resolve shades eight lanes at a time (see
/// [`WIDE_SHADING`]).
#[inline(always)]
pub(crate) fn wide_shading() -> Option<Avx2> {
    *WIDE_SHADING
}

/// The AVX2 token when setup takes eight triangles at a time
/// ([`super::setup_lanes`]): the same choice as [`wide_shading`], AVX2 by default
/// where the CPU has it, one at a time with `GIMBAL_SIMD=baseline` (or `scalar`).
#[inline(always)]
pub(crate) fn wide_setup() -> Option<Avx2> {
    *WIDE_SHADING
}

/// Runs `work` with the baseline instruction set, or with the widest the CPU
/// offers under `GIMBAL_SIMD=avx2`. Called once per tile: what `work` runs is
/// compiled for AVX2 only where it is inlined into it (`#[inline(always)]`). `work`
/// is a [`pulp::WithSimd`] rather than a closure: its `with_simd` is
/// `#[inline(always)]` and generic, so each instruction set gets its own copy of the
/// loops (a closure, called from every arm, is compiled once, for the baseline).
#[inline(always)]
pub(crate) fn vectorized<Work: pulp::WithSimd>(work: Work) -> Work::Output {
    match &*ARCH {
        Some(arch) => arch.dispatch(work),
        None => work.with_simd(pulp::Scalar::new()),
    }
}
