//! A figure preset: a scene file under assets/scenes/figures/ whose file name
//! is the figure's name and whose `description` says what it shows.

use std::path::{Path, PathBuf};

use super::error::FigureError;
use crate::scene::Scene;

/// Where gimbal keeps its figure presets, relative to the checkout (the working directory of the CLI).
pub const DEFAULT_FIGURES_DIR: &str = "assets/scenes/figures";

/// One figure preset, loaded and validated.
#[derive(Debug, Clone)]
pub struct Preset {
    name: String,
    description: String,
    scene: Scene,
}

impl Preset {
    /// Loads the preset at `path`; its name is the file stem.
    pub fn load(path: &Path) -> Result<Self, FigureError> {
        let name = figure_name(path).ok_or_else(|| FigureError::BadName { path: path.to_path_buf() })?;
        let scene = Scene::load(path)?;
        let description = scene
            .description()
            .ok_or_else(|| FigureError::NoDescription { path: path.to_path_buf() })?
            .to_string();
        Ok(Self { name, description, scene })
    }

    /// The name `gimbal figure NAME` takes.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The one-line description from the scene file.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The scene file.
    pub fn path(&self) -> &Path {
        self.scene.path()
    }

    /// The scene, as the file says (slide size, light theme).
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Whether the figure is an animation (the gallery shows its contact sheet).
    pub fn is_animated(&self) -> bool {
        self.scene.frame_count() > 1
    }
}

/// The figure name of a preset file: its stem, when that is lowercase ASCII letters, digits and `_`.
fn figure_name(path: &Path) -> Option<String> {
    let stem = path.file_stem()?.to_str()?;
    let valid = !stem.is_empty()
        && stem.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        && !matches!(stem, "list" | "all");
    valid.then(|| stem.to_string())
}

/// The `*.toml` files in `dir`, sorted by name.
pub fn preset_paths(dir: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let entries =
        std::fs::read_dir(dir).map_err(|source| FigureError::ReadDir { dir: dir.to_path_buf(), source })?;
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.extension().is_some_and(|ext| ext == "toml"))
        .collect();
    paths.sort();
    if paths.is_empty() {
        return Err(FigureError::Empty { dir: dir.to_path_buf() });
    }
    Ok(paths)
}

/// Every preset in `dir`, sorted by name; the first that does not load is the error.
pub fn load_presets(dir: &Path) -> Result<Vec<Preset>, FigureError> {
    preset_paths(dir)?.iter().map(|path| Preset::load(path)).collect()
}

/// The preset `name` in `dir`, or an error suggesting the nearest name.
pub fn find_preset(dir: &Path, name: &str) -> Result<Preset, FigureError> {
    let paths = preset_paths(dir)?;
    if let Some(path) = paths.iter().find(|path| path.file_stem().is_some_and(|stem| stem == name)) {
        return Preset::load(path);
    }
    let names: Vec<String> = paths.iter().filter_map(|path| figure_name(path)).collect();
    Err(FigureError::UnknownName { name: name.to_string(), suggestion: nearest(name, &names) })
}

/// `", did you mean `x`?"` when a name is close to `word`, else nothing.
fn nearest(word: &str, names: &[String]) -> String {
    names
        .iter()
        .map(|name| (strsim::damerau_levenshtein(word, name), name))
        .filter(|(distance, name)| *distance <= (name.len() / 3).max(2))
        .min()
        .map_or_else(String::new, |(_, name)| format!(", did you mean `{name}`?"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_names_are_command_line_words() {
        assert_eq!(figure_name(Path::new("a/shear_2.toml")).as_deref(), Some("shear_2"));
        assert_eq!(figure_name(Path::new("a/Shear.toml")), None);
        assert_eq!(figure_name(Path::new("a/my figure.toml")), None);
        assert_eq!(figure_name(Path::new("a/list.toml")), None, "`list` is the subcommand");
    }

    #[test]
    fn a_near_name_is_suggested() {
        let names = vec!["translation".to_string(), "shear".to_string()];
        assert_eq!(nearest("translaton", &names), ", did you mean `translation`?");
        assert_eq!(nearest("zzzzzzzzzz", &names), "");
    }
}
