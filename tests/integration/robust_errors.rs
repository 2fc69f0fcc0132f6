//! Clear errors: each names the file (and line or key) and says what is wrong
//! in the user's terms. The real binary, real files.

use std::path::Path;
use std::process::{Command, Output};

fn gimbal_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).current_dir(dir).args(args).output().expect("gimbal runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn with_file(name: &str, text: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join(name), text).unwrap();
    dir
}

const TRIANGLE: &str = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";

#[test]
fn huge_coordinates_say_they_are_too_large_to_frame() {
    let dir = with_file("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1e30 0\nf 1 2 3\n");
    let output = gimbal_in(dir.path(), &["render", "far.obj", "-o", "x.png"]);
    assert_eq!(output.status.code(), Some(1));
    let message = stderr(&output);
    assert!(
        message.contains("far.obj: coordinates too large to frame: the largest |coordinate| is 1e30"),
        "{message}"
    );
    assert!(!message.contains("orbit distance"), "{message}");
    // --fit scales it into the unit box, which frames.
    let output = gimbal_in(dir.path(), &["render", "far.obj", "-o", "x.png", "--fit", "--size", "16x16"]);
    assert!(output.status.success(), "{}", stderr(&output));
}

#[test]
fn finite_numbers_past_f32_are_out_of_range_not_infinite() {
    let dir = with_file("t.obj", TRIANGLE);
    let output = gimbal_in(dir.path(), &["matrix", "rotate-z 1e308deg"]);
    assert!(stderr(&output).contains("the angle `1e308deg` is out of range for f32"), "{}", stderr(&output));
    let output = gimbal_in(dir.path(), &["render", "t.obj", "-o", "x.png", "--eye", "1e308,0,5"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("`1e308` is out of range for f32"), "{}", stderr(&output));
    let output = gimbal_in(dir.path(), &["render", "t.obj", "-o", "x.png", "--eye", "inf,0,5"]);
    assert!(stderr(&output).contains("expected a finite number, got `inf`"), "{}", stderr(&output));

    std::fs::write(dir.path().join("big.obj"), "v 0 0 1e39\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let output = gimbal_in(dir.path(), &["render", "big.obj", "-o", "x.png"]);
    assert!(
        stderr(&output).contains("big.obj:1: `v` value `1e39` is out of range for f32"),
        "{}",
        stderr(&output)
    );

    std::fs::write(dir.path().join("s.toml"), "[camera]\neye = [1e308, 0, 5]\n").unwrap();
    let output = gimbal_in(dir.path(), &["check", "s.toml"]);
    assert!(
        stderr(&output).contains("s.toml:2:7: the camera eye: `[1e308, 0, 5]` is out of range for f32"),
        "{}",
        stderr(&output)
    );
    std::fs::write(
        dir.path().join("r.toml"),
        "[[object]]\nname = \"a\"\nprimitive = \"cube\"\ntransform = [\"rotate-z 1e308deg\"]\n",
    )
    .unwrap();
    let output = gimbal_in(dir.path(), &["check", "r.toml"]);
    assert!(stderr(&output).contains("r.toml:4:"), "{}", stderr(&output));
    assert!(stderr(&output).contains("out of range for f32"), "{}", stderr(&output));
}

#[test]
fn a_face_index_past_u32_is_too_large() {
    for index in ["4294967296", "99999999999999999999"] {
        let dir = with_file("i.obj", &format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 {index}\n"));
        let output = gimbal_in(dir.path(), &["render", "i.obj", "-o", "x.png"]);
        let expected = format!("i.obj:4: vertex index `{index}` is too large: indices are 32-bit");
        assert!(stderr(&output).contains(&expected), "{}", stderr(&output));
    }
}

#[test]
fn golden_run_shows_the_filter_it_did_not_match() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("scenes")).unwrap();
    let output = gimbal_in(dir.path(), &["golden", "run", "zzz", "--scenes", "scenes"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("no scene in scenes matches `zzz`"), "{}", stderr(&output));
    assert!(!stderr(&output).contains("Some("), "{}", stderr(&output));
}

#[test]
fn bench_of_a_scene_says_bench_takes_a_mesh() {
    let dir = with_file("demo.toml", "[[object]]\nname = \"a\"\nprimitive = \"cube\"\n");
    let output = gimbal_in(dir.path(), &["bench", "demo.toml"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("gimbal bench takes a mesh (.obj); demo.toml is a scene"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_long_parent_cycle_is_summarised_on_one_short_line() {
    let mut scene = String::new();
    for i in 0..10_000 {
        scene.push_str(&format!("[[object]]\nname = \"o{i}\"\nparent = \"o{}\"\n", (i + 1) % 10_000));
    }
    let dir = with_file("cycle.toml", &scene);
    let output = gimbal_in(dir.path(), &["check", "cycle.toml"]);
    assert_eq!(output.status.code(), Some(1));
    let message = stderr(&output);
    assert!(message.len() < 300, "{} bytes: {message}", message.len());
    assert!(
        message.contains(
            "parent cycle: o0 → o1 → o2 → o3 → … (9994 more) … → o9998 → o9999 → o0 (10000 objects)"
        ),
        "{message}"
    );
    // Short cycles are still spelled out whole.
    let dir = with_file(
        "short.toml",
        "[[object]]\nname = \"a\"\nparent = \"b\"\n[[object]]\nname = \"b\"\nparent = \"a\"\n",
    );
    let output = gimbal_in(dir.path(), &["check", "short.toml"]);
    assert!(stderr(&output).contains("parent cycle: a → b → a"), "{}", stderr(&output));
}

#[test]
fn camera_flags_follow_the_scene_files_rules() {
    let dir = with_file("t.obj", TRIANGLE);
    let run = |extra: &[&str]| {
        let mut args = vec!["render", "t.obj", "-o", "x.png", "--size", "16x16"];
        args.extend_from_slice(extra);
        gimbal_in(dir.path(), &args)
    };
    let output = run(&["--light", "0,0,0"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("a direction must not be zero"), "{}", stderr(&output));
    let output = run(&["--ortho", "2", "--fov", "30"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("'--ortho <HEIGHT>' cannot be used with '--fov <DEG>'"),
        "{}",
        stderr(&output)
    );
    // Both ends of the field of view are one kind of error, with one exit code.
    for fov in ["0", "180", "-5", "200"] {
        let flag = format!("--fov={fov}");
        let output = run(&[&flag]);
        assert_eq!(output.status.code(), Some(2), "--fov {fov}");
        assert!(
            stderr(&output).contains("expected degrees between 0 and 180 (exclusive)"),
            "{}",
            stderr(&output)
        );
    }
    assert!(run(&["--fov", "179.5"]).status.success());
    assert!(run(&["--ortho", "2"]).status.success());
}

#[test]
fn unknown_keywords_and_an_all_degenerate_mesh_are_warnings_with_lines() {
    let dir = with_file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nfoo bar\nf 1 2 3\nfoo baz\nvx 1\n");
    let output = gimbal_in(dir.path(), &["render", "flat.obj", "-o", "x.png", "--size", "16x16"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let message = stderr(&output);
    assert!(
        message.contains("warning: flat.obj:4: `foo` is not an OBJ keyword; the line is ignored (2 lines)"),
        "{message}"
    );
    assert!(message.contains("warning: flat.obj:7: `vx` is not an OBJ keyword"), "{message}");
    assert!(message.contains("warning: flat.obj:5: every triangle has zero area"), "{message}");
    // Keywords of the format that gimbal does not draw are not "unknown".
    let dir = with_file("ok.obj", &format!("o thing\ns 1\ng part\nvp 0.5\n{TRIANGLE}l 1 2\n"));
    let output = gimbal_in(dir.path(), &["render", "ok.obj", "-o", "x.png", "--size", "16x16"]);
    assert!(!stderr(&output).contains("warning"), "{}", stderr(&output));
}
