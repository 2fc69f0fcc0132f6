//! Nothing lost, nothing clobbered: how `gimbal render` and `gimbal diff`
//! treat their destinations, run as a user runs them (the real binary).

#![cfg(unix)]

use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, SystemTime};

fn gimbal_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).current_dir(dir).args(args).output().expect("gimbal runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

const PNG_MAGIC: &[u8] = b"\x89PNG\r\n\x1a\n";

/// A folder with `cube.obj` (one triangle is enough) and an animated scene
/// `anim.toml` of `frames` frames using it.
fn workspace(frames: u32) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("cube.obj"), "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let scene = format!(
        r#"
[output]
size = [32, 24]
[camera]
eye = [0, 0, 4]
target = [0, 0, 0]
[[object]]
name = "tri"
mesh = "cube.obj"
[animation]
frames = {frames}
fps = 10
[[animation.track]]
target = "tri"
property = "translation"
keys = [{{ frame = 0, value = [-0.5, 0, 0] }}, {{ frame = {last}, value = [0.5, 0, 0] }}]
"#,
        last = frames.saturating_sub(1).max(1)
    );
    std::fs::write(dir.path().join("anim.toml"), scene).unwrap();
    dir
}

fn render(dir: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["render", "cube.obj", "--size", "32x24"];
    args.extend_from_slice(extra);
    gimbal_in(dir, &args)
}

fn is_png(path: &Path) -> bool {
    std::fs::read(path).is_ok_and(|bytes| bytes.starts_with(PNG_MAGIC))
}

fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn dev_null_stays_a_device() {
    let dir = workspace(1);
    let output = render(dir.path(), &["-o", "/dev/null", "--depth-out", "/dev/null"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let metadata = std::fs::metadata("/dev/null").unwrap();
    assert!(metadata.file_type().is_char_device(), "/dev/null is no longer a character device");
}

#[test]
fn dev_stdout_takes_the_png() {
    let dir = workspace(1);
    let output = render(dir.path(), &["-o", "/dev/stdout"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(output.stdout.starts_with(PNG_MAGIC), "stdout holds {} bytes, not a PNG", output.stdout.len());
    let image = image::load_from_memory(&output.stdout).unwrap();
    assert_eq!((image.width(), image.height()), (32, 24));
}

#[test]
fn dev_full_fails_with_no_space_and_stays_a_device() {
    let dir = workspace(1);
    let output = render(dir.path(), &["-o", "/dev/full"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("cannot write /dev/full: No space left on device"),
        "{}",
        stderr(&output)
    );
    assert!(std::fs::metadata("/dev/full").unwrap().file_type().is_char_device());
}

#[test]
fn a_fifo_is_written_through_and_stays_a_fifo() {
    let dir = workspace(1);
    let fifo = dir.path().join("pipe.png");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    let output = render(dir.path(), &["-o", "pipe.png"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let bytes = reader.join().unwrap();
    assert!(bytes.starts_with(PNG_MAGIC), "the reader got {} bytes, not a PNG", bytes.len());
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn a_symlinked_output_keeps_its_link_and_replaces_the_target() {
    let dir = workspace(1);
    std::fs::create_dir(dir.path().join("real")).unwrap();
    std::fs::write(dir.path().join("real/picture.png"), b"old").unwrap();
    std::os::unix::fs::symlink("real/picture.png", dir.path().join("link.png")).unwrap();
    // A dangling link: its target is created.
    std::os::unix::fs::symlink("real/new.png", dir.path().join("dangling.png")).unwrap();
    let output = render(dir.path(), &["-o", "link.png", "--depth-out", "dangling.png"]);
    assert!(output.status.success(), "{}", stderr(&output));
    for (link, target) in [("link.png", "real/picture.png"), ("dangling.png", "real/new.png")] {
        let metadata = std::fs::symlink_metadata(dir.path().join(link)).unwrap();
        assert!(metadata.file_type().is_symlink(), "{link} was replaced");
        assert!(is_png(&dir.path().join(target)), "{target} was not written");
    }
    assert_eq!(names(&dir.path().join("real")), ["new.png", "picture.png"], "no temporary is left behind");
}

#[test]
fn an_output_over_its_input_is_refused_and_the_input_kept() {
    let dir = workspace(1);
    let original = std::fs::read(dir.path().join("cube.obj")).unwrap();
    std::os::unix::fs::symlink("cube.obj", dir.path().join("alias.png")).unwrap();
    std::fs::hard_link(dir.path().join("cube.obj"), dir.path().join("hard.png")).unwrap();
    for target in ["cube.obj", "./cube.obj", "alias.png", "hard.png"] {
        let output = render(dir.path(), &["-o", target]);
        assert_eq!(output.status.code(), Some(1), "{target}");
        let message = stderr(&output);
        assert!(
            message.contains(&format!("-o {target} is the same file as the input cube.obj")),
            "{message}"
        );
        assert_eq!(std::fs::read(dir.path().join("cube.obj")).unwrap(), original, "{target}");
    }
    // --depth-out over the input too.
    let output = render(dir.path(), &["-o", "ok.png", "--depth-out", "cube.obj"]);
    assert!(
        stderr(&output).contains("--depth-out cube.obj is the same file as the input"),
        "{}",
        stderr(&output)
    );
    assert!(!dir.path().join("ok.png").exists(), "nothing is written when any output is refused");
}

#[test]
fn a_scene_output_over_its_mesh_texture_or_library_is_refused() {
    let dir = workspace(3);
    let path = dir.path();
    std::fs::write(
        path.join("tex.obj"),
        "mtllib tex.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n",
    )
    .unwrap();
    std::fs::write(path.join("tex.mtl"), "newmtl m\nKd 1 1 1\nmap_Kd tex.png\n").unwrap();
    gimbal::golden::write_png(
        &path.join("tex.png"),
        &image::RgbaImage::from_pixel(2, 2, image::Rgba([200, 10, 10, 255])),
    )
    .unwrap();
    let scene = std::fs::read_to_string(path.join("anim.toml")).unwrap().replace("cube.obj", "tex.obj");
    std::fs::write(path.join("tex.toml"), scene).unwrap();
    for (flag, target, what) in [
        ("-o", "tex.obj", "tex.obj"),
        ("--gif", "tex.png", "tex.png"),
        ("--sheet", "tex.mtl", "tex.mtl"),
        ("-o", "tex.toml", "tex.toml"),
    ] {
        let before = std::fs::read(path.join(target)).unwrap();
        let output = gimbal_in(path, &["render", "tex.toml", flag, target]);
        assert_eq!(output.status.code(), Some(1), "{flag} {target}");
        let message = stderr(&output);
        assert!(message.contains(&format!("{flag} {target} is the same file as")), "{message}");
        assert!(message.contains(what), "{message}");
        assert_eq!(std::fs::read(path.join(target)).unwrap(), before);
    }
    // --frames into the folder of an input named like a frame.
    std::fs::create_dir(path.join("f")).unwrap();
    std::fs::copy(path.join("tex.png"), path.join("f/frame_0001.png")).unwrap();
    std::fs::write(path.join("f.mtl"), "newmtl m\nmap_Kd f/frame_0001.png\n").unwrap();
    std::fs::write(
        path.join("f.obj"),
        std::fs::read_to_string(path.join("tex.obj")).unwrap().replace("tex.mtl", "f.mtl"),
    )
    .unwrap();
    let scene = std::fs::read_to_string(path.join("tex.toml")).unwrap().replace("tex.obj", "f.obj");
    std::fs::write(path.join("f.toml"), scene).unwrap();
    let output = gimbal_in(path, &["render", "f.toml", "--frames", "f"]);
    assert!(stderr(&output).contains("--frames f is the same file as"), "{}", stderr(&output));
}

#[test]
fn diff_out_over_an_image_under_comparison_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
    gimbal::golden::write_png(&a, &image::RgbaImage::from_pixel(3, 3, image::Rgba([0, 0, 0, 255]))).unwrap();
    gimbal::golden::write_png(&b, &image::RgbaImage::from_pixel(3, 3, image::Rgba([9, 0, 0, 255]))).unwrap();
    let before = std::fs::read(&b).unwrap();
    let output = gimbal_in(dir.path(), &["diff", "a.png", "b.png", "--out", "b.png"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("--out b.png is the same file as the actual image b.png"),
        "{}",
        stderr(&output)
    );
    assert_eq!(std::fs::read(&b).unwrap(), before);
    let output = gimbal_in(dir.path(), &["diff", "a.png", "b.png", "--out", "./a.png"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(is_png(&a));
}

#[test]
fn golden_check_refuses_a_report_folder_that_is_a_compared_folder() {
    let dir = tempfile::tempdir().unwrap();
    for sub in ["actual", "golden"] {
        std::fs::create_dir(dir.path().join(sub)).unwrap();
        let image = image::RgbaImage::from_pixel(2, 2, image::Rgba([1, 2, 3, 255]));
        gimbal::golden::write_png(&dir.path().join(sub).join("x.png"), &image).unwrap();
    }
    for report in ["actual", "golden", "."] {
        let output = gimbal_in(dir.path(), &["golden", "check", "actual", "golden", "--report", report]);
        assert_eq!(output.status.code(), Some(2), "--report {report}");
        assert!(
            stderr(&output).contains("refusing to overwrite the images under comparison"),
            "{}",
            stderr(&output)
        );
    }
}

#[test]
fn two_outputs_on_one_file_are_refused_before_anything_is_written() {
    let dir = workspace(3);
    let cases: [&[&str]; 4] = [
        &["render", "cube.obj", "-o", "x.png", "--depth-out", "x.png"],
        &["render", "anim.toml", "--gif", "x.png", "--apng", "./x.png"],
        &["render", "anim.toml", "--sheet", "x.png", "-o", "x.png"],
        &["render", "anim.toml", "--frames", "f", "-o", "f/frame_0001.png"],
    ];
    for args in cases {
        let output = gimbal_in(dir.path(), args);
        assert_eq!(output.status.code(), Some(1), "{args:?}");
        assert!(stderr(&output).contains("both write"), "{args:?}: {}", stderr(&output));
        assert!(!dir.path().join("x.png").exists() && !dir.path().join("f").exists(), "{args:?}");
    }
}

#[test]
fn a_bad_destination_fails_before_any_output_is_replaced() {
    let dir = workspace(3);
    std::fs::write(dir.path().join("prev.png"), b"earlier picture").unwrap();
    let output = render(dir.path(), &["-o", "prev.png", "--depth-out", "missing/d.png"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(stderr(&output).contains("the folder missing does not exist"), "{}", stderr(&output));
    assert_eq!(std::fs::read(dir.path().join("prev.png")).unwrap(), b"earlier picture");

    let output = gimbal_in(dir.path(), &["render", "anim.toml", "--frames", "fx", "--apng", "missing/x.png"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(!dir.path().join("fx").exists(), "frames were written before the bad --apng was noticed");

    std::fs::create_dir(dir.path().join("folder.png")).unwrap();
    let output = render(dir.path(), &["-o", "folder.png"]);
    assert!(
        stderr(&output).contains("cannot write folder.png: it is a directory, not a file"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn frames_into_an_existing_file_say_it_is_not_a_folder() {
    let dir = workspace(3);
    std::fs::write(dir.path().join("existing"), b"x").unwrap();
    let output = gimbal_in(dir.path(), &["render", "anim.toml", "--frames", "existing"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(stderr(&output).contains("--frames existing: it is a file, not a folder"), "{}", stderr(&output));
    let output = gimbal_in(dir.path(), &["render", "anim.toml", "--frames", "existing/sub"]);
    assert!(stderr(&output).contains("--frames existing: it is a file, not a folder"), "{}", stderr(&output));
}

#[test]
fn a_failure_midway_leaves_the_earlier_frames_and_no_staging_folder() {
    let dir = workspace(40);
    let frames = dir.path().join("fx");
    std::fs::create_dir(&frames).unwrap();
    std::fs::write(frames.join("frame_0000.png"), b"earlier").unwrap();
    // /dev/full accepts the open and fails on the first flushed write, well into the run.
    let output = gimbal_in(
        dir.path(),
        &["render", "anim.toml", "--frames", "fx", "--gif", "/dev/full", "--size", "128x96"],
    );
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    assert_eq!(names(&frames), ["frame_0000.png"], "frames of a failed run were moved into place");
    assert_eq!(std::fs::read(frames.join("frame_0000.png")).unwrap(), b"earlier");

    let output = gimbal_in(dir.path(), &["render", "anim.toml", "--frames", "fx"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(names(&frames).len(), 40);
    assert!(names(&frames).iter().all(|n| n.starts_with("frame_")), "{:?}", names(&frames));
    assert!(is_png(&frames.join("frame_0000.png")));
}

#[test]
fn a_killed_run_leaves_earlier_frames_and_the_next_run_removes_its_staging_folder() {
    let dir = workspace(400);
    let frames = dir.path().join("fx");
    std::fs::create_dir(&frames).unwrap();
    std::fs::write(frames.join("frame_0000.png"), b"earlier").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .current_dir(dir.path())
        .args(["render", "anim.toml", "--frames", "fx", "--size", "256x192", "--ssaa", "16"])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Wait until the run has staged a few frames, then kill it.
    let staged = || -> Option<PathBuf> {
        let stage = std::fs::read_dir(&frames).ok()?.flatten().map(|e| e.path()).find(|p| p.is_dir())?;
        (std::fs::read_dir(&stage).ok()?.count() > 3).then_some(stage)
    };
    let started = std::time::Instant::now();
    let stage = loop {
        if let Some(stage) = staged() {
            break stage;
        }
        assert!(started.elapsed() < Duration::from_secs(60), "no frames were staged");
        std::thread::sleep(Duration::from_millis(20));
    };
    child.kill().unwrap();
    child.wait().unwrap();
    assert_eq!(std::fs::read(frames.join("frame_0000.png")).unwrap(), b"earlier");
    let stage_name = stage.file_name().unwrap().to_string_lossy().into_owned();
    assert!(stage_name.starts_with(".gimbal-") && stage_name.ends_with(".tmp"), "{stage_name}");
    assert_eq!(names(&frames), [stage_name.as_str(), "frame_0000.png"]);

    // The killed run's stage is unlocked; once over a minute old it is stale.
    let an_hour_ago = SystemTime::now() - Duration::from_secs(3600);
    std::fs::File::open(&stage).unwrap().set_modified(an_hour_ago).unwrap();
    let output = gimbal_in(dir.path(), &["render", "anim.toml", "--frames", "fx", "--range", "0..2"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(names(&frames), ["frame_0000.png", "frame_0001.png"]);
}

#[test]
fn stale_temporaries_are_removed_but_live_and_fresh_ones_kept() {
    let dir = workspace(1);
    let old = SystemTime::now() - Duration::from_secs(3600);
    let make = |name: &str, age: SystemTime| {
        let file = std::fs::File::create(dir.path().join(name)).unwrap();
        file.set_modified(age).unwrap();
        file
    };
    drop(make(".gimbal-stale1.tmp", old));
    let live = make(".gimbal-live01.tmp", old);
    live.lock().unwrap();
    drop(make(".gimbal-fresh1.tmp", SystemTime::now()));
    drop(make("mine.tmp", old));
    let output = render(dir.path(), &["-o", "out.png"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let left = names(dir.path());
    assert!(!left.contains(&".gimbal-stale1.tmp".to_string()), "{left:?}");
    for kept in [".gimbal-live01.tmp", ".gimbal-fresh1.tmp", "mine.tmp", "out.png"] {
        assert!(left.contains(&kept.to_string()), "{kept} was removed: {left:?}");
    }
    drop(live);
}
