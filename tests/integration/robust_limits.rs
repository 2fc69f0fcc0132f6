//! Bounded memory, threads and time: inputs that are not regular files,
//! thread counts, frame counts, sheets and images at gimbal's size limit.

#![cfg(unix)]

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn gimbal_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).current_dir(dir).args(args).output().expect("gimbal runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn mkfifo(path: &Path) {
    assert!(Command::new("mkfifo").arg(path).status().unwrap().success());
}

const TRIANGLE: &str = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";

fn animated_scene(frames: u32, size: (u32, u32)) -> String {
    format!(
        r#"[output]
size = [{w}, {h}]
[camera]
eye = [0, 0, 4]
target = [0, 0, 0]
[[object]]
name = "cube"
primitive = "cube"
[animation]
frames = {frames}
fps = 24
[[animation.track]]
target = "cube"
property = "translation"
keys = [{{ frame = 0, value = [-0.5, 0, 0] }}, {{ frame = {last}, value = [0.5, 0, 0] }}]
"#,
        w = size.0,
        h = size.1,
        last = frames - 1
    )
}

/// Runs `args` and fails the test if it takes longer than `limit` (a hang).
fn within(dir: &Path, args: &[&str], limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .current_dir(dir)
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > limit {
            child.kill().unwrap();
            panic!("{args:?} still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    child.wait_with_output().unwrap()
}

#[test]
fn dev_zero_and_directories_are_refused_as_inputs_at_once() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("folder.obj")).unwrap();
    let cases: [(&[&str], &str); 5] = [
        (
            &["render", "/dev/zero", "-o", "x.png"],
            "cannot read /dev/zero: it is a character device, not a file",
        ),
        (&["check", "/dev/zero"], "cannot read scene /dev/zero: it is a character device, not a file"),
        (&["render", "folder.obj", "-o", "x.png"], "cannot read folder.obj: it is a directory, not a file"),
        (&["diff", "/dev/zero", "/dev/zero"], "cannot read /dev/zero: it is a character device, not a file"),
        (&["bench", "/dev/zero"], "cannot read /dev/zero: it is a character device, not a file"),
    ];
    for (args, expected) in cases {
        let output = within(dir.path(), args, Duration::from_secs(20));
        assert!(!output.status.success(), "{args:?}");
        assert!(stderr(&output).contains(expected), "{args:?}: {}", stderr(&output));
    }
}

#[test]
fn an_mtllib_of_dev_zero_is_a_warning_not_a_read_to_the_end() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("m.obj"), format!("mtllib /dev/zero\n{TRIANGLE}")).unwrap();
    let output =
        within(dir.path(), &["render", "m.obj", "-o", "x.png", "--size", "16x16"], Duration::from_secs(20));
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stderr(&output)
            .contains("material library /dev/zero cannot be read (it is a character device, not a file)"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn fifos_with_no_writer_are_refused_instead_of_blocking() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path();
    mkfifo(&path.join("pipe.obj"));
    mkfifo(&path.join("pipe.toml"));
    mkfifo(&path.join("pipe.mtl"));
    std::fs::write(path.join("uses_pipe.obj"), format!("mtllib pipe.mtl\n{TRIANGLE}")).unwrap();
    std::fs::write(path.join("scene.toml"), "[[object]]\nname = \"a\"\nmesh = \"pipe.obj\"\n").unwrap();
    let fifo = "it is a FIFO (named pipe), not a file";
    let cases: [(&[&str], String); 4] = [
        (&["render", "pipe.obj", "-o", "x.png"], format!("cannot read pipe.obj: {fifo}")),
        (&["check", "pipe.toml"], format!("cannot read scene pipe.toml: {fifo}")),
        (&["check", "scene.toml"], "object `a`: mesh `pipe.obj` is a FIFO (named pipe), not a file".into()),
        (
            &["render", "uses_pipe.obj", "-o", "x.png", "--size", "16x16"],
            format!("pipe.mtl cannot be read ({fifo})"),
        ),
    ];
    for (args, expected) in cases {
        let output = within(path, args, Duration::from_secs(20));
        assert!(stderr(&output).contains(&expected), "{args:?}: {}", stderr(&output));
    }
}

#[test]
fn a_scene_mesh_that_is_a_folder_or_a_link_loop_is_named_as_such() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path();
    std::fs::create_dir(path.join("folder.obj")).unwrap();
    std::os::unix::fs::symlink("loop_b.obj", path.join("loop_a.obj")).unwrap();
    std::os::unix::fs::symlink("loop_a.obj", path.join("loop_b.obj")).unwrap();
    for (mesh, expected) in [
        ("folder.obj", "mesh `folder.obj` is a directory, not a file"),
        ("loop_a.obj", "mesh `loop_a.obj` is a symbolic link that cannot be followed (a loop of links?)"),
        ("gone.obj", "mesh `gone.obj` does not exist (mesh paths are relative"),
    ] {
        std::fs::write(path.join("s.toml"), format!("[[object]]\nname = \"a\"\nmesh = \"{mesh}\"\n"))
            .unwrap();
        let output = gimbal_in(path, &["check", "s.toml"]);
        assert_eq!(output.status.code(), Some(1));
        assert!(stderr(&output).contains(expected), "{mesh}: {}", stderr(&output));
    }
}

