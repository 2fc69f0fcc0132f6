//! `gimbal golden`: guard any renderer with golden images.
//!
//! `check` compares a folder of rendered PNGs with a folder of goldens by
//! name and writes the HTML report; `bless --from` copies reviewed images into
//! the golden folder. Neither needs gimbal's own renderer. `run` and `bless`
//! without `--from` render gimbal's own golden scenes (golden_scenes.rs).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use gimbal::atomic_write::write_atomically;
use gimbal::golden::{
    BlessMode, CaseName, CaseOutcome, DEFAULT_REPORT_DIR, DirPairing, GoldenSuite, ImageError,
    refuse_bless_in_ci,
};

use super::diff::{DIFFERENT, ToleranceArgs, trouble};

/// Arguments of `gimbal golden`.
#[derive(Debug, clap::Args)]
pub struct GoldenArgs {
    #[command(subcommand)]
    pub command: GoldenCommand,
}

/// What `gimbal golden` does.
#[derive(Debug, clap::Subcommand)]
pub enum GoldenCommand {
    /// Compare a folder of rendered PNGs with a folder of goldens, by file name.
    Check(CheckArgs),
    /// Write goldens: render gimbal's golden scenes NAME…, or copy reviewed images with --from (refused when CI is set).
    Bless(BlessArgs),
    /// Render gimbal's golden scenes and compare each with its golden (the golden suite from the command line).
    Run(super::golden_scenes::RunArgs),
}

/// Arguments of `gimbal golden check`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Only the top level of each folder is read; NAME.new.png files in GOLDEN_DIR await \
review and are left out. Missing: a golden without an actual image (fails). Extra: an actual image \
without a golden (listed, does not fail).\n\
Exit status: 0 all match and nothing is missing, 1 otherwise, 2 trouble (a folder that does not exist, \
a report that cannot be written).")]
pub struct CheckArgs {
    /// The folder of rendered images.
    #[arg(value_name = "ACTUAL_DIR")]
    pub actual_dir: PathBuf,
    /// The folder of goldens.
    #[arg(value_name = "GOLDEN_DIR")]
    pub golden_dir: PathBuf,
    #[command(flatten)]
    pub tolerance: ToleranceArgs,
    /// Where to write index.html and the expected/actual/diff images.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_REPORT_DIR)]
    pub report: PathBuf,
}

/// Arguments of `gimbal golden bless`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Without --from: renders SCENES/NAME.toml (the frame its [golden] table names) \
and writes TO/NAME.png, e.g. `gimbal golden bless rotate_z shear_xy` after reviewing the report of \
`gimbal golden run`.\n\
With --from: copies FROM/NAME.png to TO/NAME.png atomically, after checking that it decodes. The \
images of a failing `gimbal golden check` are in REPORT/actual/.\n\
Either way a stale TO/NAME.new.png is removed, and nothing is written unless every NAME is found \
and readable (or renders).")]
pub struct BlessArgs {
    /// The folder holding the reviewed images; without it, the golden scenes are rendered.
    #[arg(long, value_name = "ACTUAL_DIR")]
    pub from: Option<PathBuf>,
    /// The golden folder to write into.
    #[arg(long, value_name = "GOLDEN_DIR", default_value = super::golden_scenes::DEFAULT_GOLDENS)]
    pub to: PathBuf,
    /// The folder of golden scenes rendered when --from is not given.
    #[arg(long, value_name = "DIR", default_value = super::golden_scenes::DEFAULT_SCENES, conflicts_with = "from")]
    pub scenes: PathBuf,
    /// Names to bless (with or without `.png`).
    #[arg(value_name = "NAME", required = true)]
    pub names: Vec<String>,
}

/// Runs `gimbal golden`.
pub fn run(args: GoldenArgs) -> anyhow::Result<ExitCode> {
    Ok(match args.command {
        GoldenCommand::Check(args) => check(&args),
        GoldenCommand::Bless(args) => match &args.from {
            Some(from) => bless(from, &args),
            None => super::golden_scenes::bless_rendered(&args.scenes, &args.to, &args.names),
        },
        GoldenCommand::Run(args) => super::golden_scenes::run(&args),
    })
}

