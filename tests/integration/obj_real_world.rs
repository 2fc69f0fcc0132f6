//! OBJ and MTL files as real exporters write them (LightWave, 3ds Max, Meshlab,
//! scanners): Latin-1 and UTF-16 text, Windows texture paths, `usemtl` without a name,
//! concave polygons, vertex colors, `l` and `p` elements, TGA and BMP textures.
//! Every file is built here; none is copied from another project.

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

use gimbal::color::{linear_to_srgb8, srgb_to_linear};
use gimbal::light::Lighting;
use gimbal::mesh::{LoadOptions, LoadReport, Mesh};
use gimbal::passes::{Options, Raster, Surfaces, Wireframe, render_frame};
use gimbal::raster::painter::render_painter;
use gimbal::raster::{Background, DrawItem, Frame, Settings, Shading, Ssaa, render};
use glam::{Mat4, Vec3};
use tiny_skia::Pixmap;

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn load(path: &Path) -> (Mesh, LoadReport) {
    Mesh::load_obj_with(path, &LoadOptions::default()).unwrap_or_else(|error| panic!("{error}"))
}

/// A frame seeing x, y ∈ −1..1 orthographically on `side × side` pixels (pixel
/// `(i, j)` covers x ∈ −1 + 2i/side .. , y from the top), depth 0..2 in front of the
/// eye, one sample per pixel, black background.
fn frame<'a>(items: Vec<DrawItem<'a>>, side: u32) -> Frame<'a> {
    Frame {
        items,
        view: Mat4::IDENTITY,
        projection: glam::camera::rh::proj::directx::orthographic(-1.0, 1.0, -1.0, 1.0, 0.0, 2.0),
        lighting: Lighting::default(),
        settings: Settings {
            width: side,
            height: side,
            ssaa: Ssaa::X1,
            background: Background::Color(gimbal::color::LinearRgba::opaque(Vec3::ZERO)),
            ..Settings::default()
        },
    }
}

fn unlit(mesh: &Mesh, model: Mat4, color: Option<Vec3>) -> DrawItem<'_> {
    DrawItem { mesh, model, shading: Shading::Unlit, color }
}

fn rgb(image: &Pixmap, x: u32, y: u32) -> [u8; 3] {
    let p = image.pixel(x, y).unwrap();
    [p.red(), p.green(), p.blue()]
}

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#[test]
fn latin1_comments_and_names_load_with_one_warning_per_file() {
    let dir = tempfile::tempdir().unwrap();
    // 0xE9 is `é` in Latin-1 and not valid UTF-8 on its own.
    write(dir.path(), "caf.mtl", b"# Mat\xe9riaux\nnewmtl caf\xe9\nKd 1 0 0\n# fin \xe9\n");
    let obj = [
        b"# export\xe9 par 3ds Max\nmtllib caf.mtl\n".as_slice(),
        TRIANGLE.as_bytes(),
        b"usemtl caf\xe9\nf 1 2 3\n",
    ]
    .concat();
    let path = write(dir.path(), "cafe.obj", obj);
    let (mesh, report) = load(&path);
    assert_eq!(mesh.materials()[0].name, "caf\u{e9}");
    assert_eq!(mesh.materials()[0].diffuse, Vec3::X);
    assert_eq!(mesh.parts()[0].material, Some(0), "usemtl and newmtl decode alike, so they match");
    assert_eq!(report.warnings.len(), 2, "{:?}", report.warnings);
    assert!(report.warnings[0].starts_with(&format!("{}:1: ", path.display())), "{:?}", report.warnings);
    assert!(report.warnings[0].contains("Latin-1") && report.warnings[0].contains("1 other line"));
    assert!(report.warnings[1].starts_with(&format!("{}:1: ", dir.path().join("caf.mtl").display())));
}

#[test]
fn a_latin1_byte_in_a_number_is_still_an_error_naming_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "bad.obj", b"v 0 0 0\nv 1 0 0\nv 0 1\xe9 0\nf 1 2 3\n");
    let error = Mesh::load_obj(&path).unwrap_err().to_string();
    // Read as Latin-1, the line is still refused for what matters: its number.
    assert_eq!(error, format!("{}:3: `v` expects numbers, found `1\u{e9}`", path.display()));
}

