//! Vector figures (SVG, PDF) against gimbal's own z-buffer at 16× supersampling,
//! rasterized by independent renderers: resvg for SVG, poppler's pdftoppm for PDF.

use std::path::Path;
use std::time::Instant;

use crate::vector_support::{
    Agreement, Window, agreement, agreement_with_iou, coverage_image, coverage_iou, dump, have_pdftoppm,
    pdf_coverage, rasterize_pdf, rasterize_svg, silhouette_diff, zbuffer_coverage,
};
use gimbal::light::Lighting;
use gimbal::mesh::{Mesh, MeshData};
use gimbal::passes::Options;
use gimbal::raster::{Background, Cull, DrawItem, Frame, Settings, Shading, Ssaa, render};
use gimbal::scene::Scene;
use gimbal::vector::{Drawing, Figure, Paint, Shape, VectorError, draw, draw_scene};
use glam::{Mat4, Vec3};
use rayon::prelude::*;
use tiny_skia::Pixmap;

/// A frame's z-buffer image and vector figure, each drawn whole over the
/// background (for colors) and as surfaces only over nothing (for the
/// silhouette: where the meshes are, not the overlay lines).
struct Case<'a> {
    name: String,
    reference: Pixmap,
    reference_silhouette: Pixmap,
    figure: Figure,
    figure_silhouette: Figure,
    /// The surfaces-only frame at 16 samples over a transparent page, for
    /// the PDF's fine silhouettes (see [`Case::pdf_agreement`]).
    clear: Frame<'a>,
}

/// The frame with 16× supersampling, and its surfaces-only twin over a transparent page.
fn fine_and_clear<'a>(frame: &Frame<'a>) -> (Frame<'a>, Frame<'a>) {
    let fine = Frame { settings: Settings { ssaa: Ssaa::X16, ..frame.settings }, ..frame.clone() };
    let clear =
        Frame { settings: Settings { background: Background::Transparent, ..fine.settings }, ..fine.clone() };
    (fine, clear)
}

/// The outline of a surfaces-only figure: where its one [`Shape::Surfaces`]
/// clips its regions to, so where the figure paints (empty without surfaces).
fn silhouette_outline(figure: &Figure) -> Vec<Vec<glam::DVec2>> {
    assert!(figure.shapes.len() <= 1, "a surfaces-only figure is one Surfaces shape: {:?}", figure.shapes);
    figure
        .shapes
        .iter()
        .flat_map(|shape| match shape {
            Shape::Surfaces { outline, .. } => outline.clone(),
            other => panic!("a surfaces-only figure holds {other:?}"),
        })
        .collect()
}

impl<'a> Case<'a> {
    /// Frame 0 of a scene, overlays and wireframes included.
    fn scene(name: &str, scene: &'a Scene) -> Self {
        let mut fine = scene.clone();
        fine.set_settings(Settings { ssaa: Ssaa::X16, ..*scene.settings() });
        let options = Options::default();
        let (_, clear) = fine_and_clear(&scene.frame(0).unwrap());
        Self {
            name: name.to_string(),
            reference: fine.render_with(0, &options).unwrap().color,
            reference_silhouette: render(&clear).unwrap().color,
            figure: draw_scene(&fine, 0, &options).unwrap(),
            figure_silhouette: draw(&Drawing::surfaces(clear.clone())).unwrap(),
            clear,
        }
    }

    /// A frame built in code, surfaces only.
    fn frame(name: &str, frame: Frame<'a>) -> Self {
        let (fine, clear) = fine_and_clear(&frame);
        Self {
            name: name.to_string(),
            reference: render(&fine).unwrap().color,
            reference_silhouette: render(&clear).unwrap().color,
            figure: draw(&Drawing::surfaces(fine)).unwrap(),
            figure_silhouette: draw(&Drawing::surfaces(clear.clone())).unwrap(),
            clear,
        }
    }

    fn svg_agreement(&self) -> Agreement {
        let image = rasterize_svg(&gimbal::vector::svg::to_svg(&self.figure), 1.0);
        let silhouette = rasterize_svg(&gimbal::vector::svg::to_svg(&self.figure_silhouette), 1.0);
        dump(
            &format!("{}_svg", self.name),
            &[&self.reference, &image, &silhouette_diff(&self.reference_silhouette, &silhouette)],
        );
        agreement(&self.reference, &image, &self.reference_silhouette, &silhouette)
    }

