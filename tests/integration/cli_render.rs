//! `gimbal render` and `gimbal bench` as a user runs them: the real binary, real files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).output().expect("the gimbal binary runs")
}

fn asset(relative: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative).display().to_string()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn decode(path: &Path) -> image::RgbaImage {
    gimbal::golden::load_png(path).unwrap_or_else(|e| panic!("{e}"))
}

fn out(dir: &tempfile::TempDir, name: &str) -> PathBuf {
    dir.path().join(name)
}

#[test]
fn every_shading_mode_renders_the_mesh_in_the_middle_of_a_transparent_image() {
    let dir = tempfile::tempdir().unwrap();
    let mut images = Vec::new();
    for shading in ["unlit", "flat", "gouraud", "phong", "normals"] {
        let path = out(&dir, &format!("{shading}.png"));
        let output = gimbal(&[
            "render",
            &asset("assets/meshes/letter_f.obj"),
            "-o",
            path.to_str().unwrap(),
            "--size",
            "96x72",
            "--shading",
            shading,
        ]);
        assert!(output.status.success(), "{shading}: {}", stderr(&output));
        let image = decode(&path);
        assert_eq!(image.dimensions(), (96, 72));
        // Framed: the corners are background, the centre region is the mesh.
        assert_eq!(image.get_pixel(0, 0)[3], 0, "{shading}");
        let covered = image.pixels().filter(|p| p[3] == 255).count();
        assert!(covered > 96 * 72 / 10, "{shading}: only {covered} opaque pixels");
        images.push(image);
    }
    // The modes are different pictures, not one picture five times.
    for i in 0..images.len() {
        for j in i + 1..images.len() {
            assert_ne!(images[i], images[j], "shading modes {i} and {j} gave the same image");
        }
    }
}