#[test]
fn utf16_files_with_a_byte_order_mark_load_in_both_byte_orders() {
    let text = format!("# \u{e9}t\u{e9}\r\n{TRIANGLE}f 1 2 3\r\n");
    let units: Vec<u16> = std::iter::once(0xfeff).chain(text.encode_utf16()).collect();
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in [
        ("le.obj", units.iter().flat_map(|u| u.to_le_bytes()).collect::<Vec<u8>>()),
        ("be.obj", units.iter().flat_map(|u| u.to_be_bytes()).collect()),
    ] {
        let (mesh, report) = load(&write(dir.path(), name, bytes));
        assert_eq!(mesh.positions(), [Vec3::ZERO, Vec3::X, Vec3::Y], "{name}");
        assert!(report.warnings.is_empty(), "{name}: {:?}", report.warnings);
    }
}

/// A 2×1 texture: a red texel then a blue one, as an uncompressed 24-bit TGA.
fn tga_red_blue() -> Vec<u8> {
    // Header: no id, no color map, type 2 (true color), origin top-left (bit 5 of byte 17).
    let mut tga = vec![0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, 0, 24, 0x20];
    tga.extend_from_slice(&[0, 0, 255, 255, 0, 0]); // BGR red, BGR blue
    tga
}

/// The same texture as a 24-bit BMP (bottom-up rows padded to 4 bytes).
fn bmp_red_blue() -> Vec<u8> {
    let row: [u8; 8] = [0, 0, 255, 255, 0, 0, 0, 0]; // BGR red, BGR blue, 2 bytes of padding
    let mut bmp = b"BM".to_vec();
    bmp.extend_from_slice(&(54 + row.len() as u32).to_le_bytes()); // file size
    bmp.extend_from_slice(&[0, 0, 0, 0]);
    bmp.extend_from_slice(&54u32.to_le_bytes()); // pixel data offset
    bmp.extend_from_slice(&40u32.to_le_bytes()); // BITMAPINFOHEADER
    bmp.extend_from_slice(&2i32.to_le_bytes());
    bmp.extend_from_slice(&1i32.to_le_bytes());
    bmp.extend_from_slice(&1u16.to_le_bytes()); // planes
    bmp.extend_from_slice(&24u16.to_le_bytes()); // bits per pixel
    bmp.extend_from_slice(&[0; 24]); // no compression, sizes and palette left at 0
    bmp.extend_from_slice(&row);
    bmp
}

/// Loads `triangle.obj` with `mtl` as its library; returns each material's first two texels.
fn texels_of(dir: &Path, mtl: &str) -> (Vec<Option<[glam::Vec4; 2]>>, Vec<String>) {
    write(dir, "t.mtl", mtl);
    let obj = format!("mtllib t.mtl\n{TRIANGLE}vt 0 0\nusemtl a\nf 1/1 2/1 3/1\n");
    let (mesh, report) = load(&write(dir, "triangle.obj", obj));
    let texels = mesh
        .materials()
        .iter()
        .map(|m| m.diffuse_texture.as_ref().map(|t| [t.texels[0], t.texels[1]]))
        .collect();
    (texels, report.warnings)
}

const RED_BLUE: [glam::Vec4; 2] = [glam::Vec4::new(1.0, 0.0, 0.0, 1.0), glam::Vec4::new(0.0, 0.0, 1.0, 1.0)];

#[test]
fn tga_and_bmp_textures_decode() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "rb.tga", tga_red_blue());
    write(dir.path(), "rb.bmp", bmp_red_blue());
    let (texels, warnings) = texels_of(dir.path(), "newmtl a\nmap_Kd rb.tga\nnewmtl b\nmap_Kd rb.bmp\n");
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(texels, [Some(RED_BLUE), Some(RED_BLUE)]);
}

#[test]
fn windows_texture_paths_are_found_beside_the_mtl() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("maps")).unwrap();
    let png = image::RgbaImage::from_raw(2, 1, vec![255, 0, 0, 255, 0, 0, 255, 255]).unwrap();
    gimbal::golden::write_png(&dir.path().join("SpiderTex.png"), &png).unwrap();
    gimbal::golden::write_png(&dir.path().join("maps/Leg.png"), &png).unwrap();
    let mtl = "newmtl a\nmap_Kd .\\SpiderTex.png\nnewmtl b\nmap_Kd maps\\Leg.png\nnewmtl c\nmap_Kd .\\spidertex.PNG\n";
    let (texels, warnings) = texels_of(dir.path(), mtl);
    assert_eq!(texels, [Some(RED_BLUE); 3]);
    // Only the case-insensitive match is worth a warning, naming the file it used.
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains(".\\spidertex.PNG") && warnings[0].contains("SpiderTex.png"),
        "{warnings:?}"
    );
}

