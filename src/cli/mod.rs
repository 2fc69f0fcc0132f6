//! Argument parsing and dispatch. Each subcommand lives in its own file.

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
}

/// Parses the command line and runs the subcommand.
pub fn run() -> anyhow::Result<ExitCode> {
    let cli = Cli::parse();
    match cli.command {
        Command::Matrix(args) => matrix::run(args),
    }
}
