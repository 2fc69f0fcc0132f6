//! `gimbal check SCENE.toml...`: validate scene files without rendering.

use std::path::PathBuf;
use std::process::ExitCode;

use gimbal::scene::Scene;

/// Arguments of `gimbal check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Scene files to validate (TOML). Meshes are loaded and checked too.
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
}

/// Validates every scene, printing one line per file; exit 1 if any is invalid.
pub fn run(args: CheckArgs) -> anyhow::Result<ExitCode> {
    let mut failed = 0usize;
    for path in &args.scenes {
        match Scene::load(path) {
            Ok(scene) => println!(
                "ok: {} ({} object(s), {} frame(s))",
                path.display(),
                scene.objects().len(),
                scene.frame_count()
            ),
            Err(error) => {
                eprintln!("error: {error}");
                failed += 1;
            }
        }
    }
    Ok(if failed == 0 { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}