    /// The PDF against the z-buffer. Its colors are pdftoppm's own pixels at
    /// the PNG's size. Its silhouette IoU comes from finer renders of both
    /// sides, because at the PNG's size each side's 4 × 4 sample grid is off
    /// true coverage by more than the bar allows: a quarter pixel of sample
    /// spacing puts an edge pixel off by up to 1/8, which on the 192-pixel
    /// golden scenes is 0.991 IoU between the 16-sample z-buffer and itself
    /// rendered finer (`op_ortho`; 9 of 73 under 0.995), and 0.84 on the
    /// 2-pixel origin marker that is all the silhouette of `rotation_2d` at
    /// 320 × 180. Both sides are rendered over the silhouette's window (its
    /// bounding box and a pixel) at k times the resolution, k = 512 over the
    /// window's longer side, 2 to 64 ([`Window::fine_factor`]), and averaged
    /// down to the PNG's pixels: the reference is gimbal's own 16-sample
    /// z-buffer of the surfaces-only frame, cut to the window by its
    /// projection ([`zbuffer_coverage`]); the PDF is its outline (what the
    /// surfaces are clipped to) filled once, and its complement filled once,
    /// each rendered by pdftoppm, whose touched-sub-cell growth cancels in
    /// (region + 1 − complement) / 2 ([`pdf_coverage`], within half a sub-cell
    /// of exact areas in `pdf_coverage::`). Filling the outline once, not
    /// drawing the bands and regions inside it, measures the geometry rather
    /// than Splash's clipping of each fill apart (two opaque fills under one
    /// clip darken an edge pixel twice: +0.5 % coverage at k = 1).
    ///
    /// Measured, min / median IoU: golden scenes 0.9968 / 0.9995 (`op_ortho`
    /// lowest; k 2–10), presets at their own 1280 × 720 0.9966 / 0.9984
    /// (`general_form`; k 2–51), figure scenes 0.9981–0.9988, the painter's
    /// failures 0.9985–0.9994. The presets are measured at the slide size,
    /// not a quarter of it, because the writers round coordinates to 1/100
    /// px: on the 2-pixel marks at 320 × 180 that alone costs 0.01 IoU
    /// (`rotation_2d` 0.9895 at k = 64, where the z-buffer agrees with the
    /// exact area to 10⁻⁴), at 1280 × 720 0.003.
    fn pdf_agreement(&self, dir: &Path) -> Agreement {
        let (w, h) = (self.figure.width, self.figure.height);
        let outline = silhouette_outline(&self.figure_silhouette);
        let (image, iou) = rayon::join(
            || rasterize_pdf(&gimbal::vector::pdf::to_pdf(&self.figure), w, h, 1, false, dir),
            || {
                let Some(window) = Window::around(&outline, &self.reference_silhouette) else { return 1.0 };
                let factor = window.fine_factor();
                let (reference, pdf) = rayon::join(
                    || zbuffer_coverage(&self.clear, window, factor),
                    || pdf_coverage(&outline, w, h, window, factor, dir),
                );
                let as_image = |coverage: &[f64]| coverage_image(coverage, window, &self.reference);
                dump(
                    &format!("{}_pdf", self.name),
                    &[&self.reference, &silhouette_diff(&as_image(&reference), &as_image(&pdf))],
                );
                coverage_iou(&reference, &pdf)
            },
        );
        dump(&format!("{}_pdf_colors", self.name), &[&self.reference, &image]);
        agreement_with_iou(&self.reference, &image, iou)
    }

    /// Asserts the SVG and, where poppler is installed, the PDF agree with the z-buffer.
    fn check(&self, with_pdf: bool) {
        let svg = self.svg_agreement();
        eprintln!("{}: SVG IoU {:.4}, mean delta {:.3}", self.name, svg.iou, svg.mean_delta);
        assert!(svg.passes(), "{}: the SVG differs from the z-buffer: {svg:?}", self.name);
        if with_pdf {
            let dir = tempfile::tempdir().unwrap();
            let pdf = self.pdf_agreement(dir.path());
            eprintln!("{}: PDF IoU {:.4}, mean delta {:.3}", self.name, pdf.iou, pdf.mean_delta);
            assert!(pdf.passes(), "{}: the PDF differs from the z-buffer: {pdf:?}", self.name);
        }
    }
}

