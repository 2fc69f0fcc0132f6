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
//! `GIMBAL_SIMD=scalar` in the environment forces the baseline path, so both
//! paths can be run and compared on one machine.

use std::sync::LazyLock;

/// The instruction set chosen for this process, once.
static ARCH: LazyLock<Option<pulp::Arch>> = LazyLock::new(|| {
    let forced_scalar = std::env::var_os("GIMBAL_SIMD").is_some_and(|value| value == "scalar");
    (!forced_scalar).then(pulp::Arch::new)
});

/// Runs `work` with the widest instruction set the CPU offers (unless
/// `GIMBAL_SIMD=scalar`). `work` is a [`pulp::WithSimd`] rather than a closure:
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

/// Whether [`vectorized`] runs with registers of eight f32 lanes (AVX2). The
/// eight-pixel shading paths pay off only then; on the baseline, two SSE2
/// registers per value spill, and the four-pixel paths are faster.
#[inline]
pub(crate) fn eight_lanes() -> bool {
    matches!(&*ARCH, Some(arch) if !matches!(arch, pulp::Arch::Scalar))
}
