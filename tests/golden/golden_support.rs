//! Shared by the golden tests: where the golden scenes and images are, and
//! how a golden scene is rendered (the frame its `[golden]` table names).
#![allow(dead_code)] // each test file uses its own part of this module

use std::path::{Path, PathBuf};

use gimbal::scene::Scene;
use tiny_skia::Pixmap;

/// The crate root (where Cargo.toml is).
pub fn crate_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The folder of golden scenes.
pub fn scene_dir() -> PathBuf {
    crate_root().join("assets/scenes/golden")
}

/// The folder of golden images.
pub fn golden_dir() -> PathBuf {
    crate_root().join("golden")
}

/// `(name, path)` of every `*.toml` in assets/scenes/golden/, sorted by name.
///
/// # Panics
/// When the folder cannot be read (the suite has nothing to check then).
pub fn scene_paths() -> Vec<(String, PathBuf)> {
    let dir = scene_dir();
    let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()));
    let mut scenes: Vec<(String, PathBuf)> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.extension().is_some_and(|ext| ext == "toml"))
        .filter_map(|path| Some((path.file_stem()?.to_str()?.to_string(), path)))
        .collect();
    scenes.sort();
    scenes
}

/// The path of golden scene `name`.
pub fn scene_path(name: &str) -> PathBuf {
    scene_dir().join(format!("{name}.toml"))
}

/// Loads a scene, the error as text.
pub fn load_scene(path: &Path) -> Result<Scene, String> {
    Scene::load(path).map_err(|e| e.to_string())
}

/// The tolerance the scene's `[golden]` table asks for; a tolerance without
/// its reason cannot load, so reaching here means it has one.
pub fn tolerance_of(scene: &Scene) -> Result<gimbal::golden::Tolerance, String> {
    let settings = scene.golden();
    if !settings.is_exact() && settings.reason.as_deref().is_none_or(str::is_empty) {
        return Err(format!("{}: a golden tolerance without a reason", scene.path().display()));
    }
    Ok(settings.tolerance())
}

/// Renders the frame the scene's `[golden]` table names.
pub fn render_golden(scene: &Scene) -> Result<Pixmap, String> {
    scene.render(scene.golden().frame).map(|rendered| rendered.color).map_err(|e| e.to_string())
}
