//! gimbal's `yiq`, `oklab` and `flip` metrics against the real implementations:
//! pixelmatch 7 and 8 from npm, run on node, and NVIDIA's `flip-evaluator` from
//! PyPI, on image pairs this test generates (gimbal renders at different SSAA,
//! shading and sizes, edge jitter as another rasterizer would give, translucent
//! and fully transparent regions, noise, one-pixel shifts, 1×1 and 4096×2160).
//!
//! `.ci/deps/metrics.sh` installs the references into `$GIMBAL_METRICS_DEPS`
//! (default `<temp dir>/gimbal-metrics-deps`). Without them the test skips with
//! a message, except under CI (`CI=true`), where a missing reference fails it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use gimbal::golden::{FlipMap, FlipRule, Limit, Metric, Tolerance, compare, straight_rgba_from_pixmap};
use gimbal::scene::Scene;
use image::{Rgba, RgbaImage};
use rayon::prelude::*;

/// The thresholds the issue asks for.
const THRESHOLDS: [f64; 4] = [0.0, 0.05, 0.1, 0.2];

/// Where the references live, or why they cannot be used.
struct References {
    node_modules: PathBuf,
    python: PathBuf,
}

fn deps_dir() -> PathBuf {
    std::env::var_os("GIMBAL_METRICS_DEPS")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("gimbal-metrics-deps"))
}

fn find_references() -> Result<References, String> {
    let deps = deps_dir();
    let node_modules = deps.join("node").join("node_modules");
    for package in ["pm7", "pm8", "pngjs"] {
        if !node_modules.join(package).join("package.json").is_file() {
            return Err(format!("npm package `{package}` is not in {}", node_modules.display()));
        }
    }
    let runs =
        |program: &Path, arg: &str| Command::new(program).arg(arg).output().is_ok_and(|o| o.status.success());
    if !runs(Path::new("node"), "--version") {
        return Err("`node` is not on PATH".into());
    }
    let python = deps.join("venv").join("bin").join("python");
    if !Command::new(&python)
        .args(["-c", "import flip_evaluator, numpy"])
        .output()
        .is_ok_and(|o| o.status.success())
    {
        return Err(format!("{} cannot import flip_evaluator and numpy", python.display()));
    }
    Ok(References { node_modules, python })
}

/// The references, or `None` after saying why this run skips; under CI a panic.
fn references_or_skip() -> Option<References> {
    match find_references() {
        Ok(references) => Some(references),
        Err(why) if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("CI=true but the metric references are missing: {why}; run .ci/deps/metrics.sh")
        }
        Err(why) => {
            say_skipped(&format!(
                "SKIPPED metrics_reference: {why}. Run .ci/deps/metrics.sh to install pixelmatch 7/8 and flip-evaluator."
            ));
            None
        }
    }
}

// ---------------------------------------------------------------- image pairs

/// A small xorshift generator: the pairs are the same on every run.
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn offset(&mut self, amplitude: i32) -> i32 {
        self.below(2 * amplitude as u64 + 1) as i32 - amplitude
    }
}

/// A torus scene with the given output size, SSAA, shading, background and rotation.
fn render(size: [u32; 2], ssaa: u32, shading: &str, background: &str, rotate_deg: f32) -> RgbaImage {
    let source = format!(
        r##"
[output]
size = [{w}, {h}]
background = "{background}"
ssaa = {ssaa}
cull = "back"

[camera]
eye = [1.8, 1.4, 3.6]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov = "40deg"
near = 0.1
far = 50.0

[[light]]
kind = "directional"
direction = [-1.0, -2.0, -1.5]
color = "#ffffff"
intensity = 0.9

[[light]]
kind = "ambient"
color = "#ffffff"
intensity = 0.15

[[object]]
name = "torus"
primitive = "torus"
color = "#4f8fd6"
shading = "{shading}"
transform = ["rotate-x {rotate_deg}deg", "rotate-z 20deg", "scale 0.85"]

[[object]]
name = "cube"
primitive = "cube"
color = "#e0a040"
shading = "{shading}"
transform = ["scale 0.35", "rotate-y 30deg", "translate 0.9 0.6 -0.4"]
"##,
        w = size[0],
        h = size[1],
    );
    let scene = Scene::parse("metrics_reference.toml", &source).expect("test scene parses");
    straight_rgba_from_pixmap(&scene.render(0).expect("test scene renders").color)
}

