//! Golden scenes: a folder of `NAME.toml` files, each rendered at the frame
//! its `[golden]` table names and checked against `NAME.png` with the
//! table's tolerance. The runner is [`GoldenSuite`]; this is what feeds it
//! scenes, for `cargo test --test golden`, `gimbal golden run` and `bless`.

use std::path::PathBuf;

use tiny_skia::Pixmap;

use super::{Scene, SceneError};
use crate::golden::{GoldenSuite, NameFilter, Tolerance};

/// Where gimbal keeps its golden scenes, relative to the crate root.
pub const GOLDEN_SCENES_DIR: &str = "assets/scenes/golden";

/// The golden scenes could not be listed, or none was selected.
#[derive(Debug, thiserror::Error)]
pub enum GoldenScenesError {
    /// The folder could not be read.
    #[error("cannot read the scene folder {}: {source}", dir.display())]
    Read {
        /// The folder.
        dir: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// No `NAME.toml` in the folder matches the filter.
    #[error("no scene in {} matches `{filter}`", dir.display())]
    NoneSelected {
        /// The folder.
        dir: PathBuf,
        /// The filter that selected nothing.
        filter: NameFilter,
    },
    /// The folder holds no `NAME.toml` at all.
    #[error("no scene (NAME.toml) in {}", dir.display())]
    Empty {
        /// The folder.
        dir: PathBuf,
    },
}

/// The golden scenes of one folder that a filter selects, sorted by name.
///
/// ```
/// use gimbal::golden::{BlessMode, GoldenSuite, NameFilter};
/// use gimbal::scene::GoldenScenes;
///
/// let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
/// let scenes = GoldenScenes::list(root.join("assets/scenes/golden"), &NameFilter::parse("rotate_z")).unwrap();
/// assert_eq!(scenes.names().collect::<Vec<_>>(), ["rotate_z"]);
/// let report = tempfile::tempdir().unwrap();
/// let mut suite = GoldenSuite::new(root.join("golden"), report.path(), BlessMode::Never);
/// scenes.check_all(&mut suite);
/// assert_eq!(suite.finish().unwrap().passed, ["rotate_z"]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GoldenScenes {
    scenes: Vec<(String, PathBuf)>,
}

impl GoldenScenes {
    /// Every `NAME.toml` directly in `dir` whose name `filter` selects; an
    /// error when the folder cannot be read or nothing is selected.
    pub fn list(dir: impl Into<PathBuf>, filter: &NameFilter) -> Result<Self, GoldenScenesError> {
        let dir = dir.into();
        let entries =
            std::fs::read_dir(&dir).map_err(|source| GoldenScenesError::Read { dir: dir.clone(), source })?;
        let mut all: Vec<(String, PathBuf)> = entries
            .filter_map(|entry| entry.ok().map(|e| e.path()))
            .filter(|path| path.extension().is_some_and(|ext| ext == "toml"))
            .filter_map(|path| Some((path.file_stem()?.to_str()?.to_string(), path)))
            .collect();
        all.retain(|(name, _)| filter.selects(name));
        match all.is_empty() {
            true if *filter == NameFilter::all() => Err(GoldenScenesError::Empty { dir }),
            true => Err(GoldenScenesError::NoneSelected { dir, filter: filter.clone() }),
            false => {
                all.sort();
                Ok(Self { scenes: all })
            }
        }
    }

    /// The names, sorted.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.scenes.iter().map(|(name, _)| name.as_str())
    }

    /// `(name, path)` of each scene, sorted by name.
    pub fn paths(&self) -> &[(String, PathBuf)] {
        &self.scenes
    }

    /// How many scenes were selected (never 0).
    pub fn len(&self) -> usize {
        self.scenes.len()
    }

    /// Always false: [`GoldenScenes::list`] refuses an empty selection.
    pub fn is_empty(&self) -> bool {
        self.scenes.is_empty()
    }

    /// Loads, renders and checks every scene with `suite`, each with its own
    /// tolerance. A scene that does not load or render still goes through the
    /// suite, so its failure is named with the others and shown in the report.
    pub fn check_all(&self, suite: &mut GoldenSuite) {
        for (name, path) in &self.scenes {
            match Scene::load(path) {
                Ok(scene) => {
                    suite.check_rendered(name, &scene.golden().tolerance(), |_| scene.render_golden())
                }
                Err(error) => suite.check_rendered(name, &Tolerance::EXACT, |_| Err::<Pixmap, _>(error)),
            };
        }
    }
}

impl Scene {
    /// Renders the frame the scene's `[golden]` table names: the image its golden shows.
    pub fn render_golden(&self) -> Result<Pixmap, SceneError> {
        self.render(self.golden().frame).map(|rendered| rendered.color)
    }
}