#[test]
fn unlit_color_is_exactly_the_requested_srgb() {
    let dir = tempfile::tempdir().unwrap();
    let path = out(&dir, "cube.png");
    let output = gimbal(&[
        "render",
        &asset("assets/meshes/cube.obj"),
        "-o",
        path.to_str().unwrap(),
        "--size",
        "32x32",
        "--shading",
        "unlit",
        "--color",
        "#3366cc",
        "--eye=0,0,-6",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    // The cube (±1) seen from −Z, 6 units away: its centre pixel is the color itself.
    assert_eq!(decode(&path).get_pixel(16, 16).0, [0x33, 0x66, 0xcc, 255]);
}

#[test]
fn negative_vectors_work_in_both_spellings_and_give_the_same_picture() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (out(&dir, "a.png"), out(&dir, "b.png"));
    let mesh = asset("assets/meshes/letter_f.obj");
    let spaced = gimbal(&["render", &mesh, "-o", a.to_str().unwrap(), "--size", "48x48", "--eye", "-3,1,2"]);
    let joined = gimbal(&["render", &mesh, "-o", b.to_str().unwrap(), "--size", "48x48", "--eye=-3,1,2"]);
    assert!(spaced.status.success() && joined.status.success(), "{} {}", stderr(&spaced), stderr(&joined));
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn one_and_two_threads_write_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = asset("assets/meshes/torus.obj");
    let mut files = Vec::new();
    for threads in ["1", "2"] {
        let path = out(&dir, &format!("t{threads}.png"));
        let output = gimbal(&[
            "render",
            &mesh,
            "-o",
            path.to_str().unwrap(),
            "--size",
            "200x150",
            "--threads",
            threads,
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        files.push(std::fs::read(path).unwrap());
    }
    assert_eq!(files[0], files[1]);
}

#[test]
fn wireframe_painter_and_depth_outputs_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = asset("assets/meshes/cube.obj");
    let (lines, painter, depth) = (out(&dir, "lines.png"), out(&dir, "painter.png"), out(&dir, "depth.png"));
    let wire = gimbal(&[
        "render",
        &mesh,
        "-o",
        lines.to_str().unwrap(),
        "--size",
        "64x64",
        "--wireframe-only",
        "--hidden-lines",
        "dashed",
        "--depth-out",
        depth.to_str().unwrap(),
    ]);
    assert!(wire.status.success(), "{}", stderr(&wire));
    let line_drawing = decode(&lines);
    // A line drawing: most of the image stays transparent, but lines exist.
    let opaque = line_drawing.pixels().filter(|p| p[3] > 0).count();
    assert!(opaque > 50 && opaque < 64 * 64 / 2, "{opaque} stroked pixels");
    let depth_image = image::load_from_memory(&std::fs::read(&depth).unwrap()).unwrap();
    assert_eq!(depth_image.color(), image::ColorType::L16);

    let paint =
        gimbal(&["render", &mesh, "-o", painter.to_str().unwrap(), "--size", "64x64", "--raster", "painter"]);
    assert!(paint.status.success(), "{}", stderr(&paint));
    assert!(decode(&painter).get_pixel(32, 32)[3] == 255);
}

#[test]
fn animated_scenes_write_frames_gif_apng_and_sheet_for_a_range() {
    let dir = tempfile::tempdir().unwrap();
    let frames = out(&dir, "frames");
    let (gif, apng, sheet) = (out(&dir, "a.gif"), out(&dir, "a.png"), out(&dir, "sheet.png"));
    let output = gimbal(&[
        "render",
        &asset("assets/scenes/slerp_vs_lerp.toml"),
        "--size",
        "64x36",
        "--ssaa",
        "1",
        "--range",
        "3..7",
        "--frames",
        frames.to_str().unwrap(),
        "--gif",
        gif.to_str().unwrap(),
        "--apng",
        apng.to_str().unwrap(),
        "--sheet",
        sheet.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    // Frames keep their numbers in the whole sequence.
    let mut names: Vec<String> =
        std::fs::read_dir(&frames).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names, ["frame_0003.png", "frame_0004.png", "frame_0005.png", "frame_0006.png"]);
    assert_eq!(decode(&frames.join("frame_0003.png")).dimensions(), (64, 36));
    // The GIF holds the four frames.
    let gif_file = std::fs::File::open(&gif).unwrap();
    let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(gif_file)).unwrap();
    assert_eq!(image::AnimationDecoder::into_frames(decoder).count(), 4);
    assert!(std::fs::metadata(&apng).unwrap().len() > 0);
    assert!(decode(&sheet).width() >= 2 * 64);
}

#[test]
fn scenes_refuse_mesh_flags_and_meshes_refuse_animation_flags() {
    let dir = tempfile::tempdir().unwrap();
    let path = out(&dir, "x.png");
    let scene = gimbal(&[
        "render",
        &asset("assets/scenes/demo.toml"),
        "-o",
        path.to_str().unwrap(),
        "--eye",
        "1,2,3",
    ]);
    assert_eq!(scene.status.code(), Some(1));
    assert!(stderr(&scene).contains("--eye applies to a mesh"), "{}", stderr(&scene));
    let mesh = gimbal(&["render", &asset("assets/meshes/cube.obj"), "--gif", path.to_str().unwrap()]);
    assert_eq!(mesh.status.code(), Some(1));
    assert!(stderr(&mesh).contains("--gif needs an animated scene"), "{}", stderr(&mesh));
}

#[test]
fn a_scene_refuses_every_mesh_camera_look_and_guide_flag_by_its_spelling() {
    let dir = tempfile::tempdir().unwrap();
    let path = out(&dir, "x.png");
    let scene = asset("assets/scenes/demo.toml");
    let look = ["--eye=1,2,3", "--target=0,0,0", "--up=0,0,1", "--orbit=10,20,3", "--fov=30", "--ortho=2"];
    let lit = ["--near=0.5", "--far=50", "--shading=flat", "--color=#ff0000", "--light=0,1,0"];
    for flag in look.iter().chain(&lit) {
        let run = gimbal(&["render", &scene, "-o", path.to_str().unwrap(), flag]);
        let name = flag.split('=').next().unwrap();
        assert_eq!(run.status.code(), Some(1), "{flag}");
        assert!(stderr(&run).contains(&format!("{name} applies to a mesh;")), "{flag}: {}", stderr(&run));
        assert!(stderr(&run).contains("camera, lights and materials are in the file"), "{flag}");
    }
    for flag in ["--axes", "--grid", "--grid-spacing=0.5"] {
        let run = gimbal(&["render", &scene, "-o", path.to_str().unwrap(), flag]);
        let name = flag.split('=').next().unwrap();
        assert!(
            stderr(&run).contains(&format!("{name} applies to a mesh; in a scene")),
            "{flag}: {}",
            stderr(&run)
        );
        assert!(stderr(&run).contains("`[[axes]]` or `[grid]`"), "{flag}");
    }
    assert!(!path.exists());
}

#[test]
fn bad_input_is_a_clear_error_and_never_destroys_an_existing_output() {
    let dir = tempfile::tempdir().unwrap();
    let path = out(&dir, "keep.png");
    std::fs::write(&path, b"an earlier render").unwrap();
    let bad_obj = out(&dir, "bad.obj");
    std::fs::write(&bad_obj, "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n").unwrap();
    let cases: [(&[&str], i32, &str); 6] = [
        (&["render", "no-such.obj", "-o"], 1, "cannot read no-such.obj"),
        (&["render", bad_obj.to_str().unwrap(), "-o"], 1, "bad.obj:3:"),
        (&["render", &asset("assets/meshes/cube.obj"), "--size", "0x9", "-o"], 2, "--size"),
        (
            &["render", &asset("assets/meshes/cube.obj"), "--shading", "shiny", "-o"],
            2,
            "unlit, flat, gouraud",
        ),
        (&["render", &asset("assets/meshes/cube.obj"), "--eye", "1,2", "-o"], 2, "three numbers"),
        (
            &["render", &asset("assets/meshes/cube.obj"), "--eye", "0,0,0", "--target", "0,0,0", "-o"],
            1,
            "zero length",
        ),
    ];
    for (args, code, message) in cases {
        let mut args = args.to_vec();
        args.push(path.to_str().unwrap());
        let output = gimbal(&args);
        assert_eq!(output.status.code(), Some(code), "{args:?}: {}", stderr(&output));
        assert!(stderr(&output).contains(message), "{args:?}: {}", stderr(&output));
        assert_eq!(std::fs::read(&path).unwrap(), b"an earlier render", "{args:?} touched the output");
    }
}

#[test]
fn bench_prints_one_json_object_with_the_documented_keys() {
    let output = gimbal(&[
        "bench",
        &asset("assets/meshes/icosphere.obj"),
        "--frames",
        "3",
        "--size",
        "64x48",
        "--threads",
        "1",
        "--json",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    for key in ["median_ms", "min_ms", "max_ms"] {
        assert!(report[key].as_f64().is_some_and(|ms| ms >= 0.0), "{key}: {report}");
    }
    assert!(report["min_ms"].as_f64() <= report["median_ms"].as_f64());
    assert!(report["median_ms"].as_f64() <= report["max_ms"].as_f64());
    let mesh = gimbal::mesh::Mesh::load_obj(Path::new(&asset("assets/meshes/icosphere.obj"))).unwrap();
    assert_eq!(report["triangles"].as_u64(), Some(mesh.triangle_count() as u64));
    assert_eq!(report["threads"].as_u64(), Some(1));
}
