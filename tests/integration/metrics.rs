//! The `yiq`, `oklab` and `flip` metrics from the library, the CLI and a
//! scene's `[golden]` table, on hand-computed cases. (Agreement with the real
//! pixelmatch and flip-evaluator is `tests/metrics_reference.rs`.)

use std::path::Path;
use std::process::{Command, Output};

use gimbal::golden::{
    FlipMap, FlipPass, FlipRule, Limit, Metric, Tolerance, compare, diff_image, encode_png, load_png,
};
use gimbal::scene::Scene;
use image::{Rgba, RgbaImage};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).env_remove("CI").output().unwrap()
}

fn save(path: &Path, image: &RgbaImage) -> String {
    std::fs::write(path, encode_png(image).unwrap()).unwrap();
    path.to_str().unwrap().to_string()
}

fn with(metric: Metric) -> Tolerance {
    Tolerance { metric, ..Tolerance::exact() }
}

/// Grey 100 everywhere, and the same with pixel (20, 20) red +10. The corner
/// is further from it than FLIP's filters reach (10 + 9 pixels at 67 px/°).
fn one_red_step() -> (RgbaImage, RgbaImage) {
    let expected = RgbaImage::from_pixel(41, 41, Rgba([100, 100, 100, 255]));
    let mut actual = expected.clone();
    actual.put_pixel(20, 20, Rgba([110, 100, 100, 255]));
    (expected, actual)
}

#[test]
fn yiq_threshold_sits_where_the_formula_puts_it() {
    // Δr = 10: Y = 2.9889531, I = 5.9597799, Q = 2.1147017;
    // 0.5053·Y² + 0.299·I² + 0.1957·Q² = 16.00976…, so the pixel differs while
    // 35215·t² < 16.00976, i.e. t < 0.021322.
    let (expected, actual) = one_red_step();
    let count =
        |t| compare(&expected, &actual, &with(Metric::Yiq { threshold: t })).unwrap().differing_pixels;
    assert_eq!(count(0.0213), 1);
    assert_eq!(count(0.0214), 0);
    assert_eq!(count(0.0), 1);
}

#[test]
fn oklab_threshold_is_the_hyab_distance() {
    // Black against white is 1 in toe-corrected OKLab HyAB (no chroma).
    let black = RgbaImage::from_pixel(2, 2, Rgba([0, 0, 0, 255]));
    let white = RgbaImage::from_pixel(2, 2, Rgba([255, 255, 255, 255]));
    let count = |t| compare(&black, &white, &with(Metric::Oklab { threshold: t })).unwrap().differing_pixels;
    assert_eq!(count(0.999), 4);
    assert_eq!(count(1.001), 0);
}

#[test]
fn yiq_sees_transparent_as_white_and_oklab_sees_the_alpha() {
    let clear = RgbaImage::from_pixel(2, 2, Rgba([0, 0, 0, 0]));
    let white = RgbaImage::from_pixel(2, 2, Rgba([255, 255, 255, 255]));
    let yiq = compare(&clear, &white, &with(Metric::Yiq { threshold: 0.0 })).unwrap();
    assert_eq!(yiq.differing_pixels, 0, "pixelmatch 5–7 blend over white");
    let oklab = compare(&clear, &white, &with(Metric::Oklab { threshold: 0.05 })).unwrap();
    assert!(oklab.differing_pixels > 0, "pixelmatch 8 blends over a dark/light background");
}

#[test]
fn pixelmatch_metrics_skip_aa_in_either_image() {
    // A soft vertical edge that moves by one pixel: with --aa, pixelmatch
    // ignores the ramp pixels; without, it counts them.
    let edge = |at: u32| {
        RgbaImage::from_fn(9, 7, |x, _| match x.cmp(&at) {
            std::cmp::Ordering::Less => Rgba([255, 255, 255, 255]),
            std::cmp::Ordering::Equal => Rgba([128, 128, 128, 255]),
            std::cmp::Ordering::Greater => Rgba([0, 0, 0, 255]),
        })
    };
    let (a, b) = (edge(4), edge(5));
    let metric = Metric::Yiq { threshold: 0.1 };
    let counted = compare(&a, &b, &with(metric)).unwrap();
    let skipped = compare(&a, &b, &Tolerance { ignore_anti_aliasing: true, ..with(metric) }).unwrap();
    assert_eq!(counted.differing_pixels, 14, "columns 4 and 5 differ on 7 rows");
    assert_eq!(skipped.differing_pixels, 0);
    assert_eq!(skipped.anti_aliased_pixels, 14);
}