#[test]
fn usemtl_without_a_name_uses_the_default_material_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "m.mtl", "newmtl red\nKd 1 0 0\n");
    let obj = format!("mtllib m.mtl\n{TRIANGLE}usemtl red\nf 1 2 3\nusemtl\nf 1 3 2\n");
    let path = write(dir.path(), "m.obj", obj);
    let (mesh, report) = load(&path);
    let materials: Vec<_> = mesh.parts().iter().map(|p| (p.triangle_count, p.material)).collect();
    assert_eq!(materials, [(1, Some(0)), (1, None)]);
    assert_eq!(report.warnings.len(), 1, "{:?}", report.warnings);
    assert!(report.warnings[0].starts_with(&format!("{}:7: `usemtl` without a name", path.display())));
}

/// The vertices of a LightWave-style ring: `n` points on the outer circle, then `n`
/// on the inner one, in the plane y = 0 (x, z), counter-clockwise seen from +y.
fn ring_vertices(n: usize, outer: f64, inner: f64) -> String {
    let circle = |radius: f64| {
        (0..n).map(move |k| {
            let a = TAU * k as f64 / n as f64;
            // Counter-clockwise seen from +y: x = r cos a, z = −r sin a.
            format!("v {} 0 {}\n", radius * a.cos(), -radius * a.sin())
        })
    };
    circle(outer).chain(circle(inner)).collect()
}

#[test]
fn an_annulus_polygon_covers_the_ring_and_not_its_hole() {
    // One `f` of 66 vertices: the outer circle counter-clockwise, back to its start,
    // across to the inner circle, round it clockwise and back: the ring's outline as
    // one polygon, as LightWave writes rings.
    let (n, outer, inner) = (32, 0.9, 0.45);
    let mut face: Vec<usize> = (1..=n).collect();
    face.push(1);
    face.push(n + 1);
    face.extend((n + 2..=2 * n).rev());
    face.push(n + 1);
    assert_eq!(face.len(), 66);
    let text = format!(
        "{}f {}\n",
        ring_vertices(n, outer, inner),
        face.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
    );
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _) = load(&write(dir.path(), "ring.obj", text));

    // The exact area of the ring polygon: n triangles (r², 2π/n) per circle.
    let polygon_area = |r: f64| 0.5 * n as f64 * r * r * (TAU / n as f64).sin();
    let ring_area = polygon_area(outer) - polygon_area(inner);
    let triangles_area: f64 = (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t);
            // Counter-clockwise seen from +y: the cross product points along +y.
            f64::from((b - a).cross(c - a).y) * 0.5
        })
        .sum();
    assert!((triangles_area - ring_area).abs() < 1e-5, "triangles {triangles_area} vs ring {ring_area}");

    // Seen from +y (the ring's plane turned to face the camera), every covered pixel
    // counts. 2/side world units per pixel.
    let side = 256;
    let face_the_camera = Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2);
    let model = Mat4::from_translation(Vec3::new(0.0, 0.0, -1.0)) * face_the_camera;
    let image = render(&frame(vec![unlit(&mesh, model, Some(Vec3::ONE))], side)).unwrap().color;
    let covered = image.pixels().iter().filter(|p| p.red() == 255).count() as f64;
    let pixel_area = (2.0 / f64::from(side)).powi(2);
    let expected = ring_area / pixel_area;
    // Sampling at pixel centres errs only along the outline, and errors of opposite
    // sign cancel along it (measured: 3 pixels of 31 069). A fan from the first
    // vertex would also fill the hole, polygon_area(inner) / pixel_area ≈ 10 000
    // pixels, far beyond the tolerance of a tenth of the outline (108 pixels).
    let outline_pixels = TAU * (outer + inner) / (2.0 / f64::from(side));
    assert!((covered - expected).abs() < 0.1 * outline_pixels, "{covered} pixels, ring {expected:.0}");
    assert_eq!(rgb(&image, side / 2, side / 2), [0, 0, 0], "the hole is empty");
    let ring_middle = (side as f64 / 2.0 * (1.0 + (outer + inner) / 2.0)) as u32;
    assert_eq!(rgb(&image, ring_middle, side / 2), [255, 255, 255], "the ring is filled");
}

