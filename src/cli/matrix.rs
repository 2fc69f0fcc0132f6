//! `gimbal matrix`: STUB, the transform helper fills this in.

use std::process::ExitCode;

/// Arguments of `gimbal matrix`.
#[derive(Debug, clap::Args)]
pub struct MatrixArgs {
    /// Ops, applied in the order given.
    pub ops: Vec<String>,
}

pub fn run(args: MatrixArgs) -> anyhow::Result<ExitCode> {
    let _ = args;
    Ok(ExitCode::SUCCESS)
}