fn load(path: impl AsRef<Path>) -> Scene {
    Scene::load(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// The lecture figures as drawn before labels (tests/data/vector/): what the
/// vector writer draws today. The labelled presets are refused (see
/// `labelled_presets_are_refused_not_drawn_without_their_labels`).
const UNLABELLED_FIGURES: [&str; 3] = ["change_of_basis", "gimbal_lock_axes", "seven_steps"];

#[test]
fn figure_scenes_match_the_zbuffer_in_svg_and_pdf() {
    let pdf = have_pdftoppm();
    UNLABELLED_FIGURES.into_par_iter().for_each(|name| {
        let scene = load(format!("tests/data/vector/{name}.toml"));
        Case::scene(name, &scene).check(pdf);
    });
}

/// Golden scenes whose look a vector figure cannot reproduce: per-pixel
/// lighting (flat fills of the centroid's color stand in for it) and textures.
const NOT_VECTOR: &[&str] = &["feature_shading_gouraud", "feature_shading_phong", "feature_texture"];

#[test]
fn golden_scenes_match_the_zbuffer_in_svg_and_pdf() {
    let pdf = have_pdftoppm();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/golden");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .filter(|n| !NOT_VECTOR.contains(&n.as_str()))
        .collect();
    names.sort();
    assert!(names.len() > 50, "the golden scenes are there: {names:?}");
    // The scenes are independent: checked in parallel, the longest test of the
    // suite no longer runs alone on one core at its end.
    let refused: Vec<String> = names
        .into_par_iter()
        .filter(|name| {
            let scene = Scene::load(dir.join(format!("{name}.toml"))).unwrap();
            match draw_scene(&scene, 0, &Options::default()) {
                Err(gimbal::vector::VectorError::Unsupported { .. }) => true,
                _ => {
                    Case::scene(name, &scene).check(pdf);
                    false
                }
            }
        })
        .collect();
    // Text and every figure primitive are drawn; any refusal is a regression.
    assert!(refused.is_empty(), "refused: {refused:?}");
}

#[test]
fn raster_panels_are_refused_with_the_key_named_not_drawn_half() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/figures");
    let scene = Scene::load(dir.join("painter_vs_zbuffer.toml")).unwrap();
    let error = draw_scene(&scene, 0, &Options::default()).unwrap_err().to_string();
    assert!(error.contains("[output] raster") && error.contains("render a PNG instead"), "{error}");
    let out = tempfile::tempdir().unwrap();
    let svg = out.path().join("fig.svg");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["render", dir.join("painter_vs_zbuffer.toml").to_str().unwrap(), "-o", svg.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!run.status.success());
    assert!(String::from_utf8_lossy(&run.stderr).contains("cannot be drawn in a vector figure"));
    assert!(!svg.exists(), "nothing is written");
}

/// Three bars through one point along x, y and z: each is partly in front of
/// and partly behind each other one.
const BARS: &str = r##"
[output]
size = [320, 240]
background = "#ffffff"
[camera]
eye = [3.2, 2.4, 4.0]
target = [0.0, 0.0, 0.0]
fov = "40deg"
[[light]]
kind = "directional"
direction = [-0.5, -1.0, -0.8]
[[light]]
kind = "ambient"
intensity = 0.2
[[object]]
name = "x"
primitive = "cube"
color = "#d04030"
shading = "flat"
transform = ["scale 1.8 0.6 0.6"]
[[object]]
name = "y"
primitive = "cube"
color = "#30a050"
shading = "flat"
transform = ["scale 0.6 1.8 0.6"]
[[object]]
name = "z"
primitive = "cube"
color = "#3060d0"
shading = "flat"
transform = ["scale 0.6 0.6 1.8"]
"##;

/// A torus seen nearly edge-on: its near half hides parts of the far half and
/// the far half shows through the hole.
const TORUS: &str = r##"
[output]
size = [320, 200]
background = "#ffffff"
[camera]
eye = [0.0, 1.1, 5.0]
target = [0.0, 0.0, 0.0]
fov = "35deg"
[[light]]
kind = "directional"
direction = [-0.4, -1.0, -0.6]
[[light]]
kind = "ambient"
intensity = 0.2
[[object]]
name = "ring"
primitive = "torus"
color = "#c08030"
shading = "flat"
"##;

/// Two half-opaque planes, one partly in front of the other, over a cube and
/// the white page: layers over a surface, over the page and over each other.
const PLANES: &str = r##"
[output]
size = [160, 120]
background = "#ffffff"
[camera]
eye = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
fov = "40deg"
[[object]]
name = "cube"
primitive = "cube"
color = "#3060d0"
shading = "unlit"
transform = ["scale 0.5", "translate 0 0 -1.5"]
[[plane]]
plane = "xy"
size = [2.0, 2.0]
color = "#d0403080"
outline = "none"
[[plane]]
plane = "xy"
center = [0.5, 0.5, 0.5]
size = [2.0, 2.0]
color = "#30a05060"
outline = "none"
"##;

/// gimbal blends a translucent layer in linear light; a viewer composites
/// opacity in sRGB. The figure draws each layer as opaque pieces of the
/// PNG's own blend over whatever is under them, so any viewer shows the PNG's colors.
#[test]
fn translucent_layers_are_opaque_pieces_of_the_pngs_linear_blend() {
    let scene = Scene::parse("planes.toml", PLANES).unwrap();
    let case = Case::scene("planes", &scene);
    let svg = gimbal::vector::svg::to_svg(&case.figure);
    assert!(!svg.contains("opacity"), "every piece is opaque over the white page: {svg}");
    let image = rasterize_svg(&svg, 1.0);
    // The cube under both planes (centre), the back plane alone over the page
    // (lower left), the front plane alone over the page (upper right).
    for (x, y) in [(80, 60), (54, 86), (124, 16)] {
        let (png, vector) = (case.reference.pixel(x, y).unwrap(), image.pixel(x, y).unwrap());
        let channels = |p: tiny_skia::PremultipliedColorU8| [p.red(), p.green(), p.blue()];
        let delta = channels(png).into_iter().zip(channels(vector)).map(|(a, b)| a.abs_diff(b)).max();
        assert!(delta <= Some(1), "pixel ({x}, {y}): PNG {:?}, SVG {:?}", channels(png), channels(vector));
    }
    assert!(case.svg_agreement().passes(), "{:?}", case.svg_agreement());
}

/// One triangle as its own mesh.
fn triangle(corners: [Vec3; 3]) -> Mesh {
    Mesh::new(MeshData {
        positions: corners.to_vec(),
        normals: vec![Vec3::Z; 3],
        indices: vec![0, 1, 2],
        ..MeshData::default()
    })
    .unwrap()
}

/// Three long triangles along the sides of a larger one, each tilting away
/// from the viewer along its length, so at every corner the next one lies on
/// top: 0 over 2, 1 over 0, 2 over 1. No order of whole triangles is right.
fn cycle() -> [Mesh; 3] {
    let corner = |k: usize| {
        let angle = std::f32::consts::FRAC_PI_2 + k as f32 * std::f32::consts::TAU / 3.0;
        Vec3::new(libm::cosf(angle), libm::sinf(angle), 0.0)
    };
    [0, 1, 2].map(|k| {
        let (start, end) = (corner(k), corner((k + 1) % 3));
        let along = (end - start).normalize();
        let across = Vec3::new(-along.y, along.x, 0.0) * 0.4;
        let base = start - along * 0.4;
        let near = Vec3::new(0.0, 0.0, -1.5);
        let far = Vec3::new(0.0, 0.0, -2.5);
        triangle([base + across + near, end + along * 1.2 + far, base - across + near])
    })
}

fn cycle_frame(meshes: &[Mesh; 3]) -> Frame<'_> {
    let colors = [Vec3::new(0.8, 0.1, 0.1), Vec3::new(0.1, 0.6, 0.1), Vec3::new(0.1, 0.2, 0.8)];
    Frame {
        items: meshes
            .iter()
            .zip(colors)
            .map(|(mesh, color)| DrawItem {
                mesh,
                model: Mat4::IDENTITY,
                shading: Shading::Unlit,
                color: Some(color),
            })
            .collect(),
        view: Mat4::IDENTITY,
        projection: glam::camera::rh::proj::directx::orthographic(-2.0, 2.0, -1.75, 1.75, 0.0, 4.0),
        lighting: Lighting::default(),
        settings: Settings {
            width: 320,
            height: 280,
            background: Background::Color(gimbal::color::LinearRgba::opaque(Vec3::ONE)),
            cull: Cull::None,
            ..Settings::default()
        },
    }
}

