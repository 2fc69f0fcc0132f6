//! gimbal's benchmarks live in `diff.rs` and `raster.rs` beside this file;
//! this library is empty. The package exists so that `cargo test` in the
//! repository root never compiles criterion: run them with `cargo bench`
//! (both) or `cargo bench --bench raster` from the root.
