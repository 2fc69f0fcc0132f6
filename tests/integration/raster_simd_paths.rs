//! The vectorised per-sample loops (AVX2 where the CPU has it, asked for with
//! `GIMBAL_SIMD=avx2`) and the baseline path (`GIMBAL_SIMD=baseline`) give the same
//! bytes: every shading mode, every sample count, one and two threads, through the
//! real binary. Each path is named explicitly, so the test holds whichever is the
//! default; the default itself (the baseline visibility pass with the eight-lane
//! Phong resolve where the CPU has AVX2) is compared too where it differs.

use std::path::Path;
use std::process::Command;

fn asset(relative: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative).display().to_string()
}

/// Renders `args` into `dir/name` (colour and depth), on the baseline path (`scalar`)
/// or the AVX2 one, and returns the two files' bytes.
fn render(dir: &Path, name: &str, args: &[&str], scalar: bool) -> (Vec<u8>, Vec<u8>) {
    render_with(dir, name, args, Some(if scalar { "baseline" } else { "avx2" }))
}

/// [`render`] with `GIMBAL_SIMD` set to `simd`, or unset (the default) for `None`.
fn render_with(dir: &Path, name: &str, args: &[&str], simd: Option<&str>) -> (Vec<u8>, Vec<u8>) {
    let color = dir.join(format!("{name}.png"));
    let depth = dir.join(format!("{name}.depth.png"));
    let mut command = Command::new(env!("CARGO_BIN_EXE_gimbal"));
    command.arg("render").args(args).arg("-o").arg(&color).arg("--depth-out").arg(&depth);
    match simd {
        Some(value) => command.env("GIMBAL_SIMD", value),
        None => command.env_remove("GIMBAL_SIMD"),
    };
    let output = command.output().expect("the gimbal binary runs");
    assert!(output.status.success(), "{args:?}: {}", String::from_utf8_lossy(&output.stderr));
    (std::fs::read(&color).unwrap(), std::fs::read(&depth).unwrap())
}

#[test]
fn the_vectorised_and_the_scalar_path_give_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let meshes =
        ["assets/meshes/uv_sphere.obj", "assets/meshes/torus.obj", "assets/meshes/textured_cube.obj"];
    let mut cases = 0;
    for mesh in meshes.map(asset) {
        for shading in ["unlit", "flat", "gouraud", "phong", "normals"] {
            for (ssaa, threads) in [("1", "1"), ("4", "2"), ("16", "1")] {
                let args = [
                    mesh.as_str(),
                    "--size",
                    "203x117",
                    "--shading",
                    shading,
                    "--ssaa",
                    ssaa,
                    "--threads",
                    threads,
                    "--cull",
                    "none",
                ];
                let name = format!("case{cases}");
                let vectorised = render(dir.path(), &format!("{name}v"), &args, false);
                let scalar = render(dir.path(), &format!("{name}s"), &args, true);
                assert!(vectorised.0 == scalar.0, "{args:?}: the colour images differ");
                assert!(vectorised.1 == scalar.1, "{args:?}: the depth images differ");
                if ssaa == "1" && shading == "phong" {
                    // The default: the eight-lane Phong resolve after a baseline visibility pass.
                    let default = render_with(dir.path(), &format!("{name}d"), &args, None);
                    assert!(default == scalar, "{args:?}: the default path's images differ");
                }
                // Not an empty picture compared with another empty one.
                let image = image::load_from_memory(&scalar.0).unwrap().to_rgba8();
                assert!(
                    image.pixels().filter(|p| p[3] == 255).count() > 1000,
                    "{args:?}: too few pixels drawn"
                );
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 45);
}
