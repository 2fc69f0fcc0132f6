//! Figure overlays in scene files (`[[axes]]`, `[[arrow]]`, `[grid]`, `[[path]]`)
//! and `gimbal render --axes/--grid`: where their pixels land, that they follow
//! their object, that surfaces hide them, and that bad tables are errors with a place.
//!
//! Most scenes here use an orthographic camera 4 units high on a 40×40 image,
//! looking down −Z from z = 5: world (x, y) lands on pixmap
//! `(20 + 10x, 20 − 10y)`, so a line along y = 0 is centred on the boundary of
//! rows 19 and 20, and a 2-pixel line covers exactly those two rows.

use std::path::Path;
use std::process::{Command, Output};

use gimbal::scene::Scene;
use gimbal::scene::overlays::OverlayShape;
use gimbal::transform::axis_angle::seven_steps;
use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

/// The orthographic camera and a black background, without objects.
const ORTHO: &str = r##"
[output]
size = [40, 40]
background = "#000000"
ssaa = 1

[camera]
eye = [0, 0, 5]
ortho = 4.0
"##;

fn scene(body: &str) -> Scene {
    let text = format!("{ORTHO}{body}");
    Scene::parse("s.toml", &text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn rgb(image: &Pixmap, x: u32, y: u32) -> [u8; 3] {
    let p = image.pixel(x, y).unwrap();
    [p.red(), p.green(), p.blue()]
}

const BLACK: [u8; 3] = [0, 0, 0];
const RED: [u8; 3] = [255, 0, 0];
const GREEN: [u8; 3] = [0, 255, 0];
const WHITE: [u8; 3] = [255, 255, 255];

#[test]
fn an_arrow_lands_where_the_orthographic_projection_puts_it() {
    let image = scene(
        r##"
[[arrow]]
from = [-1.0, 0.0, 0.0]
to = [1.0, 0.0, 0.0]
color = "#ffffff"
width = 2.0
"##,
    )
    .render(0)
    .unwrap()
    .color;
    // x = −1 → column 10, x = 1 → column 30; y = 0 → between rows 19 and 20.
    // The head is 5 widths = 10 px long (half the 20 px arrow at most): columns 20..30.
    for x in 11..20 {
        assert_eq!(rgb(&image, x, 19), WHITE, "shaft at ({x}, 19)");
        assert_eq!(rgb(&image, x, 20), WHITE, "shaft at ({x}, 20)");
        assert_eq!(rgb(&image, x, 17), BLACK, "above the shaft at ({x}, 17)");
        assert_eq!(rgb(&image, x, 22), BLACK, "below the shaft at ({x}, 22)");
    }
    // Nothing before the tail (its round cap reaches one pixel back) or past the tip.
    for x in (0..8).chain(31..40) {
        assert_eq!(rgb(&image, x, 19), BLACK, "off the arrow at ({x}, 19)");
    }
    // The head is wider than the shaft: 0.4 × 10 = 4 px each side at its base, so
    // 3.6 down to 3.2 px across column 21, so it covers rows 17 and 22 whole
    // (3 px from the centre line) and never reaches row 15.
    assert_eq!(rgb(&image, 21, 17), WHITE);
    assert_eq!(rgb(&image, 21, 22), WHITE);
    assert_eq!(rgb(&image, 21, 15), BLACK);
}

#[test]
fn an_arrow_lands_where_the_perspective_projection_puts_it() {
    // fov 90°: tan 45° = 1, so a point at x and distance d from the eye lands at
    // NDC x/d, column 20 + 20·x/d on 40 pixels. The tail (−2.5, 0, 0) is 5 away:
    // column 10. The tip (5, 0, −5) is 10 away: column 30 (an affine map would
    // put it at 40). Both on y = 0, between rows 19 and 20.
    let text = r##"
[output]
size = [40, 40]
background = "#000000"
ssaa = 1
[camera]
eye = [0, 0, 5]
fov = "90deg"
[[arrow]]
from = [-2.5, 0.0, 0.0]
to = [5.0, 0.0, -5.0]
color = "#ffffff"
width = 2.0
hidden = "shown"
"##;
    let image = Scene::parse("s.toml", text).unwrap().render(0).unwrap().color;
    // 20 projected pixels: the head takes the last 10 (columns 20..30).
    for x in 11..20 {
        assert_eq!(rgb(&image, x, 19), WHITE, "shaft at ({x}, 19)");
        assert_eq!(rgb(&image, x, 20), WHITE, "shaft at ({x}, 20)");
        assert_eq!(rgb(&image, x, 22), BLACK, "below the shaft at ({x}, 22)");
    }
    assert_eq!(rgb(&image, 25, 19), WHITE, "the head");
    for x in (0..8).chain(31..40) {
        assert_eq!(rgb(&image, x, 19), BLACK, "off the arrow at ({x}, 19)");
    }
}

#[test]
fn axes_in_an_objects_frame_follow_its_animation() {
    let scene = scene(
        r##"
[[object]]
name = "mover"

[[axes]]
object = "mover"
length = 1.0
width = 2.0
hidden = "shown"

[animation]
frames = 2

[[animation.track]]
target = "mover"
property = "translation"
keys = [{ frame = 0, value = [0, 0, 0] }, { frame = 1, value = [-1.5, 0, 0] }]
"##,
    );
    let first = scene.render(0).unwrap().color;
    let second = scene.render(1).unwrap().color;
    // Frame 0: the X arrow runs from column 20 to 30; frame 1 from 5 to 15.
    assert_eq!(rgb(&first, 23, 19), RED);
    assert_eq!(rgb(&first, 8, 19), BLACK);
    assert_eq!(rgb(&second, 8, 19), RED);
    assert_eq!(rgb(&second, 23, 19), BLACK);
    // The Y arrow goes up from the moved origin: column 20 at frame 0, 5 at frame 1
    // (a 2-pixel line on the boundary of columns 19|20 and 4|5).
    assert_eq!(rgb(&first, 20, 15), GREEN);
    assert_eq!(rgb(&second, 5, 15), GREEN);
    assert_eq!(rgb(&second, 20, 15), BLACK);
}

#[test]
fn axes_of_a_child_frame_use_the_childs_world_matrix() {
    // The parent turns 90° about z and the child sits at x = 1 in the parent:
    // in the world the child's origin is at (0, 1) and its X axis points up (+Y).
    let image = scene(
        r##"
[[object]]
name = "parent"
transform = ["rotate-z 90deg"]

[[object]]
name = "child"
parent = "parent"
transform = ["translate 1 0 0"]

[[axes]]
object = "child"
length = 0.8
width = 2.0
hidden = "shown"
"##,
    )
    .render(0)
    .unwrap()
    .color;
    // The child's origin is at pixmap (20, 10); its X arrow goes up to row 2,
    // its Y arrow to the left (world −x) to column 12.
    assert_eq!(rgb(&image, 20, 6), RED);
    assert_eq!(rgb(&image, 15, 10), GREEN);
    // Not the world axes: nothing along the world's X from the centre.
    assert_eq!(rgb(&image, 25, 19), BLACK);
}

/// An unlit white cube (−1..1) in front of a red arrow along y = 0 at z = −3.
fn arrow_behind_cube(hidden: &str) -> Pixmap {
    scene(&format!(
        r##"
[[object]]
name = "box"
primitive = "cube"
shading = "unlit"
color = "#ffffff"

[[arrow]]
from = [-1.8, 0.0, -3.0]
to = [1.8, 0.0, -3.0]
color = "#ff0000"
width = 2.0
hidden = "{hidden}"
"##
    ))
    .render(0)
    .unwrap()
    .color
}

#[test]
fn parts_hidden_behind_a_cube_are_removed_dashed_or_shown() {
    // The cube covers columns 10..30; the arrow spans columns 2..38. Its head
    // (columns 28..38) is drawn whole because the tip is visible, so the shaft
    // behind the cube is tested on columns 11..27.
    let cube_columns = 11..27;
    let removed = arrow_behind_cube("removed");
    assert_eq!(rgb(&removed, 5, 19), RED, "the visible part left of the cube");
    for x in cube_columns.clone() {
        assert_eq!(rgb(&removed, x, 19), WHITE, "the cube hides the arrow at ({x}, 19)");
    }
    let shown = arrow_behind_cube("shown");
    for x in cube_columns.clone() {
        assert_eq!(rgb(&shown, x, 19), RED, "shown through the cube at ({x}, 19)");
    }
    let dashed = arrow_behind_cube("dashed");
    let red = cube_columns.clone().filter(|&x| rgb(&dashed, x, 19) == RED).count();
    let white = cube_columns.clone().filter(|&x| rgb(&dashed, x, 19) == WHITE).count();
    assert!(red > 0 && white > 0, "dashes and gaps behind the cube: {red} red, {white} white");
    assert_eq!(rgb(&dashed, 5, 19), RED, "solid where visible");
}

#[test]
fn overlays_draw_in_file_order_across_table_kinds() {
    let crossing = |first: &str, second: &str| scene(&format!("{first}{second}")).render(0).unwrap().color;
    let arrow = "[[arrow]]\nfrom = [-1, 0, 0]\nto = [1, 0, 0]\ncolor = \"#ff0000\"\nwidth = 4.0\nhidden = \"shown\"\n";
    let path = "[[path]]\npoints = [[-0.5, -1, 0], [-0.5, 1, 0]]\ncolor = \"#00ff00\"\nwidth = 4.0\nhidden = \"shown\"\n";
    // They cross at world (−0.5, 0), pixmap (15, 20); the later one is on top.
    assert_eq!(rgb(&crossing(arrow, path), 15, 19), GREEN);
    assert_eq!(rgb(&crossing(path, arrow), 15, 19), RED);
}

#[test]
fn a_closed_path_returns_to_its_first_point_and_a_grid_lies_on_its_plane() {
    let square = "[[path]]\npoints = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]\ncolor = \"#ffffff\"\nwidth = 2.0\nhidden = \"shown\"\n";
    let open = scene(square).render(0).unwrap().color;
    let closed = scene(&square.replace("hidden", "closed = true\nhidden")).render(0).unwrap().color;
    // The closing side is x = −1, column boundary 9|10, at row 20.
    assert_eq!(rgb(&open, 10, 20), BLACK);
    assert_eq!(rgb(&closed, 10, 20), WHITE);
    // Seen from straight above (ortho, 4 units), a grid of 1-unit cells on y = −1:
    // lines at x = −2..2 land on column boundaries 0, 10, 20, 30, 40.
    let above = r##"
[output]
size = [40, 40]
background = "#000000"
ssaa = 1
[camera]
eye = [0, 5, 0]
up = [0, 0, -1]
ortho = 4.0
[grid]
height = -1.0
half_cells = 2
spacing = 1.0
color = "#ffffff"
width = 2.0
"##;
    let grid = Scene::parse("s.toml", above).unwrap().render(0).unwrap().color;
    assert_eq!(rgb(&grid, 10, 15), WHITE);
    assert_eq!(rgb(&grid, 15, 15), BLACK);
    // Without `color`, the documented grey #b4b4b4.
    let grey =
        Scene::parse("s.toml", &above.replace("color = \"#ffffff\"\n", "")).unwrap().render(0).unwrap().color;
    assert_eq!(rgb(&grey, 10, 15), [0xb4; 3]);
}

/// The error `text` (after the ortho header) gives, which must start with `s.toml:LINE:COL: `.
fn error_of(body: &str) -> String {
    let text = format!("{ORTHO}{body}");
    match Scene::parse("s.toml", &text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// The line of the header's end: body lines are numbered from here + 1.
fn body_line(n: usize) -> usize {
    ORTHO.lines().count() + n
}

#[test]
fn unknown_keys_and_bad_values_are_errors_with_their_place() {
    let cases: &[(&str, usize, usize, &str)] = &[
        ("[[axes]]\nlenght = 2.0\n", 2, 1, "unknown field `lenght`"),
        (
            "[[arrow]]\nfrom = [0, 0, 0]\nto = [1, 0, 0]\ncolour = \"#ffffff\"\n",
            4,
            1,
            "unknown field `colour`",
        ),
        ("[grid]\nsize = 3\n", 2, 1, "unknown field `size`"),
        ("[[path]]\npoints = [[0, 0, 0], [1, 1, 1]]\nclose = true\n", 3, 1, "unknown field `close`"),
        (
            "[[axes]]\nhidden = \"sometimes\"\n",
            2,
            10,
            "unknown hidden-line mode `sometimes`; expected one of removed, dashed, shown",
        ),
        ("[[axes]]\nlength = -1.0\n", 2, 10, "the axes length must be > 0"),
        ("[[axes]]\nobject = \"nobody\"\n", 2, 10, "no object named `nobody`"),
        ("[[arrow]]\nfrom = [1, 2, 3]\nto = [1, 2, 3]\n", 3, 6, "equals its `from`"),
        ("[[arrow]]\nfrom = [0, 0, 0]\nto = [1, 0, 0]\nwidth = 0.0\n", 4, 9, "the arrow width must be > 0"),
        ("[[arrow]]\nfrom = [0, 0, 0]\nto = [1, 0, 0]\ncolor = \"red\"\n", 4, 9, "red"),
        ("[[arrow]]\nfrom = [0, 0, 0]\n", 1, 1, "missing field `to`"),
        ("[grid]\nhalf_cells = 0\n", 2, 14, "half_cells must be within 1..=2048"),
        ("[grid]\nspacing = -0.5\n", 2, 11, "the grid spacing must be > 0"),
        ("[[path]]\npoints = [[0, 0, 0]]\n", 2, 10, "a path needs 2..="),
        ("[[path]]\npoints = [[0, 0, 0], [1, nan, 0]]\n", 2, 10, "path point 1 must be finite"),
    ];
    for &(body, line, column, expected) in cases {
        let error = error_of(body);
        let place = format!("s.toml:{}:{column}: ", body_line(line));
        assert!(error.starts_with(&place), "{body:?}: expected {place}..., got {error}");
        assert!(error.contains(expected), "{body:?}: expected `{expected}` in {error}");
    }
}

#[test]
fn seven_steps_keys_are_the_librarys_partial_products() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/figures/seven_steps.toml");
    let scene = Scene::load(&path).unwrap();
    let steps =
        seven_steps(Vec3::new(2.0, 2.0, 1.0), std::f32::consts::FRAC_PI_2, Vec3::new(1.5, 0.0, 0.0)).unwrap();
    let index = |name: &str| scene.objects().iter().position(|o| o.name == name).unwrap();
    let (group, f) = (index("steps"), index("f"));
    assert_eq!(scene.frame_count(), 8);
    for frame in 0..8u32 {
        let world = scene.world_matrices(frame).unwrap();
        let partial = steps.partial(frame as usize);
        // The file writes 7 decimals; the quaternion round trip adds a few ulps.
        assert!(world[group].abs_diff_eq(partial, 2e-6), "frame {frame}: {} vs {partial}", world[group]);
        let placed = partial * Mat4::from_translation(Vec3::new(2.4, 1.0, 0.4));
        assert!(world[f].abs_diff_eq(placed, 2e-6), "frame {frame}");
    }
    // After all seven steps the F has turned 90° about the axis and the axis is back.
    let axis_point = Vec3::new(1.5, 0.0, 0.0) + Vec3::new(2.0, 2.0, 1.0) / 3.0;
    assert!(steps.partial(7).transform_point3(axis_point).abs_diff_eq(axis_point, 1e-5));
}

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).output().unwrap()
}

/// Pixels that are nearly pure red, green and blue.
fn primaries(image: &image::RgbaImage) -> [usize; 3] {
    let mut counts = [0; 3];
    for p in image.pixels() {
        let [r, g, b, a] = p.0;
        if a == 255 {
            let strong = [r, g, b].map(|c| c >= 200);
            let weak = [r, g, b].map(|c| c <= 40);
            for i in 0..3 {
                if strong[i] && (0..3).filter(|&j| j != i).all(|j| weak[j]) {
                    counts[i] += 1;
                }
            }
        }
    }
    counts
}

#[test]
fn render_axes_draws_red_green_and_blue_arrows_over_a_mesh() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/meshes/cube.obj");
    let render = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let args =
            [&["render", mesh.to_str().unwrap(), "-o", out.to_str().unwrap(), "--size", "120x90"], extra]
                .concat();
        let output = gimbal(&args);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        gimbal::golden::load_png(&out).unwrap()
    };
    let plain = render("plain.png", &["--color", "#808080"]);
    let with_axes = render("axes.png", &["--color", "#808080", "--axes"]);
    assert_eq!(primaries(&plain), [0, 0, 0], "a grey cube has no pure primaries");
    let [red, green, blue] = primaries(&with_axes);
    assert!(red >= 20 && green >= 20 && blue >= 20, "axes pixels: {red} red, {green} green, {blue} blue");
    // The grid adds grey lines and no primaries.
    let with_grid = render("grid.png", &["--color", "#808080", "--grid"]);
    assert_ne!(with_grid, plain);
    assert_eq!(primaries(&with_grid), [0, 0, 0]);
}