#[test]
fn flip_passes_on_its_mean_or_a_percentile() {
    let (expected, actual) = one_red_step();
    let rule = |pass| Metric::Flip(FlipRule { pass, ..FlipRule::default() });
    let stats = compare(&expected, &actual, &with(rule(FlipPass::Mean { max: 0.05 }))).unwrap();
    let figures = stats.flip.expect("flip figures");
    assert!(figures.mean > 0.0 && figures.mean < 0.05, "{figures:?}");
    assert!(figures.max >= figures.third_quartile && figures.third_quartile >= figures.weighted_median);
    assert!(figures.weighted_median >= figures.first_quartile);
    assert!(stats.pass);
    let strict =
        compare(&expected, &actual, &with(rule(FlipPass::Mean { max: figures.mean / 2.0 }))).unwrap();
    assert!(!strict.pass);
    let median = FlipPass::Percentile { percentile: 0.5, max: figures.weighted_median };
    assert!(compare(&expected, &actual, &with(rule(median))).unwrap().pass);
    let below = FlipPass::Percentile { percentile: 0.5, max: figures.weighted_median * 0.99 };
    assert!(!compare(&expected, &actual, &with(rule(below))).unwrap().pass);
    // The limit on differing pixels does not decide a FLIP comparison.
    let any = Tolerance { limit: Limit::MaxPixels(u64::MAX), ..with(rule(FlipPass::Mean { max: 0.0 })) };
    assert!(!compare(&expected, &actual, &any).unwrap().pass);
}

#[test]
fn flip_error_map_is_magma() {
    let (expected, actual) = one_red_step();
    let tolerance = with(Metric::Flip(FlipRule::default()));
    let map = diff_image(&expected, &actual, &tolerance).unwrap();
    let errors = FlipMap::evaluate(&expected, &actual, FlipRule::default().pixels_per_degree).unwrap();
    assert_eq!(map, errors.magma_image());
    // No error is magma's first entry, near black; the changed pixel's error
    // (about 0.03) is a later, brighter entry.
    assert_eq!(map.get_pixel(0, 0).0, [0, 0, 4, 255]);
    let centre = errors.errors[20 * 41 + 20];
    assert!(centre > 0.01, "{centre}");
    assert_ne!(map.get_pixel(20, 20).0, [0, 0, 4, 255]);
}