/// Linear color `corners` mixed by weights `w`, as an 8-bit sRGB pixel.
fn expected_pixel(w: [f32; 3], corners: [Vec3; 3]) -> [u8; 3] {
    let mixed = corners[0] * w[0] + corners[1] * w[1] + corners[2] * w[2];
    mixed.to_array().map(linear_to_srgb8)
}

/// Within one 8-bit step per channel (f32 rounding of the weights).
fn close(actual: [u8; 3], expected: [u8; 3]) -> bool {
    actual.iter().zip(expected).all(|(&a, e)| a.abs_diff(e) <= 1)
}

#[test]
fn vertex_colors_are_interpolated_in_linear_light() {
    // Corners at pixel coordinates A (2, 62), B (62, 62), C (2, 2) of a 64-pixel image
    // (exact in binary): at the centre (x, y) of a pixel, B weighs (x − 2)/60, C (62 − y)/60.
    let at = |px: f32| px / 32.0 - 1.0;
    let corners = [(2.0, 62.0), (62.0, 62.0), (2.0, 2.0)].map(|(x, y): (f32, f32)| (at(x), -at(y)));
    // File colors are sRGB-encoded, as Meshlab writes them: 0.5 is mid-grey on screen.
    let file_colors = [[1.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 1.0]];
    let text: String = corners
        .iter()
        .zip(file_colors)
        .map(|((x, y), [r, g, b])| format!("v {x} {y} -1 {r} {g} {b}\n"))
        .chain(["f 1 2 3\n".to_string()])
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let (mesh, report) = load(&write(dir.path(), "colored.obj", text));
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    let linear = file_colors.map(|c| Vec3::from_array(c.map(srgb_to_linear)));
    let weights = |x: u32, y: u32| {
        let (b, c) = ((x as f32 + 0.5 - 2.0) / 60.0, (62.0 - (y as f32 + 0.5)) / 60.0);
        [1.0 - b - c, b, c]
    };

    let image = render(&frame(vec![unlit(&mesh, Mat4::IDENTITY, None)], 64)).unwrap().color;
    // The pixels in the three corners, and half-way along each edge: mixed in linear
    // light, red and blue half and half are (188, 0, 188) on screen, not the (128, 0,
    // 128) of a mix of the sRGB codes.
    for (x, y) in [(2, 61), (60, 61), (2, 3), (31, 61), (2, 31), (31, 32)] {
        let expected = expected_pixel(weights(x, y), linear);
        assert!(close(rgb(&image, x, y), expected), "({x}, {y}): {:?} vs {expected:?}", rgb(&image, x, y));
    }
    let [r, _, b] = rgb(&image, 2, 31);
    assert!(r > 180 && b > 180, "a mix of the sRGB codes would give about 128: {r}, {b}");

    // Lit modes multiply the same interpolated color by the light: the corner hues show.
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        let item = DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading, color: None };
        let image = render(&frame(vec![item], 64)).unwrap().color;
        let ([r, g, b], [r2, _, b2]) = (rgb(&image, 2, 61), rgb(&image, 2, 3));
        assert!(r > g + 40 && r > b + 40 && b2 > r2 + 40, "{shading:?}: {:?} {:?}", [r, g, b], [r2, b2]);
    }

    // The painter has one color per triangle: the mean of the three, in linear light.
    let painter = render_painter(&frame(vec![unlit(&mesh, Mat4::IDENTITY, None)], 64)).unwrap();
    let mean = expected_pixel([1.0 / 3.0; 3], linear);
    assert!(close(rgb(&painter, 20, 44), mean), "{:?} vs {mean:?}", rgb(&painter, 20, 44));

    // A draw color overrides vertex colors, in both renderers.
    let grey = Some(Vec3::splat(0.25));
    let grey8 = [linear_to_srgb8(0.25); 3];
    assert_eq!(
        rgb(&render(&frame(vec![unlit(&mesh, Mat4::IDENTITY, grey)], 64)).unwrap().color, 20, 44),
        grey8
    );
    assert_eq!(
        rgb(&render_painter(&frame(vec![unlit(&mesh, Mat4::IDENTITY, grey)], 64)).unwrap(), 20, 44),
        grey8
    );
}

