//! Fuzz target `mtl`: see [`gimbal_fuzz::mtl`] for the code path it drives.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = gimbal_fuzz::mtl(data);
});
