//! Figure primitives measured by pixels: arcs end at their angles, a translucent
//! plane blends by the formula, ghosts and dashed lines have the sizes they should,
//! fitted framing keeps every overlay inside, and `--scale 2` doubles a line.
//!
//! Most scenes here are 2D figures (`[figure] mode = "2d"`): an orthographic view
//! down −z with `ortho = H` world units on an image `S` pixels high, so world
//! `(x, y)` lands at pixel `(S/2 + x·S/H, S/2 − y·S/H)`, computed by hand below.

use std::path::Path;
use std::process::Command;

use gimbal::scene::Scene;
use tiny_skia::Pixmap;

fn render(source: &str) -> Pixmap {
    Scene::parse("figure.toml", source).unwrap().render(0).unwrap().color
}

fn rgb(image: &Pixmap, x: u32, y: u32) -> [u8; 3] {
    let p = image.pixel(x, y).unwrap();
    [p.red(), p.green(), p.blue()]
}

/// The sRGB transfer function written out (IEC 61966-2-1), independent of gimbal's.
fn srgb8(linear: f64) -> u8 {
    let encoded = if linear <= 0.0031308 { 12.92 * linear } else { 1.055 * linear.powf(1.0 / 2.4) - 0.055 };
    (encoded * 255.0).round() as u8
}

