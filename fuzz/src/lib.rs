//! The bodies of gimbal's fuzz targets, shared by the cargo-fuzz targets in
//! `fuzz/fuzz_targets/` and by `tests/fuzz_regressions.rs`, which runs every saved
//! input under `tests/data/fuzz/<target>/` through exactly this code with no fuzzer.
//!
//! Each function takes the fuzzer's bytes, drives the library the way the CLI does
//! (files on disk, the CLI's default camera and shading, a 64×64 image) and returns
//! the error gimbal reported, if any. A panic, a hang or unbounded memory is the bug
//! being hunted; an `Err` is the expected answer to bad input.
//!
//! This file uses only `gimbal`, `glam`, `image` and `tempfile`, which both the fuzz
//! crate and gimbal's tests depend on, so it compiles in either.

use std::path::{Path, PathBuf};

use gimbal::camera::Camera;
use gimbal::golden::{Limit, Metric, Tolerance, compare, diff_image, load_png};
use gimbal::light::Lighting;
use gimbal::mesh::{LoadOptions, Mesh};
use gimbal::passes::{Options, Wireframe, render_frame};
use gimbal::raster::painter::render_painter;
use gimbal::raster::{DrawItem, Frame, Settings, Shading};
use gimbal::scene::Scene;
use gimbal::transform::op::{Op, compose};

/// The fuzzed image is 64×64: big enough for several tiles' worth of edges, small
/// enough for thousands of runs a second.
pub const SIDE: u32 = 64;

/// At most this many frames of a fuzzed scene are rendered (its first, middle and
/// last), so a 100,000-frame animation is checked without rendering it whole.
pub const FRAME_CAP: u32 = 3;

/// Decoded images above this many pixels are not compared by [`png_diff`]: two of
/// them plus the diff image stay under the fuzzer's 1 GiB memory limit. Larger
/// images are legitimate (gimbal writes up to 16384²) and their memory is the
/// documented cost, not a leak.
pub const MAX_DIFF_PIXELS: u64 = 4096 * 4096;

/// The fixtures a fuzzed scene or MTL can refer to, laid out as in `assets/`.
const FIXTURES: &[(&str, &[u8])] = &[
    ("meshes/cube.obj", include_bytes!("../../assets/meshes/cube.obj")),
    ("meshes/letter_f.obj", include_bytes!("../../assets/meshes/letter_f.obj")),
    ("meshes/textured_cube.obj", include_bytes!("../../assets/meshes/textured_cube.obj")),
    ("meshes/textured_cube.mtl", include_bytes!("../../assets/meshes/textured_cube.mtl")),
    ("textures/checker.png", include_bytes!("../../assets/textures/checker.png")),
];

/// The OBJ beside a fuzzed MTL: one quad per material name the seeds use, with UVs,
/// so diffuse colors, textures and unknown names are all reached.
const MTL_HOST_OBJ: &str = "mtllib material.mtl
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl checker
f 1/1 2/2 3/3
usemtl fuselage
f 1/1 3/3 4/4
usemtl port
f 4/4 3/3 2/2
usemtl material_0
f 2/2 1/1 4/4
";

/// A fresh folder with the fixtures in it, and where to put the fuzzed file.
fn workspace(file: &str) -> Result<(tempfile::TempDir, PathBuf), String> {
    let dir = tempfile::tempdir().map_err(|e| format!("harness: no temporary folder: {e}"))?;
    for (name, bytes) in FIXTURES {
        let path = dir.path().join(name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("harness: {e}"))?;
        }
        std::fs::write(&path, bytes).map_err(|e| format!("harness: {e}"))?;
    }
    let path = dir.path().join(file);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("harness: {e}"))?;
    }
    Ok((dir, path))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("harness: cannot write {}: {e}", path.display()))
}

