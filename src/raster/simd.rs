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
//! The baseline is the default: on the 2-core Xeon the benchmarks run on, the AVX2
//! copies execute fewer instructions but take 5–12 % longer per frame (Phong sphere
//! 1920×1080, one thread: 30.2–31.1 ms against 27.1–27.3 ms; bumpy_1m unlit 145–151
//! against 138–139 ms), so they are opt-in: `GIMBAL_SIMD=avx2` in the environment
//! runs them where the CPU has AVX2. Both paths give the same bytes (a test renders
//! every shading mode through both).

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

/// Whether [`vectorized`] runs with registers of eight f32 lanes (AVX2). The
/// eight-pixel shading paths pay off only then; on the baseline, two SSE2
/// registers per value spill, and the four-pixel paths are faster.
#[inline]
pub(crate) fn eight_lanes() -> bool {
    matches!(&*ARCH, Some(arch) if !matches!(arch, pulp::Arch::Scalar))
}
