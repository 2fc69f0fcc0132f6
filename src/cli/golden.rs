//! `gimbal golden`: guard any renderer with golden images.
//!
//! `check` compares a folder of rendered PNGs with a folder of goldens by
//! name and writes the HTML report; `bless --from` copies reviewed images into
//! the golden folder. Neither needs gimbal's own renderer. `run` and `bless`
//! without `--from` render gimbal's own golden scenes (golden_scenes.rs).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use gimbal::atomic_write::write_atomically;
use gimbal::golden::bless::ci_is_set;
use gimbal::golden::{
    CaseFigures, CaseName, CaseStatus, DirPairing, ImageError, Report, ReportCase, Tolerance, compare,
    diff_image, load_png, pair_dirs,
};
use gimbal::output_plan::same_file;
use image::RgbaImage;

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
    #[arg(long, value_name = "DIR", default_value = "golden-report")]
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
    if let Some(message) = report_over_inputs(args) {
        return trouble(message);
    }
    let pairing = match pair_dirs(&args.actual_dir, &args.golden_dir) {
        Ok(pairing) => pairing,
        Err(error) => return trouble(error),
    };
    let tolerance = match args.tolerance.tolerance() {
        Ok(tolerance) => tolerance,
        Err(error) => return trouble(error),
    };
    let actual_copies = args.report.join("actual");
    let mut report = Report::new(&args.report).with_bless_command(format!(
        "gimbal golden bless --from {} --to {} {{name}}",
        shell_word(&actual_copies),
        shell_word(&args.golden_dir)
    ));
    for warning in &pairing.skipped {
        eprintln!("warning: skipped {warning}");
    }
    if pairing.compared.is_empty() {
        eprintln!("warning: no PNG name is in both folders, so nothing was compared");
    }
    let added = add_compared(&mut report, &pairing, &tolerance)
        .and_then(|()| add_unpaired(&mut report, args, &pairing));
    let index = match added.and_then(|()| report.write_index("gimbal golden check")) {
        Ok(index) => index,
        Err(error) => return trouble(format_args!("report: {error}")),
    };
    print_lists(args, &pairing);
    println!("{}", report.summary_line());
    println!("report: {}", index.display());
    if report.has_failures() { ExitCode::from(DIFFERENT) } else { ExitCode::SUCCESS }
}

/// The report's folders (REPORT and its expected/, actual/ and diff/) must not
/// be either folder under comparison: the report's copies would overwrite them.
fn report_over_inputs(args: &CheckArgs) -> Option<String> {
    let report_dirs = ["", "expected", "actual", "diff"].map(|sub| args.report.join(sub));
    for (what, input) in [("ACTUAL_DIR", &args.actual_dir), ("GOLDEN_DIR", &args.golden_dir)] {
        if let Some(dir) = report_dirs.iter().find(|dir| same_file(dir, input)) {
            return Some(format!(
                "--report {} would write into {} ({what}): refusing to overwrite the images under comparison; pick another report folder",
                args.report.display(),
                dir.display()
            ));
        }
    }
    None
}

/// Compares every pair and adds it to the report, printing the ones that did not pass.
fn add_compared(
    report: &mut Report,
    pairing: &DirPairing,
    tolerance: &Tolerance,
) -> Result<(), gimbal::golden::ReportError> {
    for pair in &pairing.compared {
        let loaded = load_png(&pair.golden).and_then(|golden| Ok((golden, load_png(&pair.actual)?)));
        let (golden, actual) = match loaded {
            Ok(images) => images,
            Err(error) => {
                println!("{} {}: {error}", CaseStatus::Trouble.label(), pair.name);
                report.add(&case(&pair.name, CaseStatus::Trouble, error.to_string(), None, None, None))?;
                continue;
            }
        };
        let (status, detail, diff, figures) = match compare(&golden, &actual, tolerance) {
            Ok(stats) if stats.pass => (CaseStatus::Passed, stats.summary_line(), None, None),
            Ok(stats) => (
                CaseStatus::Failed,
                stats.summary_line(),
                diff_image(&golden, &actual, tolerance).ok(),
                Some(CaseFigures::of(&stats, tolerance)),
            ),
            Err(mismatch) => (CaseStatus::Failed, mismatch.to_string(), None, None),
        };
        if status != CaseStatus::Passed {
            println!("{} {}: {detail}", status.label(), pair.name);
        }
        let case = case(&pair.name, status, detail, Some(&golden), Some(&actual), diff.as_ref());
        report.add_with_figures(&case, figures)?;
    }
    Ok(())
}

/// Adds the missing and extra files, with whatever image each has, for review.
fn add_unpaired(
    report: &mut Report,
    args: &CheckArgs,
    pairing: &DirPairing,
) -> Result<(), gimbal::golden::ReportError> {
    for name in &pairing.missing {
        let golden = load_png(&args.golden_dir.join(format!("{name}.png"))).ok();
        let detail = format!("in {} but not in {}", args.golden_dir.display(), args.actual_dir.display());
        report.add(&case(name, CaseStatus::Missing, detail, golden.as_ref(), None, None))?;
    }
    for name in &pairing.extra {
        let actual = load_png(&args.actual_dir.join(format!("{name}.png"))).ok();
        let detail = format!("in {} but not in {}", args.actual_dir.display(), args.golden_dir.display());
        report.add(&case(name, CaseStatus::Extra, detail, None, actual.as_ref(), None))?;
    }
    Ok(())
}

fn case<'a>(
    name: &'a str,
    status: CaseStatus,
    detail: String,
    expected: Option<&'a RgbaImage>,
    actual: Option<&'a RgbaImage>,
    diff: Option<&'a RgbaImage>,
) -> ReportCase<'a> {
    ReportCase { name, status, detail, expected, actual, diff }
}

fn print_lists(args: &CheckArgs, pairing: &DirPairing) {
    if !pairing.missing.is_empty() {
        println!(
            "missing (in {}, not in {}): {}",
            args.golden_dir.display(),
            args.actual_dir.display(),
            pairing.missing.join(", ")
        );
    }
    if !pairing.extra.is_empty() {
        println!(
            "extra (in {}, not in {}): {}",
            args.actual_dir.display(),
            args.golden_dir.display(),
            pairing.extra.join(", ")
        );
    }
}

/// Checks every name first, so a typo writes nothing; then copies each file atomically.
fn bless(from: &Path, args: &BlessArgs) -> ExitCode {
    if ci_is_set(std::env::var("CI").ok().as_deref()) {
        return trouble("refusing to bless goldens in CI (the CI environment variable is set)");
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
fn shell_word(path: &Path) -> String {
    let text = path.display().to_string();
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./,=:@%+".contains(c);
    if !text.is_empty() && text.chars().all(safe) {
        text
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}
