//! Fuzz target `op`: see [`gimbal_fuzz::op`] for the code path it drives.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = gimbal_fuzz::op(data);
});