/// The painter's algorithm on the same frame, as an agreement with the reference.
fn painter_agreement(case: &Case, frame: &Frame) -> Agreement {
    let (fine, clear) = fine_and_clear(frame);
    let painted = gimbal::raster::painter::render_painter(&fine).unwrap();
    let painted_clear = gimbal::raster::painter::render_painter(&clear).unwrap();
    agreement(&case.reference, &painted, &case.reference_silhouette, &painted_clear)
}

#[test]
fn the_painters_failures_are_right_in_vector() {
    let pdf = have_pdftoppm();
    let bars = Scene::parse("bars.toml", BARS).unwrap();
    let bars_case = Case::scene("bars", &bars);
    bars_case.check(pdf);
    // The comparison can fail: the painter's sorted bars do not pass it.
    let painter = painter_agreement(&bars_case, &bars.frame(0).unwrap());
    assert!(!painter.passes(), "the painter's algorithm should get the bars wrong: {painter:?}");

    let meshes = cycle();
    let cycle_case = Case::frame("cycle", cycle_frame(&meshes));
    cycle_case.check(pdf);
    // At each corner of the big triangle the strip that starts there is on top:
    // red over blue at the top (160, 60), green over red at the lower left
    // (90.7, 180), blue over green at the lower right (229.3, 180).
    let corners = [((160, 60), 0), ((91, 180), 1), ((229, 180), 2)];
    let strongest = |image: &Pixmap, (x, y): (u32, u32)| {
        let p = image.pixel(x, y).unwrap();
        let rgb = [p.red(), p.green(), p.blue()];
        (0..3).max_by_key(|&c| rgb[c]).unwrap()
    };
    let vector = rasterize_svg(&gimbal::vector::svg::to_svg(&cycle_case.figure), 1.0);
    for (pixel, channel) in corners {
        assert_eq!(strongest(&vector, pixel), channel, "the vector cycle at {pixel:?}");
        assert_eq!(strongest(&cycle_case.reference, pixel), channel, "the z-buffer cycle at {pixel:?}");
    }
    let painted = gimbal::raster::painter::render_painter(&cycle_frame(&meshes)).unwrap();
    let wrong = corners.iter().filter(|(pixel, channel)| strongest(&painted, *pixel) != *channel).count();
    assert!(wrong >= 1, "no order of whole triangles is right, so the painter gets a corner wrong");

    Case::scene("torus", &Scene::parse("torus.toml", TORUS).unwrap()).check(pdf);
}

