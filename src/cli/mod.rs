//! Argument parsing and dispatch. Each subcommand lives in its own file.

mod diff;
mod golden;
mod golden_scenes;
mod check;
mod matrix;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// gimbal: a CPU software rasterizer that proves every transformation with golden images.
#[derive(Debug, Parser)]
#[command(name = "gimbal", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Compose transform ops and print the 4×4 matrix, row by row.
    Matrix(matrix::MatrixArgs),
    /// Compare two PNGs: differing pixels, PSNR; exit 0 same, 1 different, 2 trouble.
    Diff(diff::DiffArgs),
    /// Check a folder of images against goldens, or bless reviewed images.
    Golden(golden::GoldenArgs),
    /// Validate scene files without rendering (exit 0 ok, 1 invalid, 2 bad command line).
    Check(check::CheckArgs),
}

/// Parses the command line and runs the subcommand.
pub fn run() -> anyhow::Result<ExitCode> {
    let cli = Cli::parse();
    match cli.command {
        Command::Matrix(args) => matrix::run(args),
        Command::Diff(args) => diff::run(args),
        Command::Golden(args) => golden::run(args),
        Command::Check(args) => check::run(args),
    }
}