fn srgb_to_linear(code: u8) -> f64 {
    let c = f64::from(code) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// A 2D figure, 200×200 pixels showing 4 units: 50 pixels per unit, the origin at (100, 100).
const FLAT_200: &str = r##"
[output]
size = [200, 200]
background = "#ffffff"
ssaa = 1
[camera]
ortho = 4
[figure]
mode = "2d"
reference_height = 200  # one point is one pixel: the widths below are measured in pixels
"##;

#[test]
fn an_arc_ends_at_its_hand_computed_angles() {
    let image = render(&format!(
        r##"{FLAT_200}
[[arc]]
from = [1, 0, 0]
to = [0.5, 0.8660254, 0]   # 60° from +x
radius = 1.5
heads = "none"
width = 2
"##
    ));
    // Radius 1.5 is 75 pixels: the arc passes (100 + 75 cos θ, 100 − 75 sin θ).
    let on_circle = |degrees: f64| {
        let t = degrees.to_radians();
        ((100.0 + 75.0 * t.cos()) as u32, (100.0 - 75.0 * t.sin()) as u32)
    };
    for degrees in [1.0, 15.0, 30.0, 45.0, 59.0] {
        let (x, y) = on_circle(degrees);
        assert!(rgb(&image, x, y)[0] < 128, "{degrees}°: pixel ({x}, {y}) should be on the arc");
    }
    // Past either end by 8° (10 pixels along the circle) there is nothing.
    for degrees in [-8.0, 68.0, 90.0, 180.0] {
        let (x, y) = on_circle(degrees);
        assert_eq!(rgb(&image, x, y), [255; 3], "{degrees}°: pixel ({x}, {y}) should be empty");
    }
}

#[test]
fn an_arc_head_points_along_the_turn_at_its_end() {
    let image = render(&format!(
        r##"{FLAT_200}
[[arc]]
from = [1, 0, 0]
to = [0, 1, 0]
radius = 1.5
width = 2
"##
    ));
    // The quarter turn ends at (0, 1.5): pixel (100, 25). The head (10 px long,
    // 8 px wide) sits just before it, pointing in −x; its base is at x ≈ 110.
    assert!(rgb(&image, 101, 25)[0] < 128, "the tip");
    assert!(rgb(&image, 107, 22)[0] < 200, "the head is wider than the line");
    assert_eq!(rgb(&image, 97, 25), [255; 3], "nothing past the tip");
}

#[test]
fn a_translucent_plane_is_the_hand_computed_blend() {
    let image = render(&format!(
        r##"{FLAT_200}
[[object]]
name = "card"
primitive = "cube"
shading = "unlit"
color = "#808080"
transform = ["scale 0.5", "translate 1 0 -1"]

[[plane]]
plane = "xy"
size = [3, 3]
color = "#0000ff40"
outline = "none"
"##
    ));
    let alpha = f64::from(0x40) / 255.0;
    // Over the white background: blue 1, red and green (1 − α)·1, in linear light.
    let over_white = [srgb8(1.0 - alpha), srgb8(1.0 - alpha), 255];
    assert_eq!(rgb(&image, 60, 100), over_white);
    // Over the grey cube (behind the plane at z = −1): α·plane + (1 − α)·grey.
    let grey = srgb_to_linear(0x80);
    let over_grey =
        [srgb8((1.0 - alpha) * grey), srgb8((1.0 - alpha) * grey), srgb8(alpha + (1.0 - alpha) * grey)];
    assert_eq!(rgb(&image, 150, 100), over_grey);
    // Outside the plane (|x| > 1.5, pixel x < 25) the background is untouched.
    assert_eq!(rgb(&image, 10, 100), [255; 3]);
}

#[test]
fn a_plane_behind_an_opaque_surface_is_hidden_by_it() {
    let image = render(&format!(
        r##"{FLAT_200}
[[object]]
name = "card"
primitive = "cube"
shading = "unlit"
color = "#808080"
transform = ["scale 0.5", "translate 1 0 1"]

[[plane]]
plane = "xy"
color = "#0000ff80"
outline = "none"
"##
    ));
    assert_eq!(rgb(&image, 150, 100), [0x80; 3]);
}

#[test]
fn a_ghost_is_the_start_pose_at_its_opacity_beside_the_moved_object() {
    // 160 pixels for 8 units: 20 pixels per unit, the origin at (80, 80).
    let image = render(
        r##"
[output]
size = [160, 160]
background = "#ffffff"
ssaa = 1
[camera]
ortho = 8
[figure]
mode = "2d"
[[object]]
name = "box"
primitive = "cube"
shading = "unlit"
color = "#000000"
transform = ["translate 2.5 0 0"]
[[ghost]]
object = "box"
opacity = 0.5
"##,
    );
    // The moved cube covers x 1.5..3.5: pixels 110..150, black.
    assert_eq!(rgb(&image, 130, 80), [0; 3]);
    assert_eq!(rgb(&image, 111, 80), [0; 3]);
    // The ghost, the cube before its transform, covers x −1..1: pixels 60..100,
    // black at half opacity over white: linear 0.5.
    let half = srgb8(1.0 - 0.5);
    for x in [61, 80, 98] {
        assert_eq!(rgb(&image, x, 80), [half; 3], "ghost pixel ({x}, 80)");
    }
    for x in [58, 102, 108] {
        assert_eq!(rgb(&image, x, 80), [255; 3], "outside both at ({x}, 80)");
    }
}

/// Runs of dark pixels (red < 128) along row `y`, as (start, length).
fn dark_runs(image: &Pixmap, y: u32) -> Vec<(u32, u32)> {
    let mut runs = Vec::new();
    let mut start = None;
    for x in 0..=image.width() {
        let dark = x < image.width() && rgb(image, x, y)[0] < 128;
        match (dark, start) {
            (true, None) => start = Some(x),
            (false, Some(s)) => {
                runs.push((s, x - s));
                start = None;
            }
            _ => {}
        }
    }
    runs
}

#[test]
fn a_dashed_line_has_dashes_of_four_widths_and_gaps_of_three() {
    let image = render(&format!(
        r##"{FLAT_200}
[[path]]
points = [[-1.6, -1, 0], [1.6, -1, 0]]   # pixels 20..180 on row 150
width = 2
dash = "dashed"
"##
    ));
    let runs = dark_runs(&image, 150);
    // 160 pixels of 8 on, 6 off: dashes start at 20, 34, 48, ...
    assert_eq!(runs.len(), 12, "{runs:?}");
    for (i, &(start, length)) in runs.iter().enumerate() {
        assert_eq!(start, 20 + 14 * i as u32, "{runs:?}");
        assert_eq!(length, if i == 11 { 6 } else { 8 }, "{runs:?}");
    }
    // The same path solid is one run, one pixel longer at each end for its round caps.
    let solid = render(&format!("{FLAT_200}\n[[path]]\npoints = [[-1.6, -1, 0], [1.6, -1, 0]]\nwidth = 2\n"));
    assert_eq!(dark_runs(&solid, 150), vec![(19, 162)]);
}

#[test]
fn a_dotted_polyline_keeps_its_rhythm_across_the_joint() {
    let image = render(&format!(
        r##"{FLAT_200}
[[path]]
points = [[-1.6, -1, 0], [-0.1, -1, 0], [1.6, -1, 0]]   # the joint at pixel 95
width = 4
dash = "dotted"
"##
    ));
    // Dots 4 px across every 10 px from x = 20: centres 20, 30, ..., 170 (a period
    // starting exactly at the end draws nothing): the second segment, from the
    // joint at 95, does not restart the pattern there.
    let runs = dark_runs(&image, 150);
    let centres: Vec<u32> = runs.iter().map(|&(s, l)| s + l / 2).collect();
    assert_eq!(centres, (0..16).map(|i| 20 + 10 * i).collect::<Vec<_>>(), "{runs:?}");
    assert!(runs.iter().all(|&(_, length)| length == 4), "{runs:?}");
}

#[test]
fn a_point_is_hidden_behind_a_surface_and_drawn_in_front() {
    let image = render(&format!(
        r##"{FLAT_200}
[[object]]
name = "card"
primitive = "cube"
shading = "unlit"
color = "#808080"
transform = ["scale 0.5"]
[[point]]
at = [0, 0, -1]    # behind the cube
size = 10
color = "#ff0000"
[[point]]
at = [1.5, 0, 0]   # in the open, at pixel (175, 100)
size = 10
color = "#ff0000"
"##
    ));
    assert_eq!(rgb(&image, 100, 100), [0x80; 3], "hidden behind the cube");
    assert_eq!(rgb(&image, 175, 100), [255, 0, 0]);
    assert_eq!(rgb(&image, 172, 97), [255, 0, 0]);
    assert_eq!(rgb(&image, 182, 100), [255; 3], "outside the 5-pixel radius");
}

#[test]
fn axes_in_a_2d_figure_have_no_z_arrow() {
    let source = format!("{FLAT_200}\n[[axes]]\nlength = 1.5\nwidth = 3\n");
    let scene = Scene::parse("figure.toml", &source).unwrap();
    let gimbal::scene::overlays::OverlayShape::Axes(axes) = &scene.overlays()[0].shape else { panic!() };
    assert_eq!(axes.drawn, [true, true, false]);
    let image = scene.render(0).unwrap().color;
    // X is red along row 100 to pixel 175, Y green up column 100 to pixel 25.
    assert_eq!(rgb(&image, 150, 100), [255, 0, 0]);
    assert_eq!(rgb(&image, 100, 50), [0, 255, 0]);
    // Seen head-on, z would cover the origin with blue; nothing blue anywhere.
    assert!(!image.pixels().iter().any(|p| p.blue() > 200 && p.red() < 50 && p.green() < 50));
}

#[test]
fn a_grid_lies_in_the_plane_it_names() {
    let image = render(&format!(
        "{FLAT_200}\n[grid]\nplane = \"xy\"\nhalf_cells = 2\nspacing = 0.5\ncolor = \"#000000\"\nwidth = 2\n"
    ));
    // Lines at x, y = −1, −0.5, 0, 0.5, 1: pixels 50, 75, 100, 125, 150.
    for p in [50, 75, 100, 125, 150] {
        assert!(rgb(&image, p, 60)[0] < 64, "vertical line at x pixel {p}");
        assert!(rgb(&image, 60, p)[0] < 64, "horizontal line at y pixel {p}");
    }
    assert_eq!(rgb(&image, 62, 62), [255; 3], "a cell's inside");
    assert_eq!(rgb(&image, 30, 30), [255; 3], "outside the grid");
}

/// Whether every pixel of the image's one-pixel border is the background.
fn border_is_clear(image: &Pixmap, background: [u8; 3]) -> bool {
    let (w, h) = (image.width(), image.height());
    (0..w).all(|x| rgb(image, x, 0) == background && rgb(image, x, h - 1) == background)
        && (0..h).all(|y| rgb(image, 0, y) == background && rgb(image, w - 1, y) == background)
}

const SPRAWLING: &str = r##"
[output]
size = [240, 160]
background = "#ffffff"
[camera]
eye = [1.5, 1, 2.5]
fit = FIT
[[object]]
name = "box"
primitive = "cube"
transform = ["scale 0.3"]
[[axes]]
length = 4
[grid]
half_cells = 3
[[arc]]
center = [0, 0, 0]
from = [1, 0, 0]
to = [0, 0, -1]
radius = 3.5
[[point]]
at = [-3, 2, 0]
size = 12
[[plane]]
plane = "yz"
center = [0, 1, 0]
size = [3, 3]
"##;

#[test]
fn a_fitted_camera_keeps_every_overlay_pixel_inside_the_image() {
    let close = render(&SPRAWLING.replace("FIT", "false"));
    assert!(!border_is_clear(&close, [255; 3]), "without the fit the axes and grid run off the image");
    let fitted = render(&SPRAWLING.replace("FIT", "true"));
    assert!(border_is_clear(&fitted, [255; 3]), "with the fit nothing touches the border");
    // And the figure is not lost in the middle: ink comes within 10% of an edge.
    let ink: Vec<(u32, u32)> = (0..240)
        .flat_map(|x| (0..160).map(move |y| (x, y)))
        .filter(|&(x, y)| rgb(&fitted, x, y) != [255; 3])
        .collect();
    let (min_x, max_x) = (ink.iter().map(|p| p.0).min().unwrap(), ink.iter().map(|p| p.0).max().unwrap());
    let (min_y, max_y) = (ink.iter().map(|p| p.1).min().unwrap(), ink.iter().map(|p| p.1).max().unwrap());
    assert!(
        min_x < 24 || max_x > 216 || min_y < 16 || max_y > 144,
        "ink spans {min_x}..{max_x} × {min_y}..{max_y}"
    );
}

/// The width of a horizontal black line on white in column `x`: the sum of its coverage.
fn measured_width(image: &Pixmap, x: u32) -> f64 {
    (0..image.height()).map(|y| f64::from(255 - rgb(image, x, y)[0]) / 255.0).sum()
}

#[test]
fn scale_two_doubles_the_image_and_a_lines_measured_width() {
    let source = format!("{FLAT_200}\n[[path]]\npoints = [[-1, 0.3, 0], [1, 0.3, 0]]\nwidth = 3\n");
    let mut scene = Scene::parse("figure.toml", &source).unwrap();
    let single = scene.render(0).unwrap().color;
    scene.set_figure_scale(2.0).unwrap();
    let double = scene.render(0).unwrap().color;
    assert_eq!((double.width(), double.height()), (400, 400));
    let (w1, w2) = (measured_width(&single, 100), measured_width(&double, 200));
    assert!((w1 - 3.0).abs() < 0.05, "scale 1: {w1}");
    assert!((w2 - 6.0).abs() < 0.05, "scale 2: {w2}");
    // The line stays at the same place in the picture: world y 0.3 is row 85 of 200, 170 of 400.
    assert!(rgb(&single, 100, 85)[0] < 10 && rgb(&double, 200, 170)[0] < 10);
}

#[test]
fn bad_figure_keys_name_their_place() {
    let cases = [
        ("[[path]]\npoints = [[0, 0, 0], [1, 0, 0]]\ndash = \"dashy\"\n", "unknown dash pattern", 3),
        ("[[arc]]\nfrom = [1, 0, 0]\nto = [-2, 0, 0]\n", "not parallel", 3),
        ("[[plane]]\nplane = \"xw\"\n", "plane must be", 2),
        ("[figure]\ntheme = \"sepia\"\n", "unknown theme", 2),
        ("[[ghost]]\nobject = \"nobody\"\n", "no object named", 2),
        ("[[axes]]\nshow = \"xq\"\n", "show lists the axes", 2),
        (
            "[[object]]\nname = \"f\"\nprimitive = \"cube\"\n[[ghost]]\nobject = \"f\"\nframe = 3\n",
            "out of range",
            6,
        ),
        ("[output]\nsize = [2000, 100]\n[figure]\nscale = 10\n", "at most 16384", 4),
        ("[[arc]]\nfrom = [1, 0, 0]\nto = [0, 1, 0]\nradius = -1\n", "must be > 0", 4),
    ];
    for (source, expected, line) in cases {
        let message = Scene::parse("bad.toml", source).unwrap_err().to_string();
        assert!(message.contains(expected), "{source}: {message}");
        assert!(message.starts_with(&format!("bad.toml:{line}:")), "{source}: {message}");
    }
}

fn gimbal(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).output().unwrap()
}