#[test]
fn closed_meshes_show_no_seams_at_four_times_the_size() {
    for (name, scene) in [
        ("torus", Scene::parse("torus.toml", TORUS).unwrap()),
        ("bars", Scene::parse("bars.toml", BARS).unwrap()),
        ("change_of_basis", load("assets/scenes/figures/change_of_basis.toml")),
    ] {
        // A magenta page, a color no face of these scenes has.
        let mut scene = scene;
        let magenta = gimbal::color::LinearRgba::opaque(Vec3::new(1.0, 0.0, 1.0));
        scene.set_settings(Settings { background: Background::Color(magenta), ..*scene.settings() });
        let mut big = scene.clone();
        let settings = *scene.settings();
        big.set_settings(Settings { width: settings.width * 4, height: settings.height * 4, ..settings });
        // Surfaces only: overlay strokes may be magenta-free but are not part of a mesh.
        let frame = scene.frame(0).unwrap();
        let figure = draw(&Drawing::surfaces(frame)).unwrap();
        let image = rasterize_svg(&gimbal::vector::svg::to_svg(&figure), 4.0);
        let reference = render(&big.frame(0).unwrap()).unwrap();
        // Inside the silhouette, two pixels in from its edge.
        let (w, h) = (image.width() as i64, image.height() as i64);
        let covered = |x: i64, y: i64| {
            x >= 0 && y >= 0 && x < w && y < h && reference.depth.depth[(y * w + x) as usize].is_finite()
        };
        let mut inside = 0;
        for y in 0..h {
            for x in 0..w {
                if !(-2..=2).all(|dy| (-2..=2).all(|dx| covered(x + dx, y + dy))) {
                    continue;
                }
                inside += 1;
                let p = image.pixel(x as u32, y as u32).unwrap();
                let background_like = p.red() > 200 && p.green() < 60 && p.blue() > 200;
                assert!(!background_like, "{name}: a seam shows the page at ({x}, {y}) at 4×: {p:?}");
            }
        }
        assert!(inside > 1000, "{name}: the silhouette was found ({inside} pixels)");
    }
}

fn cube_frame(cube: &Mesh) -> Frame<'_> {
    Frame {
        items: vec![DrawItem { mesh: cube, model: Mat4::IDENTITY, shading: Shading::Flat, color: None }],
        view: gimbal::transform::orthonormal::look_at(Vec3::new(3.0, 2.5, 4.0), Vec3::ZERO, Vec3::Y).unwrap(),
        projection: glam::camera::rh::proj::directx::perspective(0.8, 4.0 / 3.0, 0.1, 20.0),
        lighting: Lighting::default(),
        settings: Settings {
            width: 320,
            height: 240,
            background: Background::Color(gimbal::color::LinearRgba::opaque(Vec3::ONE)),
            ..Settings::default()
        },
    }
}

#[test]
fn a_cube_is_three_paths_with_its_three_hidden_edges_dashed() {
    use gimbal::overlay::{EdgeSelection, HiddenLines, LineStyle, WireframeStyle};
    use gimbal::passes::{Surfaces, Wireframe};
    let cube = gimbal::mesh::primitives::cube();
    let frame = cube_frame(&cube);
    let viewport = gimbal::raster::Viewport::new(320, 240).unwrap();
    let view_projection = frame.projection * frame.view;
    let line = LineStyle { hidden: HiddenLines::Dashed, ..LineStyle::default() };
    let style = WireframeStyle { line, edges: EdgeSelection::Feature { crease_angle: 0.5 } };
    let drawing = Drawing {
        frame,
        surfaces: Surfaces::Shown,
        wireframes: vec![Wireframe { items: vec![0], style }],
        overlays: Vec::new(),
    };
    let figure = draw(&drawing).unwrap();
    assert_eq!(figure.fill_count(), 3, "three visible faces, each one path");
    let dashed: Vec<&Vec<glam::DVec2>> = figure
        .shapes
        .iter()
        .filter_map(|s| match s {
            Shape::Stroke { dash: Some(_), polylines, .. } => Some(polylines),
            _ => None,
        })
        .flatten()
        .collect();
    // The three edges at the hidden corner (−1, −1, −1), whole: each from that corner to a neighbour.
    let hidden_corner = viewport.project(view_projection, Vec3::splat(-1.0)).unwrap();
    let hidden_corner = glam::DVec2::new(f64::from(hidden_corner.x), f64::from(hidden_corner.y));
    let segments: Vec<[glam::DVec2; 2]> =
        dashed.iter().flat_map(|l| l.windows(2).map(|w| [w[0], w[1]])).collect();
    assert_eq!(segments.len(), 3, "{dashed:?}");
    for ends in &segments {
        assert!(ends.iter().any(|e| e.distance(hidden_corner) < 1e-3), "{ends:?} vs {hidden_corner}");
    }
    let svg = gimbal::vector::svg::to_svg(&figure);
    assert!(svg.len() < 5 * 1024, "a cube figure stays under 5 KB: {} bytes", svg.len());
    crate::vector_support::parse_svg(&svg);
}