#[test]
fn cli_metric_flags() {
    let dir = tempfile::tempdir().unwrap();
    let (expected, actual) = one_red_step();
    let e = save(&dir.path().join("e.png"), &expected);
    let a = save(&dir.path().join("a.png"), &actual);
    let yiq = gimbal(&["diff", &e, &a, "--metric", "yiq", "--threshold", "0.0213", "--json"]);
    assert_eq!(yiq.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&yiq.stdout).unwrap();
    assert_eq!((json["metric"].as_str(), json["differing_pixels"].as_u64()), (Some("yiq"), Some(1)));
    let passes = gimbal(&["diff", &e, &a, "--metric", "yiq", "--threshold", "0.0214"]);
    assert_eq!(passes.status.code(), Some(0));

    let out = dir.path().join("flip.png");
    let flip = gimbal(&["diff", &e, &a, "--metric", "flip", "--json", "--out", out.to_str().unwrap()]);
    assert_eq!(flip.status.code(), Some(0), "{}", String::from_utf8_lossy(&flip.stderr));
    let json: serde_json::Value = serde_json::from_slice(&flip.stdout).unwrap();
    let mean = json["flip"]["mean"].as_f64().unwrap();
    assert!(mean > 0.0 && mean < 0.05, "{json}");
    assert_eq!(load_png(&out).unwrap().get_pixel(0, 0).0, [0, 0, 4, 255]);

    for (args, message) in [
        (vec!["--metric", "oklab", "--threshold", "1.5"], "oklab threshold must be a number in 0..=1"),
        (vec!["--metric", "yiq", "--percentile", "0.5"], "only applies to --metric flip"),
        (vec!["--metric", "flip", "--ppd", "0"], "pixels per degree must be a positive number"),
        (vec!["--threshold", "0.5"], "channel step 0..=255"),
        (vec!["--metric", "ssim"], "unknown metric `ssim`"),
    ] {
        let output = gimbal(&[&["diff", e.as_str(), a.as_str()][..], &args].concat());
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
}

fn scene_with_golden(golden: &str) -> Result<Scene, String> {
    let source = format!(
        "[camera]\neye = [0.0, 0.0, 3.0]\ntarget = [0.0, 0.0, 0.0]\n\n\
         [[object]]\nname = \"box\"\nprimitive = \"cube\"\n\n[golden]\n{golden}\n"
    );
    Scene::parse("golden_metric.toml", &source).map_err(|e| e.to_string())
}

#[test]
fn scene_golden_table_takes_a_metric() {
    let scene =
        scene_with_golden("metric = \"yiq\"\nthreshold = 0.2\naa = true\nreason = \"other GPUs\"").unwrap();
    let tolerance = scene.golden().tolerance();
    assert_eq!(tolerance.metric, Metric::Yiq { threshold: 0.2 });
    assert!(tolerance.ignore_anti_aliasing);

    let flip =
        scene_with_golden("metric = \"flip\"\nthreshold = 0.1\npercentile = 0.75\nppd = 40\nreason = \"r\"")
            .unwrap()
            .golden()
            .tolerance();
    assert_eq!(
        flip.metric,
        Metric::Flip(FlipRule {
            pixels_per_degree: 40.0,
            pass: FlipPass::Percentile { percentile: 0.75, max: 0.1 }
        })
    );

    // The exact metric keeps its integer channel threshold.
    let exact = scene_with_golden("threshold = 3\nreason = \"zlib\"").unwrap().golden().tolerance();
    assert_eq!((exact.metric, exact.threshold), (Metric::Exact, 3));
}

#[test]
fn scene_golden_metric_errors_name_the_place() {
    let error = scene_with_golden("metric = \"oklab\"\nthreshold = 2.0\nreason = \"r\"").unwrap_err();
    assert!(error.contains("golden_metric.toml:") && error.contains("oklab threshold must be"), "{error}");
    let error = scene_with_golden("metric = \"ssim\"\nreason = \"r\"").unwrap_err();
    assert!(error.contains("golden_metric.toml:") && error.contains("ssim"), "{error}");
    let error = scene_with_golden("threshold = 300\nreason = \"r\"").unwrap_err();
    assert!(error.contains("channel step 0..=255"), "{error}");
    // A metric other than exact is a tolerance, and needs its reason.
    let error = scene_with_golden("metric = \"yiq\"").unwrap_err();
    assert!(error.contains("reason"), "{error}");
}

#[test]
fn flip_and_counts_are_the_same_on_one_thread() {
    let expected = RgbaImage::from_fn(96, 64, |x, y| Rgba([(x * 2) as u8, (y * 3) as u8, 90, 255]));
    let actual = RgbaImage::from_fn(96, 64, |x, y| {
        let wobble = ((x * 7 + y * 13) % 9) as u8;
        Rgba([(x * 2) as u8 + wobble, (y * 3) as u8, 90 + wobble / 2, 200 + wobble])
    });
    let ppd = FlipRule::default().pixels_per_degree;
    let run = || {
        let map = FlipMap::evaluate(&expected, &actual, ppd).unwrap();
        let yiq = compare(&expected, &actual, &with(Metric::Yiq { threshold: 0.01 })).unwrap();
        let oklab = compare(&expected, &actual, &with(Metric::Oklab { threshold: 0.01 })).unwrap();
        (map, yiq, oklab)
    };
    let many = run();
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap().install(run);
    assert!(many.0.figures.mean > 0.0 && many.1.differing_pixels > 0 && many.2.differing_pixels > 0);
    assert_eq!(many, one);
}
