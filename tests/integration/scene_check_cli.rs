//! `gimbal check`: exit 0 for a valid scene, 1 for an invalid one, 2 for a bad
//! command line; and every scene shipped in assets/scenes passes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).output().unwrap()
}

fn scenes_under(folder: &Path, found: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(folder).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            scenes_under(&path, found);
        } else if path.extension().is_some_and(|e| e == "toml") {
            found.push(path);
        }
    }
}

#[test]
fn every_shipped_scene_passes() {
    let mut scenes = Vec::new();
    scenes_under(&Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes"), &mut scenes);
    scenes.sort();
    assert!(scenes.len() >= 3, "found only {scenes:?}");
    let args: Vec<&str> = scenes.iter().map(|p| p.to_str().unwrap()).collect();
    let output = gimbal(&[&["check"], args.as_slice()].concat());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    assert_eq!(
        String::from_utf8_lossy(&output.stdout).lines().filter(|l| l.starts_with("ok: ")).count(),
        scenes.len()
    );
}

#[test]
fn exit_codes_distinguish_valid_invalid_and_bad_command_lines() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.toml");
    std::fs::write(&good, "[[object]]\nname = \"f\"\nprimitive = \"cube\"\n").unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "[[object]]\nname = \"f\"\ncolour = \"#ffffff\"\n").unwrap();

    let ok = gimbal(&["check", good.to_str().unwrap()]);
    assert_eq!(ok.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&ok.stdout).starts_with("ok: "), "{ok:?}");

    let invalid = gimbal(&["check", bad.to_str().unwrap()]);
    assert_eq!(invalid.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&invalid.stderr);
    assert!(stderr.starts_with(&format!("error: {}:3:1: unknown field `colour`", bad.display())), "{stderr}");

    // One bad file among good ones still fails the run, and the good one is reported.
    let mixed = gimbal(&["check", good.to_str().unwrap(), bad.to_str().unwrap()]);
    assert_eq!(mixed.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&mixed.stdout).contains("good.toml"));

    let missing = gimbal(&["check", dir.path().join("none.toml").to_str().unwrap()]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("cannot read scene"));

    assert_eq!(gimbal(&["check"]).status.code(), Some(2), "no scene given");
    assert_eq!(gimbal(&["check", "--bogus", good.to_str().unwrap()]).status.code(), Some(2));
}