#[test]
fn render_flags_scale_theme_and_transparent_apply_to_a_scene() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("flat.toml");
    std::fs::write(&scene, format!("{FLAT_200}\n[[path]]\npoints = [[-1, 0, 0], [1, 0, 0]]\n")).unwrap();
    let out = |name: &str| dir.path().join(name);
    let run = |name: &str, extra: &[&str]| {
        let path = out(name);
        let args = [&["render", scene.to_str().unwrap(), "-o", path.to_str().unwrap()], extra].concat();
        let output = gimbal(&args);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        gimbal::golden::load_png(&path).unwrap()
    };
    let dark = run("dark.png", &["--theme", "dark", "--scale", "2"]);
    assert_eq!(dark.dimensions(), (400, 400));
    assert_eq!(dark.get_pixel(5, 5).0, [0x20, 0x21, 0x24, 255], "the dark background");
    assert!(dark.get_pixel(200, 200).0[0] > 200, "the black ink turned light");
    let clear = run("clear.png", &["--transparent"]);
    assert_eq!(clear.get_pixel(5, 5).0[3], 0);
    let bad = gimbal(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out("x.png").to_str().unwrap(),
        "--theme",
        "sepia",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(!Path::new(&out("x.png")).exists());
}

/// The ```toml blocks of the docs' "Figure primitives" section.
fn documented_figures() -> Vec<String> {
    let docs = include_str!("../../docs/scene-format.md");
    let start = docs.find("## Figure primitives").expect("the section exists");
    let section = &docs[start..];
    let section = &section[..section[3..].find("\n## ").map_or(section.len(), |end| end + 3)];
    section
        .split("```toml\n")
        .skip(1)
        .filter_map(|block| block.split("```").next())
        .map(str::to_owned)
        .collect()
}