#[test]
fn thread_counts_past_the_cap_are_refused_before_any_thread_starts() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.obj"), TRIANGLE).unwrap();
    for count in ["99999999999", "10000", "257", "0"] {
        let output = within(
            dir.path(),
            &["render", "t.obj", "-o", "x.png", "--threads", count],
            Duration::from_secs(10),
        );
        assert_eq!(output.status.code(), Some(2), "--threads {count}");
        assert!(
            stderr(&output).contains(&format!("expected a thread count from 1 to 256, got `{count}`")),
            "{}",
            stderr(&output)
        );
    }
    let output =
        gimbal_in(dir.path(), &["render", "t.obj", "-o", "x.png", "--threads", "256", "--size", "16x16"]);
    assert!(output.status.success(), "{}", stderr(&output));
}

#[test]
fn check_and_render_agree_on_the_object_limit_and_state_it_in_objects() {
    let dir = tempfile::tempdir().unwrap();
    let mut scene =
        String::from("[output]\nsize = [16, 16]\n[camera]\neye = [0, 0, 5]\ntarget = [0, 0, 0]\n");
    // 131072 one-triangle objects: each takes one draw chunk, one past the limit.
    for i in 0..131_072 {
        scene.push_str(&format!("[[object]]\nname = \"o{i}\"\nprimitive = \"cube\"\n"));
    }
    std::fs::write(dir.path().join("many.toml"), scene).unwrap();
    let expected = "too many objects: 131072 drawn objects take 131072 draw chunks (one per started 4096 triangles of each object), at most 131071 fit in one frame";
    for args in [&["check", "many.toml"][..], &["render", "many.toml", "-o", "x.png"]] {
        let output = gimbal_in(dir.path(), args);
        assert_eq!(output.status.code(), Some(1), "{args:?}");
        assert!(stderr(&output).contains(expected), "{args:?}: {}", stderr(&output));
        // Points at the first object past the limit: object 131072 starts on line 6 + 3 · 131071.
        assert!(
            stderr(&output).contains(&format!("many.toml:{}:1:", 6 + 3 * 131_071)),
            "{}",
            stderr(&output)
        );
    }
}

#[test]
fn an_output_png_of_a_long_animation_renders_only_its_frame() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("long.toml"), animated_scene(100_000, (320, 240))).unwrap();
    // Rendering every one of the 100,000 frames would take minutes and gigabytes.
    let output = within(
        dir.path(),
        &["render", "long.toml", "-o", "x.png", "--range", "500..99999"],
        Duration::from_secs(30),
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let image = gimbal::golden::load_png(&dir.path().join("x.png")).unwrap();
    assert_eq!(image.dimensions(), (320, 240));
}

#[test]
fn a_sheet_past_the_size_limit_is_scaled_to_fit() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("a.toml"), animated_scene(4, (9000, 100))).unwrap();
    let output = gimbal_in(dir.path(), &["render", "a.toml", "--sheet", "sheet.png", "--ssaa", "1"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let sheet = gimbal::golden::load_png(&dir.path().join("sheet.png")).unwrap();
    // 4 frames in 2 columns would be 2·9000 + 3·4 = 18012 wide, past 16384: each
    // cell shrinks to (16384 − 3·4) / 2 = 8186 wide and 100·8186/9000 = 90 high.
    let (cell_w, cell_h) = (8186, 90);
    let label = gimbal::encode::LABEL_HEIGHT;
    assert_eq!(sheet.dimensions(), (2 * cell_w + 3 * 4, 2 * (cell_h + label) + 3 * 4));
    // Cells end where the layout says: the sheet's grey gap follows each cell.
    let grey = image::Rgba([236, 236, 236, 255]);
    assert_eq!(*sheet.get_pixel(4 + cell_w, 4 + cell_h / 2), grey);
    assert_eq!(*sheet.get_pixel(4 + cell_w / 2, 4 + cell_h + 1), grey);
    // Inside a cell: the (transparent-background) frame drawn over the grey, so
    // the cube's opaque pixels show somewhere in the middle of cell 0.
    let cube_in_cell = (0..cell_h).any(|y| (0..cell_w).any(|x| *sheet.get_pixel(4 + x, 4 + y) != grey));
    assert!(cube_in_cell, "cell 0 is empty");
}

#[test]
fn a_sheet_that_cannot_fit_is_refused_with_the_size_it_needs() {
    use gimbal::encode::{SheetLayout, sheet_size};
    let message = SheetLayout::new(10_000_000, 960, 540, 0).unwrap_err().to_string();
    // A near-square grid of ten million: 3163 columns (3163² ≥ 10⁷ > 3162²).
    let (w, h) = sheet_size(10_000_000, 960, 540, 3163);
    assert!(message.contains(&format!("would need {w}×{h} pixels, past the 16384 limit")), "{message}");
    assert!(SheetLayout::new(u32::MAX, 1, 1, 0).is_err(), "the largest count is refused, not an overflow");
}

/// Writes a `width`×`height` opaque black RGBA PNG row by row (no image in memory).
fn write_big_png(path: &Path, width: u32, height: u32) {
    let file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let mut encoder = png::Encoder::new(file, width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header().unwrap();
    let mut stream = writer.stream_writer().unwrap();
    let row: Vec<u8> = [0, 0, 0, 255].repeat(width as usize);
    for _ in 0..height {
        std::io::Write::write_all(&mut stream, &row).unwrap();
    }
    stream.finish().unwrap();
}

#[test]
fn diff_compares_images_past_the_decoders_default_memory_limit() {
    let dir = tempfile::tempdir().unwrap();
    // 16384 × 8200 RGBA8 is 537 MB, past the image crate's 512 MiB default limit.
    write_big_png(&dir.path().join("big.png"), 16384, 8200);
    let output = gimbal_in(dir.path(), &["diff", "big.png", "big.png"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(text.contains(&format!("differing pixels: 0 of {}", 16384u64 * 8200)), "{text}");
}