/// OBJ bytes → [`Mesh::load_obj_with`] → a 64×64 render as `gimbal render mesh.obj`
/// does by default (framed camera, Phong, 4× SSAA), with a wireframe overlay, then
/// the painter's algorithm.
pub fn obj(data: &[u8]) -> Result<(), String> {
    let (_dir, path) = workspace("meshes/mesh.obj")?;
    write(&path, data)?;
    render_mesh(&path)
}

/// MTL bytes beside a fixed OBJ that uses them (`mtllib material.mtl`), loaded and
/// rendered as [`obj`] does.
pub fn mtl(data: &[u8]) -> Result<(), String> {
    let (dir, path) = workspace("meshes/material.mtl")?;
    write(&path, data)?;
    let obj = dir.path().join("meshes/host.obj");
    write(&obj, MTL_HOST_OBJ.as_bytes())?;
    render_mesh(&obj)
}

fn render_mesh(path: &Path) -> Result<(), String> {
    let (mesh, _report) = Mesh::load_obj_with(path, &LoadOptions::default()).map_err(|e| e.to_string())?;
    let frame = mesh_frame(&mesh)?;
    let wireframe = Wireframe { items: vec![0], style: Default::default() };
    let options = Options { wireframe: Some(wireframe), ..Options::default() };
    render_frame(&frame, &options).map_err(|e| e.to_string())?;
    render_painter(&frame).map_err(|e| e.to_string())?;
    Ok(())
}

/// The CLI's default view of a mesh (`gimbal render` with no camera flags).
fn mesh_frame(mesh: &Mesh) -> Result<Frame<'_>, String> {
    let bounds = mesh.bounds().ok_or("harness: a loaded mesh has no bounds")?;
    let camera = Camera::framing(bounds.min, bounds.max, Camera::DEFAULT_FOVY, 1.0)
        .map_err(|e| format!("framing the mesh: {e}"))?;
    let view = camera.view().map_err(|e| format!("the camera: {e}"))?;
    let projection = camera.projection_matrix(1.0).map_err(|e| format!("the projection: {e}"))?;
    Ok(Frame {
        items: vec![DrawItem { mesh, model: glam::Mat4::IDENTITY, shading: Shading::Phong, color: None }],
        view,
        projection,
        lighting: Lighting::default(),
        settings: Settings { width: SIDE, height: SIDE, ..Settings::default() },
    })
}