#[test]
fn every_figure_primitive_example_in_the_docs_renders_something() {
    let examples = documented_figures();
    assert!(examples.len() >= 6, "found {} examples", examples.len());
    for example in examples {
        let scene = Scene::parse("docs.toml", &example).unwrap_or_else(|e| panic!("{e}\n{example}"));
        let image = scene.render(0).unwrap().color;
        let first = image.pixels()[0];
        assert!(image.pixels().iter().any(|&p| p != first), "blank image for\n{example}");
        // Every documented figure is framed: nothing touches the border.
        let background = [first.red(), first.green(), first.blue()];
        assert!(border_is_clear(&image, background), "touches the border:\n{example}");
    }
}

#[test]
fn translucent_figures_are_byte_identical_on_one_thread_and_many() {
    let source = r##"
[output]
size = [200, 150]
background = "#ffffff"
[camera]
eye = [3, 2, 5]
fit = true
[[object]]
name = "f"
primitive = "letter_f"
color = "#e07a2fcc"
[[object]]
name = "box"
primitive = "cube"
transform = ["scale 0.4", "translate 0 0 -1.5"]
[[plane]]
plane = "xy"
size = [3, 3]
[[ghost]]
object = "f"
transform = ["rotate-y 60deg"]
[[arc]]
from = [1, 0, 0]
to = [0, 0, -1]
radius = 1.8
dash = "dashed"
"##;
    let scene = Scene::parse("threads.toml", source).unwrap();
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| scene.render(0).unwrap().color)
    };
    let single = on(1);
    assert_eq!(single.data(), on(4).data());
    // The translucent pass really ran: an opaque F gives another picture.
    let opaque = Scene::parse("threads.toml", &source.replace("#e07a2fcc", "#e07a2f")).unwrap();
    assert_ne!(single.data(), opaque.render(0).unwrap().color.data());
}