#[test]
fn a_material_overrides_vertex_colors_only_where_a_part_has_one() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "m.mtl", "newmtl green\nKd 0 1 0\n");
    // Two triangles of red vertices: the lower left one under `usemtl green`, the
    // upper right one after a `usemtl` naming nothing, so with the default material.
    let vertices = "v -1 -1 -1 1 0 0\nv 1 -1 -1 1 0 0\nv -1 1 -1 1 0 0\nv 1 1 -1 1 0 0\n";
    let text = format!("mtllib m.mtl\n{vertices}usemtl green\nf 1 2 3\nusemtl nothing\nf 2 4 3\n");
    let (mesh, _) = load(&write(dir.path(), "m.obj", text));
    let image = render(&frame(vec![unlit(&mesh, Mat4::IDENTITY, None)], 16)).unwrap().color;
    assert_eq!(rgb(&image, 2, 13), [0, 255, 0], "the material's Kd");
    assert_eq!(rgb(&image, 13, 2), [255, 0, 0], "the vertex colors");
}

/// World x or y of the centre of pixel column / row `i` in a 20-pixel frame (row 0 on top).
fn x_of(i: f32) -> f32 {
    (i + 0.5) / 10.0 - 1.0
}
fn y_of(j: f32) -> f32 {
    1.0 - (j + 0.5) / 10.0
}

#[test]
fn lines_and_points_are_drawn_at_their_pixels_and_depth_tested() {
    // A polyline (2.2, 9.5) → (18.7, 9.5) → (18.7, 17.2) in pixel coordinates, and a
    // point at the centre of pixel (5, 15), all at z = −1 (depth ½).
    let text = format!(
        "v {} {} -1\nv {} {} -1\nv {} {} -1\nv {} {} -1\nl 1 2 3\np 4\n",
        x_of(1.7),
        y_of(9.0),
        x_of(18.2),
        y_of(9.0),
        x_of(18.2),
        y_of(16.7),
        x_of(5.0),
        y_of(15.0)
    );
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _) = load(&write(dir.path(), "path.obj", text));
    let white = Some(Vec3::ONE);
    let image = render(&frame(vec![unlit(&mesh, Mat4::IDENTITY, white)], 20)).unwrap().color;
    // Columns whose centre lies in [2.2, 18.7) on row 9; rows whose centre lies in
    // [9.5, 17.2) on column 18; the 3×3 square around (5, 15).
    let mut expected: Vec<(u32, u32)> = (2..=18).map(|x| (x, 9)).chain((10..=16).map(|y| (18, y))).collect();
    expected.extend((4..=6).flat_map(|x| (14..=16).map(move |y| (x, y))));
    expected.sort();
    let mut drawn: Vec<(u32, u32)> = (0..20)
        .flat_map(|x| (0..20).map(move |y| (x, y)))
        .filter(|&(x, y)| rgb(&image, x, y) != [0, 0, 0])
        .collect();
    drawn.sort();
    assert_eq!(drawn, expected);
    // A line drawing and the painter's image show the same path.
    for (surfaces, raster) in [(Surfaces::Hidden, Raster::ZBuffer), (Surfaces::Shown, Raster::Painter)] {
        let options = Options { surfaces, raster, wireframe: None };
        let other =
            render_frame(&frame(vec![unlit(&mesh, Mat4::IDENTITY, white)], 20), &options).unwrap().color;
        assert_eq!(other.data(), image.data(), "{surfaces:?} {raster:?}");
    }

    // A red square nearer the eye (z = −0.5) over the right half hides what is behind it.
    let square = "v 0 -1 -0.5\nv 1 -1 -0.5\nv 1 1 -0.5\nv 0 1 -0.5\nf 1 2 3 4\n";
    let (square, _) = load(&write(dir.path(), "square.obj", square));
    let red = Some(Vec3::X);
    let items = vec![unlit(&square, Mat4::IDENTITY, red), unlit(&mesh, Mat4::IDENTITY, white)];
    let image = render(&frame(items, 20)).unwrap().color;
    assert_eq!(rgb(&image, 9, 9), [255, 255, 255], "left of the square: shown");
    assert_eq!(rgb(&image, 10, 9), [255, 0, 0], "behind the square: hidden");
    assert_eq!(rgb(&image, 18, 12), [255, 0, 0]);
    assert_eq!(rgb(&image, 5, 15), [255, 255, 255]);
    // Moved in front of the square (z = 0 is depth 0), the whole path shows.
    let in_front = Mat4::from_translation(Vec3::new(0.0, 0.0, 1.0));
    let items = vec![unlit(&square, Mat4::IDENTITY, red), unlit(&mesh, in_front, white)];
    let image = render(&frame(items, 20)).unwrap().color;
    assert_eq!(rgb(&image, 10, 9), [255, 255, 255]);
    assert_eq!(rgb(&image, 18, 12), [255, 255, 255]);
}

