//! Run-time choice of the instruction set for the per-sample loops.
//!
//! The hot loops (edge masks, the depth test) are written as plain lane-by-lane
//! code that the compiler vectorises. Built for baseline x86-64 they use SSE2,
//! four lanes; run through [`vectorized`] on a CPU with AVX2 they are compiled a
//! second time with AVX2 enabled (by `pulp`, which keeps the `unsafe` of the
//! target-feature call inside it) and use eight. The results are the same bits
//! either way: the loops use only integer operations, compares, selects and
//! IEEE add and multiply, which round the same in every lane width, and no
//! multiply-add is ever fused (Rust does not contract floating point).
//!
//! Shading uses four lanes (glam's `Vec4`) in both copies; inside the AVX2 copy
//! they are VEX-encoded, three-operand, which saves the register copies of SSE2.
//! An eight-lane shading path (`[f32; 8]` lanes written as loops for the compiler
//! to vectorise) was retired: callgrind of its AVX2 resolve showed 332 of its 341
//! `vmulps` on 128-bit registers and the lanes kept in stack memory between
//! operations, plus per-lane calls to an out-of-line closure, so it executed 14 %
//! more instructions than the four-lane path (Phong sphere 1920×1080, one thread,
//! three frames: resolve 528.8M against 463.8M). That, not the dispatch (once per
//! tile for the resolve), is why the AVX2 copy measured slower.
//!
//! The baseline stays the default: with four-lane shading the AVX2 copy runs 18 %
//! fewer instructions on the Phong sphere (render 542.0M against 663.4M, three
//! frames) and 14 % fewer on the Phong torus, 3–5 % less wall time on the sphere; on a
//! 1M-triangle mesh unlit it is even in instructions (1176M against 1168M a frame)
//! and was slower in wall time, because the rasterizer enters the AVX2 copy once per
//! triangle and tile. `GIMBAL_SIMD=avx2` in the environment opts in where the CPU
//! has AVX2. Both paths give the same bytes (a test renders every shading mode
//! through both).

use std::sync::LazyLock;

/// The instruction set chosen for this process, once.
static ARCH: LazyLock<Option<pulp::Arch>> = LazyLock::new(|| {
    let wide = std::env::var_os("GIMBAL_SIMD").is_some_and(|value| value == "avx2");
    wide.then(pulp::Arch::new)
});

/// Runs `work` with the baseline instruction set, or with the widest the CPU
/// offers under `GIMBAL_SIMD=avx2`. `work` is a [`pulp::WithSimd`] rather than a closure:
/// its `with_simd` is `#[inline(always)]` and generic, so each instruction set gets
/// its own copy of the loops (a closure, called from every arm, is compiled once,
/// for the baseline).
#[inline(always)]
pub(crate) fn vectorized<Work: pulp::WithSimd>(work: Work) -> Work::Output {
    match &*ARCH {
        Some(arch) => arch.dispatch(work),
        None => work.with_simd(pulp::Scalar::new()),
    }
}
