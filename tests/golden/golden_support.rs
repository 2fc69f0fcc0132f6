//! Shared by the golden tests: where the golden scenes and images are. The
//! scenes are listed and rendered by the library (`gimbal::scene::GoldenScenes`,
//! `Scene::render_golden`), as `gimbal golden run` does.
#![allow(dead_code)] // each test file uses its own part of this module

use std::path::PathBuf;

use gimbal::golden::NameFilter;
use gimbal::scene::{GOLDEN_SCENES_DIR, GoldenScenes};

/// The crate root (where Cargo.toml is).
pub fn crate_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The folder of golden scenes.
pub fn scene_dir() -> PathBuf {
    crate_root().join(GOLDEN_SCENES_DIR)
}

/// The folder of golden images.
pub fn golden_dir() -> PathBuf {
    crate_root().join("golden")
}

/// Every golden scene, sorted by name.
///
/// # Panics
/// When the folder cannot be read or holds no scene (the suite has nothing to check then).
pub fn golden_scenes() -> GoldenScenes {
    GoldenScenes::list(scene_dir(), &NameFilter::all()).unwrap_or_else(|e| panic!("{e}"))
}

/// `(name, path)` of every golden scene, sorted by name.
pub fn scene_paths() -> Vec<(String, PathBuf)> {
    golden_scenes().paths().to_vec()
}

/// The path of golden scene `name`.
pub fn scene_path(name: &str) -> PathBuf {
    scene_dir().join(format!("{name}.toml"))
}
