//! Fuzz target `scene`: see [`gimbal_fuzz::scene`] for the code path it drives.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = gimbal_fuzz::scene(data);
});