#[test]
fn output_is_the_same_bytes_with_one_or_many_threads() {
    let scene = load("tests/data/vector/seven_steps.toml");
    let with_threads = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let figure = pool.install(|| draw_scene(&scene, 3, &Options::default())).unwrap();
        crate::vector_support::both_formats(&figure)
    };
    let one = with_threads(1);
    assert_eq!(one, with_threads(4));
    assert_eq!(one, with_threads(1), "and the same twice");
}

#[test]
fn figure_sizes_and_times_are_small() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/vector");
    let names: Vec<_> = UNLABELLED_FIGURES.iter().map(|name| dir.join(format!("{name}.toml"))).collect();
    for path in names {
        let scene = Scene::load(&path).unwrap();
        for index in 0..scene.frame_count() {
            let start = Instant::now();
            let figure = draw_scene(&scene, index, &Options::default()).unwrap();
            let (svg, pdf) = crate::vector_support::both_formats(&figure);
            let seconds = start.elapsed().as_secs_f64();
            eprintln!(
                "{} frame {index}: SVG {} B, PDF {} B, {seconds:.3} s",
                path.file_name().unwrap().to_string_lossy(),
                svg.len(),
                pdf.len()
            );
            assert!(
                svg.len() < 100 * 1024 && pdf.len() < 100 * 1024,
                "{}: {} / {} bytes",
                path.display(),
                svg.len(),
                pdf.len()
            );
            crate::vector_support::parse_svg(&svg);
        }
    }
}

#[test]
fn too_many_faces_are_refused_quickly_with_a_hint() {
    let sphere = gimbal::mesh::primitives::uv_sphere(400, 200).unwrap();
    assert!(sphere.triangle_count() > 2 * gimbal::vector::MAX_FACES);
    let frame = Frame {
        settings: Settings { cull: Cull::None, ..cube_frame(&sphere).settings },
        ..cube_frame(&sphere)
    };
    let start = Instant::now();
    let error = draw(&Drawing::surfaces(frame)).unwrap_err();
    assert!(matches!(error, VectorError::TooManyFaces { max: gimbal::vector::MAX_FACES }), "{error}");
    assert!(error.to_string().contains("PNG"), "{error}");
    assert!(start.elapsed().as_secs_f64() < 2.0, "refused in {:?}", start.elapsed());
}

