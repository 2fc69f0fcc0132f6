//! Argument parsing and dispatch. Each subcommand lives in its own file.

mod bench;
mod bench_memory;
mod check;
mod diff;
mod figure;
mod figure_flags;
mod golden;
mod golden_scenes;
mod matrix;
mod render;
mod render_outputs;
mod values;
mod vector_out;
mod view;

use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

/// gimbal: a CPU software rasterizer that proves every transformation with golden images.
#[derive(Debug, Parser)]
#[command(name = "gimbal", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Render a mesh (.obj) or a scene (.toml) to PNG; animated scenes to frames, GIF, APNG or a sheet.
    Render(render::RenderArgs),
    /// Time frames of one mesh (clear and draw, no file I/O): median, min, max milliseconds.
    Bench(bench::BenchArgs),
    /// Compose transform ops and print the 4×4 matrix, row by row.
    Matrix(matrix::MatrixArgs),
    /// Validate scene files without rendering (exit 0 ok, 1 invalid, 2 bad command line).
    Check(check::CheckArgs),
    /// Compare two PNGs: differing pixels, PSNR; exit 0 same, 1 different, 2 trouble.
    Diff(diff::DiffArgs),
    /// Check a folder of images against goldens, or bless reviewed images.
    Golden(golden::GoldenArgs),
    /// Slide figures: `list` the presets, render one by NAME, or `all` into a gallery folder.
    Figure(figure::FigureArgs),
}

/// Parses the command line and runs the subcommand.
pub fn run() -> anyhow::Result<ExitCode> {
    let matches = Cli::command().get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|error| error.exit());
    match cli.command {
        Command::Render(args) => {
            let render_matches = matches.subcommand_matches("render").unwrap_or(&matches);
            render::run(args, render_matches)
        }
        Command::Bench(args) => bench::run(args),
        Command::Matrix(args) => matrix::run(args),
        Command::Check(args) => check::run(args),
        Command::Diff(args) => diff::run(args),
        Command::Golden(args) => golden::run(args),
        Command::Figure(args) => figure::run(args),
    }
}