/// Whether `(x, y)` differs from any 4-neighbour: an edge pixel.
fn is_edge(image: &RgbaImage, x: u32, y: u32) -> bool {
    let here = image.get_pixel(x, y);
    let (w, h) = image.dimensions();
    [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)].iter().any(|(dx, dy)| {
        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
        nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64 && image.get_pixel(nx as u32, ny as u32) != here
    })
}

/// Another rasterizer's edges: every edge pixel's colour (and alpha, when
/// translucent) moved by up to `amplitude`, flat interiors untouched.
fn jitter_edges(image: &RgbaImage, amplitude: i32, seed: u64) -> RgbaImage {
    let mut noise = Noise(seed);
    let mut out = image.clone();
    for (x, y, pixel) in out.enumerate_pixels_mut() {
        if is_edge(image, x, y) {
            let alpha_too = pixel.0[3] < 255;
            for c in 0..if alpha_too { 4 } else { 3 } {
                pixel.0[c] = (i32::from(pixel.0[c]) + noise.offset(amplitude)).clamp(0, 255) as u8;
            }
        }
    }
    out
}

/// Noise of up to `amplitude` on every colour channel of every pixel.
fn add_noise(image: &RgbaImage, amplitude: i32, seed: u64) -> RgbaImage {
    let mut noise = Noise(seed);
    let mut out = image.clone();
    for pixel in out.pixels_mut() {
        for c in 0..3 {
            pixel.0[c] = (i32::from(pixel.0[c]) + noise.offset(amplitude)).clamp(0, 255) as u8;
        }
    }
    out
}

/// The image moved by `(dx, dy)` pixels, the uncovered border repeating the edge.
fn shift(image: &RgbaImage, dx: i64, dy: i64) -> RgbaImage {
    let (w, h) = image.dimensions();
    RgbaImage::from_fn(w, h, |x, y| {
        let sx = (x as i64 - dx).clamp(0, w as i64 - 1) as u32;
        let sy = (y as i64 - dy).clamp(0, h as i64 - 1) as u32;
        *image.get_pixel(sx, sy)
    })
}

/// A synthetic image with a colour gradient, a translucent band whose alpha
/// ramps, a fully transparent block, and a soft-edged disc.
fn layered(width: u32, height: u32, variant: u32) -> RgbaImage {
    RgbaImage::from_fn(width, height, |x, y| {
        let (fx, fy) = (x as f32 / width as f32, y as f32 / height as f32);
        let (cx, cy) = (fx - 0.6 - variant as f32 * 0.004, fy - 0.5);
        let disc = ((0.25 - (cx * cx + cy * cy).sqrt()) * width as f32).clamp(0.0, 1.0);
        let base = [(fx * 255.0) as u8, (fy * 200.0) as u8, 90u8];
        if fy > 0.8 && fx < 0.3 {
            // fully transparent: colour bytes that encoders disagree about
            return Rgba([(x * 7 + variant) as u8, (y * 3) as u8, 200, 0]);
        }
        if fy < 0.25 {
            let alpha = ((fx * 255.0) as u32 + variant * 3).min(255) as u8;
            return Rgba([220, 40, 40 + variant as u8, alpha]);
        }
        let mix = |a: u8, b: u8| (f32::from(a) * (1.0 - disc) + f32::from(b) * disc).round() as u8;
        Rgba([mix(base[0], 30), mix(base[1], 220), mix(base[2], 120), 255])
    })
}

/// Stripes of pure colours one to three pixels wide on grey, with one-pixel AA ramps.
fn thin_lines(width: u32, height: u32, offset: u32) -> RgbaImage {
    RgbaImage::from_fn(width, height, |x, y| {
        let phase = (x + y / 3 + offset) % 11;
        match phase {
            0 => Rgba([170, 170, 170, 255]),
            1 | 2 => Rgba([0, 0, 0, 255]),
            3 => Rgba([120, 120, 120, 255]),
            6 => Rgba([255, 0, 0, 255]),
            7 => Rgba([0, 255, 0, 255]),
            _ => Rgba([200, 200, 200, 255]),
        }
    })
}

