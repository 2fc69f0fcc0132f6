//! `gimbal golden run` and `gimbal golden bless NAME…` without `--from`: the
//! golden suite driven from the command line, rendering gimbal's own golden
//! scenes (assets/scenes/golden/NAME.toml) with the library, exactly as
//! `cargo test --test golden` does.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use gimbal::golden::bless::ci_is_set;
use gimbal::golden::{BlessMode, CaseName, GoldenSuite, bless, straight_rgba_from_pixmap};
use gimbal::scene::Scene;

use super::diff::{DIFFERENT, trouble};

/// Where gimbal keeps its golden scenes, relative to the working directory.
pub const DEFAULT_SCENES: &str = "assets/scenes/golden";
/// Where gimbal keeps its goldens, relative to the working directory.
pub const DEFAULT_GOLDENS: &str = "golden";

/// Arguments of `gimbal golden run`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Renders every SCENES/NAME.toml (the frame its [golden] table names) and compares \
it with GOLDEN_DIR/NAME.png using the scene's own tolerance, as `cargo test --test golden` does. A \
missing golden is written as NAME.new.png for review. Nothing is blessed.\n\
Exit status: 0 every golden matches, 1 otherwise, 2 trouble (no such folder, no scene matches FILTER).")]
pub struct RunArgs {
    /// Only scenes whose name is FILTER, or starts with it when it ends in `*` (`euler_*`).
    #[arg(value_name = "FILTER")]
    pub filter: Option<String>,
    /// The folder of golden scenes.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_SCENES)]
    pub scenes: PathBuf,
    /// The folder of goldens.
    #[arg(long, value_name = "GOLDEN_DIR", default_value = DEFAULT_GOLDENS)]
    pub golden: PathBuf,
    /// Where to write index.html and the expected/actual/diff images.
    #[arg(long, value_name = "DIR", default_value = "target/golden-report")]
    pub report: PathBuf,
}

/// `(name, path)` of the scenes in `dir` whose names `filter` selects, sorted.
fn scenes(dir: &Path, filter: &BlessMode) -> Result<Vec<(String, PathBuf)>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read the scene folder {}: {e}", dir.display()))?;
    let mut found: Vec<(String, PathBuf)> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.extension().is_some_and(|ext| ext == "toml"))
        .filter_map(|path| Some((path.file_stem()?.to_str()?.to_string(), path)))
        .filter(|(name, _)| filter.selects(name))
        .collect();
    found.sort();
    Ok(found)
}

/// Renders the frame the scene's `[golden]` table names.
fn render(path: &Path) -> Result<(Scene, tiny_skia::Pixmap), String> {
    let scene = Scene::load(path).map_err(|e| e.to_string())?;
    let pixmap = scene.render(scene.golden().frame).map_err(|e| e.to_string())?.color;
    Ok((scene, pixmap))
}

/// Runs `gimbal golden run`.
pub fn run(args: &RunArgs) -> ExitCode {
    let filter = args.filter.as_ref().map_or(BlessMode::All, |f| BlessMode::Matching(vec![f.clone()]));
    let found = match scenes(&args.scenes, &filter) {
        Ok(found) if found.is_empty() => {
            return trouble(match &args.filter {
                Some(filter) => format!("no scene in {} matches `{filter}`", args.scenes.display()),
                None => format!("no scene (NAME.toml) in {}", args.scenes.display()),
            });
        }
        Ok(found) => found,
        Err(message) => return trouble(message),
    };
    let mut suite = GoldenSuite::new(&args.golden, &args.report, BlessMode::Never);
    for (name, path) in &found {
        match render(path) {
            Ok((scene, pixmap)) => suite.check_pixmap(name, &pixmap, &scene.golden().tolerance()),
            Err(message) => suite.check_rendered(name, &gimbal::golden::Tolerance::EXACT, |_| {
                Err::<tiny_skia::Pixmap, _>(message)
            }),
        };
    }
    match suite.finish() {
        Ok(summary) => {
            println!("{} golden(s) match; report: {}", summary.passed.len(), summary.report.display());
            ExitCode::SUCCESS
        }
        Err(failure) => {
            println!("{failure}");
            ExitCode::from(DIFFERENT)
        }
    }
}

/// `gimbal golden bless NAME…` without `--from`: renders each named golden
/// scene and writes GOLDEN_DIR/NAME.png. Every name is rendered before any
/// file is written, so a typo or a broken scene writes nothing.
pub fn bless_rendered(scenes_dir: &Path, golden_dir: &Path, names: &[String]) -> ExitCode {
    if ci_is_set(std::env::var("CI").ok().as_deref()) {
        return trouble("refusing to bless goldens in CI (the CI environment variable is set)");
    }
    let mut rendered = Vec::new();
    for raw in names {
        let stem = raw.strip_suffix(".png").unwrap_or(raw);
        let name = match CaseName::new(stem) {
            Ok(name) => name,
            Err(error) => return trouble(error),
        };
        let path = scenes_dir.join(format!("{stem}.toml"));
        if !path.exists() {
            return trouble(format!("no golden scene {} for `{stem}`", path.display()));
        }
        match render(&path) {
            Ok((_, pixmap)) => rendered.push((name, straight_rgba_from_pixmap(&pixmap))),
            Err(message) => return trouble(message),
        }
    }
    for (name, image) in rendered {
        match bless(golden_dir, &name, &image) {
            Ok(written) => println!("blessed {}", written.display()),
            Err(error) => return trouble(error),
        }
    }
    ExitCode::SUCCESS
}