#[test]
fn render_axes_on_a_scene_points_to_the_axes_table() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/demo.toml");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let output = gimbal(&["render", scene.to_str().unwrap(), "-o", out.to_str().unwrap(), "--axes"]);
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("--axes applies to a mesh") && stderr.contains("[[axes]]"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn change_of_basis_figure_shows_the_lectures_worked_point() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/figures/change_of_basis.toml");
    let scene = Scene::load(&path).unwrap();
    let index = |name: &str| scene.objects().iter().position(|o| o.name == name).unwrap();
    let world = scene.world_matrices(0).unwrap();
    let (parent, child) = (world[index("parent")], world[index("child")]);
    // Child to parent: the lecture's p_uv = (−1, −1) is p_xy = (1, 3) (erratum 3's columns).
    let child_to_parent = parent.inverse() * child;
    assert!(
        child_to_parent
            .transform_point3(Vec3::new(-1.0, -1.0, 0.0))
            .abs_diff_eq(Vec3::new(1.0, 3.0, 0.0), 1e-6)
    );
    // So the two purple arrows of the figure end at one world point.
    let tip_in_child = child.transform_point3(Vec3::new(-1.0, -1.0, 0.0));
    let tip_in_parent = parent.transform_point3(Vec3::new(1.0, 3.0, 0.0));
    assert!(tip_in_child.abs_diff_eq(tip_in_parent, 1e-6), "{tip_in_child} vs {tip_in_parent}");
}

#[test]
fn gimbal_lock_figure_puts_the_roll_axis_on_the_yaw_axis() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/figures/gimbal_lock_axes.toml");
    let scene = Scene::load(&path).unwrap();
    let plane = scene.world_matrices(0).unwrap()[0];
    // The local z axis (roll) is the world's vertical (yaw), pointing down: the
    // nose (−z) points up. The local x axis (pitch) stays horizontal.
    assert!(plane.transform_vector3(Vec3::Z).abs_diff_eq(Vec3::NEG_Y, 1e-6), "{plane}");
    assert!(plane.transform_vector3(Vec3::X).y.abs() < 1e-6);
    // The figure draws both axes: one path in the world, one in the airplane's frame.
    assert_eq!(scene.overlays().iter().filter(|o| matches!(o.shape, OverlayShape::Path { .. })).count(), 2);
}