/// A pair of images to compare and the thresholds to compare them at.
struct Pair {
    name: String,
    expected: RgbaImage,
    actual: RgbaImage,
}

fn pair(name: &str, expected: RgbaImage, actual: RgbaImage) -> Pair {
    Pair { name: name.into(), expected, actual }
}

fn pairs() -> Vec<Pair> {
    let sq = [160, 120];
    let phong4 = render(sq, 4, "phong", "#f4f1ea", 55.0);
    let clear4 = render(sq, 4, "phong", "transparent", 55.0);
    let odd1 = render([97, 61], 1, "gouraud", "#202830", 55.0);
    let mut list = vec![
        pair("ssaa1_vs_ssaa4", render(sq, 1, "phong", "#f4f1ea", 55.0), phong4.clone()),
        pair("ssaa4_vs_ssaa16", phong4.clone(), render(sq, 16, "phong", "#f4f1ea", 55.0)),
        pair(
            "flat_vs_gouraud",
            render(sq, 4, "flat", "#f4f1ea", 55.0),
            render(sq, 4, "gouraud", "#f4f1ea", 55.0),
        ),
        pair("gouraud_vs_phong", render(sq, 4, "gouraud", "#f4f1ea", 55.0), phong4.clone()),
        pair(
            "unlit_vs_normals",
            render(sq, 4, "unlit", "#f4f1ea", 55.0),
            render(sq, 4, "normals", "#f4f1ea", 55.0),
        ),
        pair("rotated_half_degree", phong4.clone(), render(sq, 4, "phong", "#f4f1ea", 55.5)),
        pair("odd_size_ssaa1_vs_4", odd1.clone(), render([97, 61], 4, "gouraud", "#202830", 55.0)),
        pair("transparent_ssaa1_vs_4", render(sq, 1, "phong", "transparent", 55.0), clear4.clone()),
        pair("transparent_rotated", clear4.clone(), render(sq, 4, "phong", "transparent", 56.0)),
        pair(
            "translucent_bg_ssaa",
            render(sq, 1, "flat", "#3060c080", 55.0),
            render(sq, 4, "flat", "#3060c080", 55.0),
        ),
        pair("edges_jitter_2", phong4.clone(), jitter_edges(&phong4, 2, 1)),
        pair("edges_jitter_12", phong4.clone(), jitter_edges(&phong4, 12, 2)),
        pair("edges_jitter_40", phong4.clone(), jitter_edges(&phong4, 40, 3)),
        pair("transparent_edges_jitter", clear4.clone(), jitter_edges(&clear4, 10, 4)),
        pair("noise_2", phong4.clone(), add_noise(&phong4, 2, 5)),
        pair("noise_30", phong4.clone(), add_noise(&phong4, 30, 6)),
        pair("odd_noise_6", odd1.clone(), add_noise(&odd1, 6, 7)),
        pair("shift_x_1", phong4.clone(), shift(&phong4, 1, 0)),
        pair("shift_y_1", phong4.clone(), shift(&phong4, 0, 1)),
        pair("shift_xy_transparent", clear4.clone(), shift(&clear4, 1, 1)),
        pair("layered_variant", layered(128, 96, 0), layered(128, 96, 1)),
        pair("layered_variant_far", layered(128, 96, 0), layered(128, 96, 9)),
        pair("thin_lines_shift", thin_lines(90, 40, 0), thin_lines(90, 40, 1)),
        pair("thin_lines_noise", thin_lines(90, 40, 0), add_noise(&thin_lines(90, 40, 0), 20, 8)),
        pair("identical", phong4.clone(), phong4.clone()),
        pair(
            "black_vs_white",
            RgbaImage::from_pixel(16, 16, Rgba([0, 0, 0, 255])),
            RgbaImage::from_pixel(16, 16, Rgba([255, 255, 255, 255])),
        ),
        pair(
            "near_black",
            RgbaImage::from_fn(64, 8, |x, y| Rgba([(x % 5) as u8, (y % 3) as u8, (x / 8) as u8, 255])),
            RgbaImage::from_fn(64, 8, |x, y| Rgba([(x % 4) as u8, (y % 2) as u8, (x / 9) as u8, 255])),
        ),
        pair(
            "same_colour_other_alpha",
            RgbaImage::from_fn(40, 20, |x, _| Rgba([255, 0, 0, (x * 6) as u8])),
            RgbaImage::from_fn(40, 20, |x, _| Rgba([255, 0, 0, (x * 6 + 3) as u8])),
        ),
        pair(
            "transparent_vs_white",
            RgbaImage::from_pixel(12, 12, Rgba([0, 0, 0, 0])),
            RgbaImage::from_pixel(12, 12, Rgba([255, 255, 255, 255])),
        ),
        pair(
            "one_pixel",
            RgbaImage::from_pixel(1, 1, Rgba([10, 200, 30, 255])),
            RgbaImage::from_pixel(1, 1, Rgba([40, 180, 30, 255])),
        ),
        pair(
            "one_pixel_translucent",
            RgbaImage::from_pixel(1, 1, Rgba([10, 200, 30, 90])),
            RgbaImage::from_pixel(1, 1, Rgba([10, 200, 30, 255])),
        ),
        pair(
            "one_by_three",
            RgbaImage::from_fn(1, 3, |_, y| Rgba([0, 0, (y * 100) as u8, 255])),
            RgbaImage::from_fn(1, 3, |_, y| Rgba([0, 0, (y * 90) as u8, 255])),
        ),
    ];
    let big = render([4096, 2160], 1, "phong", "#f4f1ea", 55.0);
    let big_jittered = jitter_edges(&big, 8, 9);
    list.push(pair("4096x2160_edges_jitter", big, big_jittered));
    list
}

