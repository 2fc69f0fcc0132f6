//! Fuzz target `png_diff`: see [`gimbal_fuzz::png_diff`] for the code path it drives.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = gimbal_fuzz::png_diff(data);
});