/// Scene TOML bytes → [`Scene::load`] (what `gimbal check` does) → its first,
/// middle and last frames rendered at 64×64 (as `gimbal render --size 64x64`).
/// The scene sits in `scenes/`, beside `meshes/` and `textures/` as in `assets/`.
pub fn scene(data: &[u8]) -> Result<(), String> {
    let (_dir, path) = workspace("scenes/scene.toml")?;
    write(&path, data)?;
    let mut scene = Scene::load(&path).map_err(|e| e.to_string())?;
    let settings = Settings { width: SIDE, height: SIDE, ..*scene.settings() };
    scene.set_settings(settings);
    let options = Options { wireframe: None, ..Options::default() };
    let last = scene.frame_count().saturating_sub(1);
    let mut frames = vec![0, last / 2, last];
    frames.dedup();
    for frame in frames.into_iter().take(FRAME_CAP as usize) {
        scene.render_with(frame, &options).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Op text, one op a line (as `gimbal matrix OP...` takes them) → [`Op`] → their
/// composed matrix, which must then be finite.
pub fn op(data: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(data).map_err(|e| format!("not UTF-8: {e}"))?;
    let ops =
        text.lines().map(str::parse::<Op>).collect::<Result<Vec<Op>, _>>().map_err(|e| e.to_string())?;
    for op in &ops {
        op.matrix().map_err(|e| e.to_string())?;
    }
    let matrix = compose(&ops).map_err(|e| e.to_string())?;
    assert!(matrix.is_finite(), "compose returned a non-finite matrix for {text:?}: {matrix}");
    Ok(())
}

/// Two PNGs → [`load_png`] each (as `gimbal diff A.png B.png` does) → [`compare`] and
/// [`diff_image`]. Layout: byte 0 is the channel threshold, byte 1 bit 0 turns on
/// anti-aliasing detection, bytes 2..6 the first PNG's length (u32, little-endian),
/// then the first PNG, then the second. Chunk checksums are recomputed first
/// ([`with_fixed_crcs`]), or nearly every mutation would stop at the CRC check.
pub fn png_diff(data: &[u8]) -> Result<(), String> {
    let [threshold, flags, a, b, c, d, rest @ ..] = data else {
        return Err("harness: shorter than the 6-byte header".into());
    };
    let split = (u32::from_le_bytes([*a, *b, *c, *d]) as usize).min(rest.len());
    let (first, second) = rest.split_at(split);
    let (first, second) = (with_fixed_crcs(first), with_fixed_crcs(second));
    let (first, second) = (first.as_slice(), second.as_slice());
    let (_dir, expected_path) = workspace("expected.png")?;
    let actual_path = expected_path.with_file_name("actual.png");
    write(&expected_path, first)?;
    write(&actual_path, second)?;
    for bytes in [first, second] {
        if declared_pixels(bytes) > MAX_DIFF_PIXELS {
            return Err("harness: image larger than MAX_DIFF_PIXELS".into());
        }
    }
    let expected = load_png(&expected_path).map_err(|e| e.to_string())?;
    let actual = load_png(&actual_path).map_err(|e| e.to_string())?;
    // Bits 1–2 of the flags pick the metric, so one input covers the exact,
    // pixelmatch-7 and pixelmatch-8 paths (FLIP's filters are too slow for the fuzzer's 1 s).
    let perceptual = f64::from(*threshold) / 255.0;
    let metric = match (flags >> 1) & 3 {
        1 => Metric::Yiq { threshold: perceptual },
        2 => Metric::Oklab { threshold: perceptual },
        _ => Metric::Exact,
    };
    let tolerance = Tolerance {
        threshold: *threshold,
        limit: Limit::MaxPixels(0),
        ignore_anti_aliasing: flags & 1 == 1,
        metric,
    };
    let stats = compare(&expected, &actual, &tolerance).map_err(|e| format!("{e:?}"))?;
    let image = diff_image(&expected, &actual, &tolerance).map_err(|e| format!("{e:?}"))?;
    assert_eq!(image.dimensions(), (stats.width, stats.height), "the diff image has the compared size");
    Ok(())
}

/// Width × height from a PNG's IHDR chunk (0 when the header is not there).
fn declared_pixels(png: &[u8]) -> u64 {
    let Some(header) = png.get(16..24) else { return 0 };
    let width = u32::from_be_bytes([header[0], header[1], header[2], header[3]]);
    let height = u32::from_be_bytes([header[4], header[5], header[6], header[7]]);
    u64::from(width) * u64::from(height)
}

/// `png` with the CRC of every whole chunk recomputed, so that a mutated chunk
/// reaches the decoder's checks of its contents. Bytes that are not a PNG
/// (no signature, a truncated chunk) are left as they are.
pub fn with_fixed_crcs(png: &[u8]) -> Vec<u8> {
    const SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
    let mut fixed = png.to_vec();
    if !png.starts_with(SIGNATURE) {
        return fixed;
    }
    let mut at = SIGNATURE.len();
    while let Some(length) = fixed.get(at..at + 4) {
        let length = u32::from_be_bytes([length[0], length[1], length[2], length[3]]) as usize;
        let Some(crc_at) = length.checked_add(at + 8).filter(|end| end + 4 <= fixed.len()) else { break };
        let crc = crc32(&fixed[at + 4..crc_at]);
        fixed[crc_at..crc_at + 4].copy_from_slice(&crc.to_be_bytes());
        at = crc_at + 4;
    }
    fixed
}

/// The CRC-32 of PNG chunks (ISO 3309, reflected polynomial 0xEDB88320).
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in bytes {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            crc = if crc & 1 == 1 { (crc >> 1) ^ 0xEDB8_8320 } else { crc >> 1 };
        }
    }
    !crc
}