#[test]
fn render_mesh_with_axes_and_grid_frames_both() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/meshes/airplane.obj");
    let out = dir.path().join("plane.png");
    let run = |extra: &[&str]| {
        let args = [
            &[
                "render",
                mesh.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
                "--size",
                "240x180",
                "--background",
                "#ffffff",
            ],
            extra,
        ]
        .concat();
        let output = gimbal(&args);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let image = gimbal::golden::load_png(&out).unwrap();
        let (w, h) = image.dimensions();
        let border =
            (0..w).flat_map(|x| [(x, 0), (x, h - 1)]).chain((0..h).flat_map(|y| [(0, y), (w - 1, y)]));
        let clear = border.into_iter().all(|(x, y)| image.get_pixel(x, y).0 == [255, 255, 255, 255]);
        let grey_lines =
            image.pixels().filter(|p| p.0[0] == p.0[1] && p.0[1] == p.0[2] && p.0[0] < 240).count();
        (clear, grey_lines)
    };
    let (clear, grid_pixels) = run(&["--axes", "--grid"]);
    assert!(clear, "the axes and the grid stay inside the image");
    // A finer fixed spacing draws more grid lines, still inside.
    let (clear_fine, fine_pixels) = run(&["--axes", "--grid", "--grid-spacing", "0.25"]);
    assert!(clear_fine);
    assert!(fine_pixels > grid_pixels * 3 / 2, "{fine_pixels} vs {grid_pixels}");
}