#[test]
fn point_clouds_take_their_vertex_colors() {
    let text =
        format!("v {} {} -1 1 0 0\nv {} {} -1 0 0 1\np 1 2\n", x_of(3.0), y_of(3.0), x_of(12.0), y_of(7.0));
    let dir = tempfile::tempdir().unwrap();
    let (mesh, report) = load(&write(dir.path(), "cloud.obj", text));
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    let image = render(&frame(vec![unlit(&mesh, Mat4::IDENTITY, None)], 20)).unwrap().color;
    assert_eq!(rgb(&image, 2, 4), [255, 0, 0]);
    assert_eq!(rgb(&image, 13, 6), [0, 0, 255]);
    assert_eq!(rgb(&image, 8, 8), [0, 0, 0]);
}

#[test]
fn only_a_file_with_nothing_to_draw_is_empty() {
    let dir = tempfile::tempdir().unwrap();
    for text in ["v 0 0 0\n", "# nothing\n", ""] {
        let error = Mesh::load_obj(&write(dir.path(), "e.obj", text)).unwrap_err().to_string();
        assert!(error.contains("the mesh is empty"), "{text:?}: {error}");
    }
    let error = Mesh::load_obj(&write(dir.path(), "l.obj", "v 0 0 0\nl 1\n")).unwrap_err().to_string();
    assert!(error.ends_with("l.obj:2: `l` needs at least 2 vertices, found 1"), "{error}");
}

#[test]
fn a_line_drawing_of_a_vertex_colored_mesh_colors_its_edges() {
    use gimbal::overlay::{HiddenLines, LineStyle, WireframeStyle};
    // Red corners below (rows at y = 9.5 of a 20-pixel frame), a blue one on top.
    let text = format!(
        "v {} {} -1 1 0 0\nv {} {} -1 1 0 0\nv {} {} -1 0 0 1\nf 1 2 3\n",
        x_of(2.0),
        y_of(9.0),
        x_of(17.0),
        y_of(9.0),
        x_of(2.0),
        y_of(2.0)
    );
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _) = load(&write(dir.path(), "wire.obj", text));
    let line = LineStyle { width: 1.0, hidden: HiddenLines::Removed, ..LineStyle::default() };
    let options = Options {
        surfaces: Surfaces::Hidden,
        wireframe: Some(Wireframe {
            items: vec![0],
            style: WireframeStyle { line, ..WireframeStyle::default() },
        }),
        ..Options::default()
    };
    let image = render_frame(&frame(vec![unlit(&mesh, Mat4::IDENTITY, None)], 20), &options).unwrap().color;
    // The bottom edge joins two red ends, along the centres of row 9: red.
    assert_eq!(rgb(&image, 10, 9), [255, 0, 0]);
    // The left edge joins red and blue: their mean in linear light, (188, 0, 188).
    let half = linear_to_srgb8(0.5);
    assert_eq!(rgb(&image, 2, 5), [half, 0, half]);
}

#[test]
fn colors_lines_and_points_survive_write_obj() {
    let text = "v 0 0 0 1 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0 0 0 1\nv 2 2 2 1 1 1\nf 1 2 3\nl 1 4\np 4\n";
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _) = load(&write(dir.path(), "in.obj", text));
    let path = dir.path().join("out.obj");
    mesh.write_obj(&path).unwrap();
    let (again, report) = load(&path);
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    let rendered = |mesh: &Mesh| {
        let item = unlit(
            mesh,
            Mat4::from_translation(Vec3::new(-0.5, -0.5, -1.0)) * Mat4::from_scale(Vec3::splat(0.5)),
            None,
        );
        render(&frame(vec![item], 32)).unwrap().color
    };
    let image = rendered(&again);
    assert_eq!(rendered(&mesh).data(), image.data(), "the same image from the written file");
    // Placed at −0.5..0 (pixels 8..16) and the point (2, 2, 2) at pixel (24, 8), z = 0.
    assert_eq!(rgb(&image, 24, 8), [255, 255, 255], "the point, white");
    let [r, g, b] = rgb(&image, 8, 23);
    // One sixteenth of green and blue mixed in (linear) lifts their sRGB codes to ~50.
    assert!(r == 255 && g < 80 && b < 80, "the red corner: {:?}", [r, g, b]);
}
