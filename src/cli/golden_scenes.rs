//! `gimbal golden run` and `gimbal golden bless NAME…` without `--from`: the
//! golden suite driven from the command line, rendering gimbal's own golden
//! scenes (assets/scenes/golden/NAME.toml) with the library, exactly as
//! `cargo test --test golden` does.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use gimbal::golden::{
    BlessMode, CaseName, DEFAULT_REPORT_DIR, GoldenSuite, NameFilter, bless, refuse_bless_in_ci,
    straight_rgba_from_pixmap,
};
use gimbal::scene::{GOLDEN_SCENES_DIR, GoldenScenes, Scene};

use super::diff::{DIFFERENT, trouble};
use super::golden::shell_word;

/// Where gimbal keeps its golden scenes, relative to the working directory.
pub const DEFAULT_SCENES: &str = GOLDEN_SCENES_DIR;
/// Where gimbal keeps its goldens, relative to the working directory.
pub const DEFAULT_GOLDENS: &str = "golden";

/// Arguments of `gimbal golden run`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Renders every SCENES/NAME.toml (the frame its [golden] table names) and compares \
it with GOLDEN_DIR/NAME.png using the scene's own tolerance, as `cargo test --test golden` does. A \
missing golden is written as NAME.new.png for review. Nothing is blessed: a failing run prints the \
`gimbal golden bless` command that blesses its cases after review.\n\
Exit status: 0 every golden matches, 1 otherwise, 2 trouble (no such folder, no scene matches FILTER).")]
pub struct RunArgs {
    /// Only scenes whose name is FILTER, or starts with it when it ends in `*` (`euler_*`);
    /// a comma-separated list selects every name any of its patterns selects.
    #[arg(value_name = "FILTER")]
    pub filter: Option<String>,
    /// The folder of golden scenes.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_SCENES)]
    pub scenes: PathBuf,
    /// The folder of goldens.
    #[arg(long, value_name = "GOLDEN_DIR", default_value = DEFAULT_GOLDENS)]
    pub golden: PathBuf,
    /// Where to write index.html and the expected/actual/diff images.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_REPORT_DIR)]
    pub report: PathBuf,
}

/// Runs `gimbal golden run`.
pub fn run(args: &RunArgs) -> ExitCode {
    let filter = args.filter.as_deref().map_or_else(NameFilter::all, NameFilter::parse);
    let scenes = match GoldenScenes::list(&args.scenes, &filter) {
        Ok(scenes) => scenes,
        Err(error) => return trouble(error),
    };
    let mut suite = GoldenSuite::new(&args.golden, &args.report, BlessMode::Never)
        .with_bless_command(bless_command(&args.scenes, &args.golden));
    scenes.check_all(&mut suite);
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

/// `gimbal golden bless` with the folders of this run where they are not the defaults.
fn bless_command(scenes: &Path, golden: &Path) -> String {
    let mut command = String::from("gimbal golden bless");
    if scenes != Path::new(DEFAULT_SCENES) {
        command += &format!(" --scenes {}", shell_word(scenes));
    }
    if golden != Path::new(DEFAULT_GOLDENS) {
        command += &format!(" --to {}", shell_word(golden));
    }
    command
}

/// `gimbal golden bless NAME…` without `--from`: renders each named golden
/// scene and writes GOLDEN_DIR/NAME.png. Every name is rendered before any
/// file is written, so a typo or a broken scene writes nothing.
pub fn bless_rendered(scenes_dir: &Path, golden_dir: &Path, names: &[String]) -> ExitCode {
    if let Err(error) = refuse_bless_in_ci() {
        return trouble(error);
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
        match Scene::load(&path).and_then(|scene| scene.render_golden()) {
            Ok(pixmap) => rendered.push((name, straight_rgba_from_pixmap(&pixmap))),
            Err(error) => return trouble(error),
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