#[test]
fn a_ghost_at_an_animation_frame_shows_that_frames_pose() {
    // 160 pixels for 8 units, the origin at (80, 80). The track moves the box in its
    // own frame, inside its `scale 0.5`: its centre goes from x = −1 to x = 1.
    let source = r##"
[output]
size = [160, 160]
background = "#ffffff"
ssaa = 1
[camera]
ortho = 8
[figure]
mode = "2d"
reference_height = 160
[[object]]
name = "box"
primitive = "cube"
shading = "unlit"
color = "#000000"
transform = ["scale 0.5"]
[[ghost]]
object = "box"
frame = 0
style = "dashed"
width = 2
[animation]
frames = 3
[[animation.track]]
target = "box"
property = "translation"
keys = [{ frame = 0, value = [-2, 0, 0] }, { frame = 2, value = [2, 0, 0] }]
"##;
    let scene = Scene::parse("ghost.toml", source).unwrap();
    let last = scene.render(2).unwrap().color;
    // The box at frame 2 covers x 0.5..1.5: pixels 90..110.
    assert_eq!(rgb(&last, 100, 80), [0; 3]);
    assert_eq!(rgb(&last, 60, 80), [255; 3], "no box where the ghost is");
    // Its frame-0 ghost is the outline of x −1.5..−0.5, y −0.5..0.5: the left edge is the
    // boundary of columns 49 and 50, dashed (4 widths on, 3 off), its inside empty.
    let edge: Vec<bool> =
        (70..90).map(|y| rgb(&last, 50, y)[0] < 128 || rgb(&last, 49, y)[0] < 128).collect();
    assert!(edge.iter().filter(|&&d| d).count() >= 8 && edge.iter().any(|&d| !d), "a dashed edge: {edge:?}");
    // At frame 0 the box itself is there.
    assert_eq!(rgb(&scene.render(0).unwrap().color, 60, 80), [0; 3]);
}