#[test]
fn the_cli_writes_svg_and_pdf_by_extension_or_format() {
    let dir = tempfile::tempdir().unwrap();
    let cube = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/meshes/cube.obj");
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_gimbal"))
            .arg("render")
            .arg(&cube)
            .args(args)
            .output()
            .unwrap()
    };
    let svg = dir.path().join("cube.svg");
    let out = run(&["-o", svg.to_str().unwrap(), "--wireframe", "--hidden-lines", "dashed", "--axes"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("stroke-dasharray"), "{text}");
    crate::vector_support::parse_svg(&text);

    let pdf = dir.path().join("cube.out");
    let out = run(&["-o", pdf.to_str().unwrap(), "--format", "pdf"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::read(&pdf).unwrap().starts_with(b"%PDF-"));

    let out = run(&["-o", svg.to_str().unwrap(), "--depth-out", "d.png"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--depth-out makes pixels"));
}

/// The figure presets (assets/scenes/figures/) the vector writer draws: all
/// but `painter_vs_zbuffer`, whose `[output] raster` panels are refused.
fn vector_presets() -> Vec<(String, Scene)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/figures");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .filter(|n| n != "painter_vs_zbuffer")
        .collect();
    names.sort();
    assert_eq!(names.len(), 20, "the presets are there: {names:?}");
    names.into_iter().map(|n| (n.clone(), Scene::load(dir.join(format!("{n}.toml"))).unwrap())).collect()
}

/// Every preset's labels, dots, arcs, planes, ghosts and dashes, rasterized by
/// resvg and pdftoppm, against gimbal's own 16-sample z-buffer PNG, silhouette
/// and colors asserted: the SVG at half the slide size (640 × 360, to keep the
/// suite quick; the text shrinks with the image), the PDF at the slide size
/// itself (1280 × 720), where the writers' 1/100-pixel coordinates move the
/// 2-pixel marks of the 2D figures by little enough (see [`Case::pdf_agreement`]).
/// The thin rings of
/// `gimbal_lock` and wings of `yaw_pitch_roll` pass through the silhouette's
/// clip (`thin_silhouettes_are_antialiased_once_as_one_path`), the translucent
/// planes of `reflection` through the layers' linear-light pieces
/// (`translucent_layers_are_opaque_pieces_of_the_pngs_linear_blend`).
#[test]
fn figure_presets_match_the_zbuffer_in_svg_and_pdf() {
    let pdf = have_pdftoppm();
    // The presets are independent: checked in parallel.
    let short: Vec<String> = vector_presets()
        .into_par_iter()
        .flat_map_iter(|(name, scene)| {
            let mut short = Vec::new();
            let mut half = scene.clone();
            half.set_settings(Settings { width: 640, height: 360, ..*scene.settings() });
            let svg = Case::scene(&name, &half).svg_agreement();
            eprintln!("{name}: SVG at 640 × 360 IoU {:.4}, mean delta {:.3}", svg.iou, svg.mean_delta);
            if !svg.passes() {
                short.push(format!("{name} (SVG {svg:?})"));
            }
            if pdf {
                let dir = tempfile::tempdir().unwrap();
                let agreement = Case::scene(&name, &scene).pdf_agreement(dir.path());
                let (w, h) = (scene.settings().width, scene.settings().height);
                eprintln!(
                    "{name}: PDF at {w} × {h} IoU {:.4}, mean delta {:.3}",
                    agreement.iou, agreement.mean_delta
                );
                if !agreement.passes() {
                    short.push(format!("{name} (PDF {agreement:?})"));
                }
            }
            short
        })
        .collect();
    assert!(short.is_empty(), "presets that miss the bar: {short:?}");
}

/// At the slide size: under a second each as SVG, small files, usvg parses
/// the SVG without a warning, pdftoppm opens the PDF, and the bytes are the
/// same twice and with one or four threads.
#[test]
fn every_preset_is_quick_valid_and_deterministic() {
    let pdf = have_pdftoppm();
    let dir = tempfile::tempdir().unwrap();
    let pool = |threads| rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let (one, four) = (pool(1), pool(4));
    for (name, scene) in vector_presets() {
        let start = Instant::now();
        let figure = four.install(|| draw_scene(&scene, 0, &Options::default())).unwrap();
        let svg = gimbal::vector::svg::to_svg(&figure);
        let seconds = start.elapsed().as_secs_f64();
        let pdf_bytes = gimbal::vector::pdf::to_pdf(&figure);
        eprintln!("{name}: {seconds:.3} s, SVG {} B, PDF {} B", svg.len(), pdf_bytes.len());
        assert!(seconds < 1.0, "{name}: {seconds:.3} s as SVG");
        crate::vector_support::parse_svg(&svg);
        let again = one.install(|| draw_scene(&scene, 0, &Options::default())).unwrap();
        assert_eq!(
            (svg.as_str(), pdf_bytes.as_slice()),
            (gimbal::vector::svg::to_svg(&again).as_str(), gimbal::vector::pdf::to_pdf(&again).as_slice()),
            "{name}: the same bytes with one thread as with four"
        );
        if pdf {
            rasterize_pdf(&pdf_bytes, 64, 36, 1, false, dir.path());
        }
    }
}

#[test]
fn gimbal_figure_writes_a_preset_as_svg_and_pdf_by_extension() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["rotation_2d.svg", "rotation_2d.pdf"] {
        let path = dir.path().join(name);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_gimbal"))
            .args(["figure", "rotation_2d", "-o", path.to_str().unwrap(), "--size", "320x180"])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let bytes = std::fs::read(&path).unwrap();
        if name.ends_with(".svg") {
            let text = String::from_utf8(bytes).unwrap();
            assert!(text.starts_with("<svg") && text.contains("width=\"320\""), "{text}");
            // Labels are outlines with their source text kept for search and screen readers.
            assert!(
                text.contains("aria-label=\"$\\theta$\"") && text.contains("<title>$\\theta$</title>"),
                "{text}"
            );
            crate::vector_support::parse_svg(&text);
        } else {
            assert!(bytes.starts_with(b"%PDF-"));
            assert!(String::from_utf8_lossy(&bytes).contains("/ActualText"), "the PDF keeps the text");
        }
    }
}

/// The surfaces of `figure` as one black path: every region's contours in a
/// single non-zero fill, so no two anti-aliased fills meet anywhere.
fn as_one_path(figure: &Figure) -> Figure {
    let contours: Vec<Vec<glam::DVec2>> = figure
        .shapes
        .iter()
        .flat_map(|shape| match shape {
            Shape::Surfaces { regions, .. } => regions.iter().flat_map(|r| r.contours.clone()).collect(),
            _ => Vec::new(),
        })
        .collect();
    let black = Paint { rgb: [0; 3], alpha: 255 };
    Figure { shapes: vec![Shape::Fill { paint: black, contours }], ..figure.clone() }
}

/// Small Fs (`hierarchy`), an F flattened into slivers (`op_ortho`), thin rings
/// (`gimbal_lock`) and wings (`yaw_pitch_roll`) have regions meeting within a
/// pixel of the outline everywhere. Filled one by one, two anti-aliased fills
/// that each cover part of an edge pixel let the background through
/// (conflation: IoU 0.989–0.994 before the clip). Drawn inside a clip to their
/// union, the silhouette is anti-aliased once: it agrees with the same regions
/// filled as one path, and with the z-buffer.
#[test]
fn thin_silhouettes_are_antialiased_once_as_one_path() {
    let mut scenes = Vec::new();
    for name in ["op_ortho", "hierarchy"] {
        scenes.push((name, load(format!("assets/scenes/golden/{name}.toml"))));
    }
    for name in ["gimbal_lock", "yaw_pitch_roll"] {
        let mut scene = load(format!("assets/scenes/figures/{name}.toml"));
        scene.set_settings(Settings { width: 640, height: 360, ..*scene.settings() });
        scenes.push((name, scene));
    }
    for case in scenes.iter().map(|(name, scene)| Case::scene(name, scene)) {
        let iou = |figure: &Figure| {
            let image = rasterize_svg(&gimbal::vector::svg::to_svg(figure), 1.0);
            let (mut both, mut either) = (0u64, 0u64);
            for (p, q) in case.reference_silhouette.pixels().iter().zip(image.pixels()) {
                both += u64::from(p.alpha().min(q.alpha()));
                either += u64::from(p.alpha().max(q.alpha()));
            }
            both as f64 / either as f64
        };
        let (regions, one) = (iou(&case.figure_silhouette), iou(&as_one_path(&case.figure_silhouette)));
        eprintln!("{}: silhouette IoU as regions {regions:.4}, as one path {one:.4}", case.name);
        assert!(one >= 0.995, "{}: the geometry itself differs: {one}", case.name);
        assert!(regions >= 0.995, "{}: the clipped regions' silhouette: {regions}", case.name);
        assert!((regions - one).abs() <= 5e-4, "{}: as regions {regions}, as one path {one}", case.name);
    }
}

/// A unit cube in an OBJ whose material is a translucent glass (`d 0.5`).
fn glass_cube(dir: &Path) -> Mesh {
    std::fs::write(dir.join("glass.mtl"), "newmtl glass\nKd 0.2 0.4 0.9\nd 0.5\n").unwrap();
    let mut obj = String::from("mtllib glass.mtl\nusemtl glass\n");
    for z in [-0.5, 0.5] {
        for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)] {
            obj += &format!("v {x} {y} {z}\n");
        }
    }
    // Counter-clockwise seen from outside.
    obj += "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 1 2 6 5\nf 4 8 7 3\n";
    std::fs::write(dir.join("glass.obj"), obj).unwrap();
    Mesh::load_obj(&dir.join("glass.obj")).unwrap()
}

/// The z-buffer draws a material's `d` opaque (docs/obj-support.md), and so
/// does the vector figure: a glass cube half in front of an opaque one agrees
/// with the PNG in SVG and PDF, and neither file holds an opacity.
#[test]
fn obj_material_opacity_is_drawn_opaque_as_in_the_png() {
    let dir = tempfile::tempdir().unwrap();
    let glass = glass_cube(dir.path());
    assert_eq!(glass.materials().iter().map(|m| m.opacity).collect::<Vec<_>>(), [0.5], "d was read");
    let opaque = gimbal::mesh::primitives::cube();
    let mut frame = cube_frame(&opaque);
    let model = Mat4::from_translation(Vec3::new(0.5, 0.4, 0.6));
    frame.items.push(DrawItem { mesh: &glass, model, shading: Shading::Flat, color: None });
    let case = Case::frame("glass_over_opaque", frame);
    case.check(have_pdftoppm());
    let svg = gimbal::vector::svg::to_svg(&case.figure);
    assert!(!svg.contains("opacity"), "no opacity in the SVG");
    let pdf = String::from_utf8_lossy(&gimbal::vector::pdf::to_pdf(&case.figure)).into_owned();
    assert!(!pdf.contains("/ca "), "no fill opacity in the PDF");
}