// ---------------------------------------------------------------- running the references

fn write_png(path: &Path, image: &RgbaImage) {
    gimbal::golden::write_png(path, image).unwrap_or_else(|e| panic!("{e}"));
}

/// gimbal's count under `metric`, as pixelmatch returns it.
fn gimbal_count(pair: &Pair, metric: Metric, include_aa: bool) -> u64 {
    let tolerance =
        Tolerance { threshold: 0, limit: Limit::MaxPixels(0), ignore_anti_aliasing: !include_aa, metric };
    compare(&pair.expected, &pair.actual, &tolerance).expect("same sizes").differing_pixels
}

fn run_json(command: &mut Command) -> serde_json::Value {
    let output = command.output().unwrap_or_else(|e| panic!("running {command:?}: {e}"));
    assert!(output.status.success(), "{command:?} failed:\n{}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).expect("the reference prints JSON")
}

#[test]
fn counts_and_flip_means_equal_the_reference_implementations() {
    let Some(references) = references_or_skip() else { return };
    let pairs = pairs();
    assert!(pairs.len() >= 30, "the issue asks for at least 30 pairs");
    let dir = tempfile::tempdir().unwrap();
    let script_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests").join("metrics_reference");

    // The pairs are independent: written and FLIP-mapped in parallel, listed in order.
    let (manifest, flips): (Vec<serde_json::Value>, Vec<f64>) = pairs
        .par_iter()
        .map(|pair| {
            let expected = dir.path().join(format!("{}.expected.png", pair.name));
            let actual = dir.path().join(format!("{}.actual.png", pair.name));
            write_png(&expected, &pair.expected);
            write_png(&actual, &pair.actual);
            let map = FlipMap::evaluate(&pair.expected, &pair.actual, FlipRule::default().pixels_per_degree)
                .expect("same sizes");
            let raw = dir.path().join(format!("{}.flip.f32", pair.name));
            let bytes: Vec<u8> = map.errors.iter().flat_map(|e| e.to_le_bytes()).collect();
            std::fs::write(&raw, bytes).unwrap();
            let entry = serde_json::json!({
                "name": pair.name, "expected": expected, "actual": actual,
                "gimbal_map": raw, "thresholds": THRESHOLDS,
            });
            (entry, map.figures.mean)
        })
        .unzip();
    let flips: BTreeMap<&str, f64> = pairs.iter().map(|p| p.name.as_str()).zip(flips).collect();
    let manifest_path = dir.path().join("manifest.json");
    std::fs::write(&manifest_path, serde_json::to_vec(&manifest).unwrap()).unwrap();

    // The two references run at the same time: each is one process over every pair.
    let (pixelmatch, reference_flip) = std::thread::scope(|scope| {
        let pixelmatch = scope.spawn(|| {
            run_json(
                Command::new("node")
                    .arg(script_dir.join("pixelmatch.mjs"))
                    .arg(&references.node_modules)
                    .arg(&manifest_path),
            )
        });
        let flip = run_json(
            Command::new(&references.python).arg(script_dir.join("flip_mean.py")).arg(&manifest_path),
        );
        (pixelmatch.join().expect("the pixelmatch run"), flip)
    });
    eprintln!(
        "references: pixelmatch {} and {}, flip-evaluator {}",
        pixelmatch["versions"]["pm7"], pixelmatch["versions"]["pm8"], reference_flip["version"]
    );
    assert!(pixelmatch["versions"]["pm7"].as_str().is_some_and(|v| v.starts_with("7.")));
    assert!(pixelmatch["versions"]["pm8"].as_str().is_some_and(|v| v.starts_with("8.")));

    // Per pair: its mismatches, settings compared, settings with differences, log line.
    let checked: Vec<(Vec<String>, usize, usize, String)> = pairs
        .par_iter()
        .map(|pair| {
            let mut mismatches = Vec::new();
            let (mut compared, mut nonzero) = (0, 0);
            let counts = &pixelmatch["pairs"][&pair.name];
            for (key, metric_of) in [
                ("pm7", (|t| Metric::Yiq { threshold: t }) as fn(f64) -> Metric),
                ("pm8", |t| Metric::Oklab { threshold: t }),
            ] {
                for row in counts[key].as_array().expect("counts per setting") {
                    let threshold = row[0].as_f64().unwrap();
                    let include_aa = row[1].as_bool().unwrap();
                    let theirs = row[2].as_u64().unwrap();
                    let ours = gimbal_count(pair, metric_of(threshold), include_aa);
                    compared += 1;
                    nonzero += usize::from(theirs > 0);
                    if ours != theirs {
                        mismatches.push(format!(
                            "{} {key} threshold {threshold} includeAA {include_aa}: gimbal {ours}, pixelmatch {theirs}",
                            pair.name
                        ));
                    }
                }
            }
            let flip = &reference_flip["pairs"][&pair.name];
            let (theirs, ours) = (flip["mean"].as_f64().unwrap(), flips[pair.name.as_str()]);
            let worst_pixel = flip["max_pixel_difference"].as_f64().unwrap();
            let line = format!(
                "{:<28} FLIP mean gimbal {ours:.8} reference {theirs:.8}, worst pixel {worst_pixel:.2e}",
                pair.name
            );
            if (ours - theirs).abs() > 1e-4 {
                mismatches.push(format!("{} FLIP mean: gimbal {ours}, flip-evaluator {theirs}", pair.name));
            }
            // Not asked for, but the whole map agrees too: f32 rounding only.
            if worst_pixel > 1e-3 {
                mismatches.push(format!("{} FLIP map: a pixel differs by {worst_pixel}", pair.name));
            }
            (mismatches, compared, nonzero, line)
        })
        .collect();
    let mut mismatches = Vec::new();
    let (mut compared, mut nonzero) = (0, 0);
    for (pair_mismatches, pair_compared, pair_nonzero, line) in checked {
        eprintln!("{line}");
        mismatches.extend(pair_mismatches);
        compared += pair_compared;
        nonzero += pair_nonzero;
    }
    eprintln!("{compared} pixelmatch counts compared on {} pairs", pairs.len());
    assert!(
        mismatches.is_empty(),
        "{} of {compared} comparisons differ:\n{}",
        mismatches.len(),
        mismatches.join("\n")
    );
    // The pairs must exercise the thresholds: most settings find differences.
    assert!(nonzero * 2 > compared, "only {nonzero} of {compared} settings found any difference");
}

/// Prints straight to the process's stderr: the test harness captures
/// `eprintln!`, and a skip must be seen even when the test "passes".
fn say_skipped(message: &str) {
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr(), "{message}");
}
