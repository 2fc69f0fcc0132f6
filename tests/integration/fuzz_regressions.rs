//! Every input the fuzzers ever broke gimbal with, replayed without a fuzzer.
//!
//! `tests/data/fuzz/<target>/` holds the minimised inputs (see docs/robustness.md);
//! each runs through the fuzz target's own body, `fuzz/src/lib.rs`, compiled here
//! as a module, so CI replays them without cargo-fuzz or a nightly toolchain. An
//! input passes when it finishes, well within [`BUDGET`], with `Ok` or an error
//! (a bad file must be refused, not crash or hang gimbal).

#[path = "../../fuzz/src/lib.rs"]
mod harness;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The fuzzers allow 1 s per input in a release build; a test build on a loaded
/// CI machine gets five times that before a slow input counts as a hang.
const BUDGET: Duration = Duration::from_secs(5);

type Target = fn(&[u8]) -> Result<(), String>;

fn inputs(target: &str) -> Vec<PathBuf> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz").join(target);
    let Ok(entries) = std::fs::read_dir(&folder) else { return Vec::new() };
    let mut paths: Vec<PathBuf> = entries.map(|e| e.expect("listing saved inputs").path()).collect();
    paths.sort();
    paths
}

/// Replays every saved input of `target`, returning how many there were.
fn replay(target: &str, run: Target) -> usize {
    let paths = inputs(target);
    for path in &paths {
        let bytes = std::fs::read(path).expect("reading a saved input");
        let start = Instant::now();
        let outcome = run(&bytes);
        let elapsed = start.elapsed();
        assert!(elapsed < BUDGET, "{} took {elapsed:?} ({outcome:?})", path.display());
    }
    paths.len()
}

fn asset(path: &str) -> Vec<u8> {
    std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).expect("reading an asset")
}

#[test]
fn obj_inputs() {
    replay("obj", harness::obj);
}

#[test]
fn mtl_inputs() {
    replay("mtl", harness::mtl);
}

#[test]
fn scene_inputs() {
    replay("scene", harness::scene);
}

#[test]
fn op_inputs() {
    replay("op", harness::op);
}

#[test]
fn png_diff_inputs() {
    replay("png_diff", harness::png_diff);
}

/// The harness reaches the renderer: good inputs come back `Ok`, so a fuzz run
/// is not a run of early setup errors.
#[test]
fn good_inputs_pass_through_every_target() {
    assert_eq!(harness::obj(&asset("assets/meshes/letter_f.obj")), Ok(()));
    assert_eq!(harness::mtl(&asset("assets/meshes/airplane.mtl")), Ok(()));
    assert_eq!(harness::mtl(&asset("assets/meshes/textured_cube.mtl")), Ok(()));
    assert_eq!(harness::scene(&asset("assets/scenes/demo.toml")), Ok(()));
    assert_eq!(harness::scene(&asset("assets/scenes/slerp_vs_lerp.toml")), Ok(()));
    assert_eq!(harness::op(b"rotate-x 30deg\ntranslate 1 2 3\nquat 0 0 0 1"), Ok(()));
    let png = asset("golden/hierarchy.png");
    let mut pair = vec![0, 1];
    pair.extend((png.len() as u32).to_le_bytes());
    pair.extend(&png);
    pair.extend(&png);
    assert_eq!(harness::png_diff(&pair), Ok(()));
}

/// Bad inputs come back as errors that say what is wrong, not as panics.
#[test]
fn bad_inputs_are_refused_with_a_reason() {
    let error = harness::obj(b"v 0 0 0\nf 1 2 3\n").unwrap_err();
    assert!(error.contains("mesh.obj:2: vertex index 2 is out of range"), "{error}");
    let error = harness::scene(b"[output]\nsize = [0, 10]\n").unwrap_err();
    assert!(error.contains("scene.toml:2:8: image size 0×10"), "{error}");
    let error = harness::op(b"rotate-x 30").unwrap_err();
    assert!(error.contains("rotate-x"), "{error}");
    let error = harness::png_diff(&[0, 0, 3, 0, 0, 0, b'P', b'N', b'G']).unwrap_err();
    assert!(error.contains("expected.png is not a readable PNG"), "{error}");
}

/// Recomputing chunk CRCs leaves a valid PNG as it is and repairs a corrupted one.
#[test]
fn crc_fix_up_repairs_only_checksums() {
    let png = asset("golden/hierarchy.png");
    assert_eq!(harness::with_fixed_crcs(&png), png);
    let mut broken = png.clone();
    broken[29] ^= 0xff; // the IHDR chunk's CRC
    assert_ne!(broken, png);
    assert_eq!(harness::with_fixed_crcs(&broken), png);
    assert_eq!(harness::with_fixed_crcs(b"not a png"), b"not a png".to_vec());
}