fn check(args: &CheckArgs) -> ExitCode {
    let tolerance = match args.tolerance.tolerance() {
        Ok(tolerance) => tolerance,
        Err(error) => return trouble(error),
    };
    let bless = format!(
        "gimbal golden bless --from {} --to {}",
        shell_word(&args.report.join("actual")),
        shell_word(&args.golden_dir)
    );
    let mut suite = GoldenSuite::new(&args.golden_dir, &args.report, BlessMode::Never)
        .with_bless_command(bless)
        .with_title("gimbal golden check");
    let pairing = match suite.check_folder(&args.actual_dir, &tolerance) {
        Ok(pairing) => pairing,
        Err(error) => return trouble(error),
    };
    for warning in &pairing.skipped {
        eprintln!("warning: skipped {warning}");
    }
    if pairing.compared.is_empty() {
        eprintln!("warning: no PNG name is in both folders, so nothing was compared");
    }
    let compared_and_not_passed = suite.outcomes().iter().filter(|(_, outcome)| {
        !outcome.passed() && !matches!(outcome, CaseOutcome::Unrendered { .. } | CaseOutcome::Extra { .. })
    });
    for (name, outcome) in compared_and_not_passed {
        println!("{} {name}: {}", outcome.status().label(), outcome.detail());
    }
    print_lists(args, &pairing);
    let summary_line = suite.summary_line();
    let (report, code) = match suite.finish() {
        Ok(summary) => (summary.report, ExitCode::SUCCESS),
        Err(failure) if !failure.report_errors.is_empty() || failure.report.is_none() => {
            return trouble(format_args!("report: {}", failure.report_errors.join("; ")));
        }
        Err(failure) => {
            if let Some(command) = &failure.how_to_bless {
                println!("to bless after a look at the report: {command}");
            }
            (failure.report.unwrap_or_default(), ExitCode::from(DIFFERENT))
        }
    };
    println!("{summary_line}");
    println!("report: {}", report.display());
    code
}

fn print_lists(args: &CheckArgs, pairing: &DirPairing) {
    let (golden, actual) = (args.golden_dir.display(), args.actual_dir.display());
    for (what, names, (inside, not_in)) in
        [("missing", &pairing.missing, (&golden, &actual)), ("extra", &pairing.extra, (&actual, &golden))]
    {
        if !names.is_empty() {
            println!("{what} (in {inside}, not in {not_in}): {}", names.join(", "));
        }
    }
}

/// Checks every name first, so a typo writes nothing; then copies each file atomically.
fn bless(from: &Path, args: &BlessArgs) -> ExitCode {
    if let Err(error) = refuse_bless_in_ci() {
        return trouble(error);
    }
    let mut reviewed = Vec::new();
    for raw in &args.names {
        match read_reviewed(from, raw) {
            Ok(found) => reviewed.push(found),
            Err(message) => return trouble(message),
        }
    }
    for (name, bytes) in reviewed {
        let target = args.to.join(name.file_name());
        let written = target
            .parent()
            .map_or(Ok(()), std::fs::create_dir_all)
            .map_err(|e| format!("cannot create the folder of {}: {e}", target.display()))
            .and_then(|()| write_atomically(&target, &bytes).map_err(|e| e.to_string()));
        if let Err(message) = written {
            return trouble(message);
        }
        // The review copy is stale now; failing to remove it loses nothing.
        let _ = std::fs::remove_file(args.to.join(name.new_file_name()));
        println!("blessed {}", target.display());
    }
    ExitCode::SUCCESS
}

/// The name and PNG bytes of `FROM/NAME.png`, checked to decode.
fn read_reviewed(from: &Path, raw: &str) -> Result<(CaseName, Vec<u8>), String> {
    let stem = raw.strip_suffix(".png").unwrap_or(raw);
    let name = CaseName::new(stem).map_err(|e| e.to_string())?;
    let source = from.join(name.file_name());
    let bytes = gimbal::input_file::read_limited(&source, gimbal::input_file::MAX_IMAGE_BYTES).map_err(
        |e| match e.kind() {
            std::io::ErrorKind::NotFound => ImageError::Missing { path: source.clone() }.to_string(),
            _ => ImageError::Read { path: source.clone(), source: e }.to_string(),
        },
    )?;
    image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .map_err(|e| ImageError::Decode { path: source.clone(), source: e }.to_string())?;
    Ok((name, bytes))
}

/// A path as one shell word (quoted when it holds anything but safe characters).
pub(super) fn shell_word(path: &Path) -> String {
    let text = path.display().to_string();
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./,=:@%+".contains(c);
    if !text.is_empty() && text.chars().all(safe) {
        text
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}
