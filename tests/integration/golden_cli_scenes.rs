//! `gimbal golden run` and `gimbal golden bless NAME…` (rendering the golden
//! scenes) as a user runs them, in a scratch folder so the real goldens stay put.

use std::path::Path;
use std::process::{Command, Output};

fn gimbal(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).current_dir(dir).args(args).env_remove("CI").output().unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A scratch folder with the rotate_z and shear_xy golden scenes in assets/scenes/golden/.
fn scratch() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let scenes = dir.path().join("assets/scenes/golden");
    std::fs::create_dir_all(&scenes).unwrap();
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/golden");
    for name in ["rotate_z", "shear_xy"] {
        std::fs::copy(source.join(format!("{name}.toml")), scenes.join(format!("{name}.toml"))).unwrap();
    }
    dir
}

#[test]
fn bless_renders_the_named_scene_and_run_then_passes() {
    let dir = scratch();
    let root = dir.path();
    // No goldens yet: run writes NAME.new.png files and fails.
    let out = gimbal(root, &["golden", "run"]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    assert!(text(&out.stdout).contains("rotate_z: no golden"), "{}", text(&out.stdout));
    // It names the command that blesses both, with the default folders left out.
    let bless = "to bless after a look at the report: gimbal golden bless rotate_z shear_xy\n";
    assert!(text(&out.stdout).contains(bless), "{}", text(&out.stdout));
    assert!(root.join("golden/rotate_z.new.png").exists());
    // Bless both by rendering; the review copies go.
    let out = gimbal(root, &["golden", "bless", "rotate_z", "shear_xy.png"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(root.join("golden/rotate_z.png").exists() && !root.join("golden/rotate_z.new.png").exists());
    // The blessed image is what the library renders for the scene, byte for byte after decoding.
    let scene = gimbal::scene::Scene::load(root.join("assets/scenes/golden/rotate_z.toml")).unwrap();
    let rendered = gimbal::golden::straight_rgba_from_pixmap(&scene.render(0).unwrap().color);
    assert_eq!(gimbal::golden::load_png(&root.join("golden/rotate_z.png")).unwrap(), rendered);
    let out = gimbal(root, &["golden", "run"]);
    assert!(out.status.success(), "{}", text(&out.stdout));
    assert!(text(&out.stdout).contains("2 golden(s) match"), "{}", text(&out.stdout));
    // A filter selects by name or prefix*.
    let out = gimbal(root, &["golden", "run", "shear_*"]);
    assert!(text(&out.stdout).contains("1 golden(s) match"), "{}", text(&out.stdout));
    let out = gimbal(root, &["golden", "run", "nothing"]);
    assert_eq!(out.status.code(), Some(2));
    // A comma list selects every name any of its patterns selects.
    let out = gimbal(root, &["golden", "run", "nothing,rotate_*"]);
    assert!(text(&out.stdout).contains("1 golden(s) match"), "{}", text(&out.stdout));
}

#[test]
fn run_with_other_folders_names_them_in_its_bless_command() {
    let dir = scratch();
    let root = dir.path();
    std::fs::rename(root.join("assets/scenes/golden"), root.join("scenes")).unwrap();
    let out = gimbal(root, &["golden", "run", "rotate_z", "--scenes", "scenes", "--golden", "my goldens"]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let bless = "gimbal golden bless --scenes scenes --to 'my goldens' rotate_z\n";
    assert!(text(&out.stdout).contains(bless), "{}", text(&out.stdout));
    // That command, run as printed, blesses the case, and the run then passes.
    let blessed = gimbal(root, &["golden", "bless", "--scenes", "scenes", "--to", "my goldens", "rotate_z"]);
    assert!(blessed.status.success(), "{}", text(&blessed.stderr));
    let out = gimbal(root, &["golden", "run", "rotate_z", "--scenes", "scenes", "--golden", "my goldens"]);
    assert!(out.status.success(), "{}", text(&out.stdout));
}

#[test]
fn run_names_a_golden_that_changed() {
    let dir = scratch();
    let root = dir.path();
    assert!(gimbal(root, &["golden", "bless", "rotate_z", "shear_xy"]).status.success());
    // Swap the two goldens: both now fail, each named.
    let golden = root.join("golden");
    std::fs::rename(golden.join("rotate_z.png"), golden.join("tmp.png")).unwrap();
    std::fs::rename(golden.join("shear_xy.png"), golden.join("rotate_z.png")).unwrap();
    std::fs::rename(golden.join("tmp.png"), golden.join("shear_xy.png")).unwrap();
    let out = gimbal(root, &["golden", "run"]);
    assert_eq!(out.status.code(), Some(1));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("rotate_z: ") && stdout.contains("shear_xy: "), "{stdout}");
    assert!(stdout.contains("differing pixels"), "{stdout}");
    assert!(root.join("target/golden-report/index.html").exists());
}

#[test]
fn bless_by_rendering_writes_nothing_on_a_typo_or_in_ci() {
    let dir = scratch();
    let root = dir.path();
    let out = gimbal(root, &["golden", "bless", "rotate_z", "rotate_zz"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("no golden scene"), "{}", text(&out.stderr));
    assert!(!root.join("golden/rotate_z.png").exists());
    let in_ci = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .current_dir(root)
        .args(["golden", "bless", "rotate_z"])
        .env("CI", "true")
        .output()
        .unwrap();
    assert_eq!(in_ci.status.code(), Some(2));
    assert!(text(&in_ci.stderr).contains("refusing to bless goldens in CI"));
    assert!(!root.join("golden/rotate_z.png").exists());
}
