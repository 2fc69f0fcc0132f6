//! Fuzz target `obj`: see [`gimbal_fuzz::obj`] for the code path it drives.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = gimbal_fuzz::obj(data);
});
