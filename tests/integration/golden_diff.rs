//! The golden library: comparison semantics, anti-aliasing, diff images,
//! the report, and the bless workflow of the suite harness.

use std::path::Path;

use gimbal::golden::{
    BlessMode, CaseOutcome, GoldenSuite, Limit, Tolerance, compare, diff_image, encode_png, load_png,
    straight_rgba_from_pixmap,
};
use image::{Rgba, RgbaImage};
use proptest::prelude::*;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Transform};

/// A deterministic, busy image: every pixel different from its neighbours.
fn noise(width: u32, height: u32, seed: u32) -> RgbaImage {
    RgbaImage::from_fn(width, height, |x, y| {
        let h = (x.wrapping_mul(73_856_093) ^ y.wrapping_mul(19_349_663) ^ seed.wrapping_mul(83_492_791))
            .wrapping_mul(2_654_435_761);
        Rgba([(h >> 24) as u8, (h >> 16) as u8, (h >> 8) as u8, 255])
    })
}

fn with_threshold(threshold: u8) -> Tolerance {
    Tolerance { threshold, ..Tolerance::exact() }
}

#[test]
fn identical_images_have_no_difference_and_infinite_psnr() {
    let image = noise(64, 48, 1);
    let stats = compare(&image, &image.clone(), &Tolerance::exact()).unwrap();
    assert_eq!(stats.differing_pixels, 0);
    assert_eq!(stats.ratio, 0.0);
    assert_eq!(stats.max_delta, 0);
    assert_eq!(stats.mean_delta, 0.0);
    assert_eq!(stats.psnr, None);
    assert!(stats.pass);
}

#[test]
fn a_change_of_exactly_n_pixels_counts_n() {
    let expected = noise(64, 48, 2);
    let mut actual = expected.clone();
    // 37 distinct positions, each with one channel flipped by 128.
    let positions: Vec<(u32, u32)> = (0..37u32).map(|i| ((i * 17) % 64, (i * 5) % 48)).collect();
    for &(x, y) in &positions {
        let mut p = *actual.get_pixel(x, y);
        p.0[(x % 3) as usize] ^= 0x80;
        actual.put_pixel(x, y, p);
    }
    let stats = compare(&expected, &actual, &Tolerance::exact()).unwrap();
    assert_eq!(stats.differing_pixels, 37);
    assert_eq!(stats.ratio, 37.0 / (64.0 * 48.0));
    assert_eq!(stats.max_delta, 128);
    assert_eq!(stats.mean_delta, 37.0 * 128.0 / (64.0 * 48.0 * 4.0));
    assert!(!stats.pass);
    // The limit is inclusive: 37 allowed passes, 36 does not.
    let allow = |n| Tolerance { limit: Limit::MaxPixels(n), ..Tolerance::exact() };
    assert!(compare(&expected, &actual, &allow(37)).unwrap().pass);
    assert!(!compare(&expected, &actual, &allow(36)).unwrap().pass);
    let ratio = |r| Tolerance { limit: Limit::max_ratio(r).unwrap(), ..Tolerance::exact() };
    assert!(compare(&expected, &actual, &ratio(37.0 / 3072.0)).unwrap().pass);
    assert!(!compare(&expected, &actual, &ratio(36.0 / 3072.0)).unwrap().pass);
}

#[test]
fn threshold_is_inclusive_on_every_channel() {
    let expected = RgbaImage::from_pixel(3, 3, Rgba([0, 0, 0, 255]));
    // Pixel (1, 1) with `channel` moved by `delta` away from opaque black.
    let changed = |channel: usize, delta: u8| {
        let mut pixel = Rgba([0, 0, 0, 255]);
        pixel.0[channel] = if channel == 3 { 255 - delta } else { delta };
        let mut actual = expected.clone();
        actual.put_pixel(1, 1, pixel);
        actual
    };
    for threshold in [0u8, 1, 7, 128, 254] {
        for channel in 0..4 {
            let tolerance = with_threshold(threshold);
            let at_t = compare(&expected, &changed(channel, threshold), &tolerance).unwrap();
            let above_t = compare(&expected, &changed(channel, threshold + 1), &tolerance).unwrap();
            assert_eq!(at_t.differing_pixels, 0, "T={threshold}, channel {channel}: delta T passes");
            assert!(at_t.pass);
            assert_eq!(above_t.differing_pixels, 1, "T={threshold}, channel {channel}: delta T+1 fails");
            assert!(!above_t.pass);
            assert_eq!(above_t.max_delta, threshold + 1);
        }
    }
}

#[test]
fn alpha_zero_in_both_is_equal_whatever_the_color_bytes() {
    let expected = RgbaImage::from_pixel(4, 4, Rgba([255, 0, 0, 0]));
    let actual = RgbaImage::from_pixel(4, 4, Rgba([0, 255, 17, 0]));
    let stats = compare(&expected, &actual, &Tolerance::exact()).unwrap();
    assert_eq!((stats.differing_pixels, stats.max_delta, stats.psnr), (0, 0, None));
    // Alpha 0 against alpha 1 is visible, so it differs.
    let mut barely = actual.clone();
    barely.put_pixel(2, 3, Rgba([0, 255, 17, 1]));
    assert_eq!(compare(&expected, &barely, &Tolerance::exact()).unwrap().differing_pixels, 1);
}

#[test]
fn sizes_must_match() {
    let error = compare(&RgbaImage::new(3, 2), &RgbaImage::new(4, 2), &Tolerance::exact()).unwrap_err();
    assert_eq!((error.expected, error.actual), ((3, 2), (4, 2)));
    assert_eq!(error.to_string(), "size mismatch: expected is 3×2, actual is 4×2");
}

/// A black rectangle with its left edge at `left` (anti-aliased) on white, plus
/// a pixel-aligned 6×6 square at (40, 10) when `square` is set.
fn edge_image(left: f32, square: bool) -> RgbaImage {
    let mut pixmap = Pixmap::new(56, 32).unwrap();
    pixmap.fill(Color::WHITE);
    let mut paint = Paint::default();
    paint.set_color(Color::BLACK);
    paint.anti_alias = true;
    let mut fill = |rect: Rect| {
        let path = PathBuilder::from_rect(rect);
        pixmap.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None);
    };
    fill(Rect::from_ltrb(left, 4.0, 30.0, 28.0).unwrap());
    if square {
        fill(Rect::from_ltrb(40.0, 10.0, 46.0, 16.0).unwrap());
    }
    straight_rgba_from_pixmap(&pixmap)
}

#[test]
fn a_subpixel_edge_shift_fails_plainly_and_passes_with_aa() {
    let expected = edge_image(10.3, false);
    let actual = edge_image(10.6, false);
    let plain = compare(&expected, &actual, &Tolerance::exact()).unwrap();
    // Only column 10 changes coverage, on each of the rectangle's 24 rows.
    assert_eq!(plain.differing_pixels, 24);
    assert!(!plain.pass);
    let aa = Tolerance { ignore_anti_aliasing: true, ..Tolerance::exact() };
    let lenient = compare(&expected, &actual, &aa).unwrap();
    assert_eq!(lenient.differing_pixels, 0);
    assert_eq!(lenient.anti_aliased_pixels, 24);
    assert!(lenient.pass);
    // The raw statistics do not depend on the AA setting.
    assert_eq!((lenient.max_delta, lenient.psnr), (plain.max_delta, plain.psnr));
}

#[test]
fn aa_mode_still_catches_a_missing_square() {
    let expected = edge_image(10.3, true);
    let actual = edge_image(10.6, false);
    let aa = Tolerance { ignore_anti_aliasing: true, ..Tolerance::exact() };
    let stats = compare(&expected, &actual, &aa).unwrap();
    assert_eq!(stats.differing_pixels, 36, "the 6×6 square is a real change");
    assert_eq!(stats.anti_aliased_pixels, 24);
    assert!(!stats.pass);
}

#[test]
fn diff_image_marks_exactly_the_differing_pixels() {
    let expected = noise(40, 30, 3);
    let mut actual = expected.clone();
    for i in 0..25u32 {
        let (x, y) = ((i * 7) % 40, (i * 11) % 30);
        actual.put_pixel(x, y, Rgba([0, 0, 0, 255]));
    }
    let stats = compare(&expected, &actual, &Tolerance::exact()).unwrap();
    let diff = diff_image(&expected, &actual, &Tolerance::exact()).unwrap();
    let red = diff.pixels().filter(|p| p.0 == [255, 0, 0, 255]).count() as u64;
    assert_eq!(red, stats.differing_pixels);
    for (x, y, p) in diff.enumerate_pixels() {
        let differs = expected.get_pixel(x, y) != actual.get_pixel(x, y);
        assert_eq!(p.0 == [255, 0, 0, 255], differs, "pixel ({x}, {y})");
        if !differs {
            // Faded grey: equal channels, light (at most 10 % of the way to black).
            assert!(p.0[0] == p.0[1] && p.0[1] == p.0[2] && p.0[0] >= 229 && p.0[3] == 255, "{p:?}");
        }
    }
}

#[test]
fn diff_image_shows_ignored_anti_aliasing_in_yellow() {
    let aa = Tolerance { ignore_anti_aliasing: true, ..Tolerance::exact() };
    let diff = diff_image(&edge_image(10.3, true), &edge_image(10.6, false), &aa).unwrap();
    let count = |c: [u8; 4]| diff.pixels().filter(|p| p.0 == c).count();
    assert_eq!(count([255, 255, 0, 255]), 24);
    assert_eq!(count([255, 0, 0, 255]), 36);
}

#[test]
fn a_pixmap_compares_like_its_png() {
    let mut pixmap = Pixmap::new(16, 16).unwrap();
    let mut paint = Paint::default();
    paint.set_color_rgba8(200, 40, 90, 150); // translucent, so demultiplying matters
    paint.anti_alias = true;
    let circle = PathBuilder::from_circle(8.0, 8.0, 5.3).unwrap();
    pixmap.fill_path(&circle, &paint, FillRule::Winding, Transform::identity(), None);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("circle.png");
    std::fs::write(&path, pixmap.encode_png().unwrap()).unwrap();
    assert_eq!(load_png(&path).unwrap(), straight_rgba_from_pixmap(&pixmap));
}

/// A PNG of `pixels` in `color` (16-bit channels in native byte order), through
/// the PNG encoder alone: `ImageBuffer::save` would compile every format's encoder into this test binary.
fn png_bytes(pixels: &[u8], width: u32, height: u32, color: image::ExtendedColorType) -> Vec<u8> {
    use image::ImageEncoder;
    let mut bytes = Vec::new();
    image::codecs::png::PngEncoder::new(&mut bytes).write_image(pixels, width, height, color).unwrap();
    bytes
}

#[test]
fn other_png_formats_are_compared_as_rgba8() {
    let dir = tempfile::tempdir().unwrap();
    // 8-bit grey without alpha becomes opaque grey.
    let grey = image::GrayImage::from_pixel(3, 2, image::Luma([77]));
    let grey_path = dir.path().join("grey.png");
    std::fs::write(&grey_path, png_bytes(grey.as_raw(), 3, 2, image::ExtendedColorType::L8)).unwrap();
    assert_eq!(load_png(&grey_path).unwrap(), RgbaImage::from_pixel(3, 2, Rgba([77, 77, 77, 255])));
    // 16-bit channels: 257 · v is exactly v in 8 bits.
    let deep = image::ImageBuffer::<Rgba<u16>, _>::from_pixel(3, 2, Rgba([257 * 10, 257 * 200, 0, 65535]));
    let deep_path = dir.path().join("deep.png");
    let deep_bytes: Vec<u8> = deep.as_raw().iter().flat_map(|v| v.to_ne_bytes()).collect();
    std::fs::write(&deep_path, png_bytes(&deep_bytes, 3, 2, image::ExtendedColorType::Rgba16)).unwrap();
    assert_eq!(load_png(&deep_path).unwrap(), RgbaImage::from_pixel(3, 2, Rgba([10, 200, 0, 255])));
}

#[test]
fn the_result_does_not_depend_on_the_thread_count() {
    let expected = noise(300, 200, 4);
    let actual = noise(300, 200, 5);
    let aa = Tolerance {
        threshold: 40,
        limit: Limit::MaxPixels(0),
        ignore_anti_aliasing: true,
        ..Tolerance::exact()
    };
    let on = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| compare(&expected, &actual, &aa).unwrap())
    };
    assert_eq!(on(1), on(3));
}

/// The naive definition, pixel by pixel, as the oracle for the fast loop.
fn naive_differing(expected: &RgbaImage, actual: &RgbaImage, threshold: u8) -> u64 {
    expected
        .pixels()
        .zip(actual.pixels())
        .filter(|(e, a)| !(e.0[3] == 0 && a.0[3] == 0))
        .filter(|(e, a)| e.0.iter().zip(&a.0).any(|(p, q)| p.abs_diff(*q) > threshold))
        .count() as u64
}

proptest! {
    #[test]
    fn the_fast_loop_agrees_with_the_naive_definition(
        width in 1u32..24,
        height in 1u32..24,
        seed in any::<u32>(),
        edits in proptest::collection::vec((any::<u16>(), any::<[u8; 4]>()), 0..40),
        threshold in any::<u8>(),
    ) {
        let expected = noise(width, height, seed);
        let mut actual = expected.clone();
        for (at, value) in edits {
            let index = u32::from(at) % (width * height);
            actual.put_pixel(index % width, index / width, Rgba(value));
        }
        let stats = compare(&expected, &actual, &with_threshold(threshold)).unwrap();
        prop_assert_eq!(stats.differing_pixels, naive_differing(&expected, &actual, threshold));
        let max = expected.as_raw().iter().zip(actual.as_raw()).map(|(p, q)| p.abs_diff(*q)).max().unwrap_or(0);
        prop_assert_eq!(stats.max_delta, max);
    }
}

// ---- the suite harness and blessing ----

fn solid(value: u8) -> RgbaImage {
    RgbaImage::from_pixel(8, 6, Rgba([value, 255 - value, 40, 255]))
}

fn write_golden(dir: &Path, name: &str, image: &RgbaImage) {
    let path = dir.join(format!("{name}.png"));
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, encode_png(image).unwrap()).unwrap();
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> =
        walk(dir).into_iter().map(|p| p.strip_prefix(dir).unwrap().display().to_string()).collect();
    names.sort();
    names
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() { out.extend(walk(&path)) } else { out.push(path) }
    }
    out
}

#[test]
fn without_bless_a_missing_golden_becomes_name_new_png_and_fails() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "kept", &solid(10));
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    assert!(suite.check("kept", &solid(10), &Tolerance::exact()).passed());
    let outcome = suite.check("rot/new_case", &solid(99), &Tolerance::exact());
    let new_path = goldens.path().join("rot/new_case.new.png");
    assert_eq!(outcome, CaseOutcome::Missing { new_golden: new_path.clone() });
    let failure = suite.finish().unwrap_err();
    assert_eq!(failure.failing.len(), 1);
    assert_eq!(failure.failing[0].0, "rot/new_case");
    assert!(failure.to_string().contains("rot/new_case"), "{failure}");
    assert!(failure.to_string().contains("index.html"), "{failure}");
    // It says exactly how to bless the new case.
    let how = "run the same tests again with GIMBAL_BLESS=rot/new_case set (GIMBAL_BLESS=1 blesses every case that differs)";
    assert_eq!(failure.how_to_bless.as_deref(), Some(how));
    assert!(
        failure.to_string().contains(&format!("to bless after a look at the report: {how}\n")),
        "{failure}"
    );
    // Only the review copy was written; no golden appeared and none changed.
    assert_eq!(files_in(goldens.path()), ["kept.png", "rot/new_case.new.png"]);
    assert_eq!(load_png(&new_path).unwrap(), solid(99));
}

#[test]
fn without_bless_a_differing_golden_is_left_alone() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "shear", &solid(10));
    let before = std::fs::read(goldens.path().join("shear.png")).unwrap();
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    let outcome = suite.check("shear", &solid(11), &Tolerance::exact());
    assert!(matches!(outcome, CaseOutcome::Failed(stats) if stats.differing_pixels == 48));
    assert!(suite.finish().is_err());
    assert_eq!(std::fs::read(goldens.path().join("shear.png")).unwrap(), before);
    assert_eq!(files_in(goldens.path()), ["shear.png"]);
}

#[test]
fn blessing_writes_goldens_and_still_fails_the_run() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "changed", &solid(10));
    write_golden(goldens.path(), "same", &solid(20));
    std::fs::write(goldens.path().join("fresh.new.png"), b"stale review copy").unwrap();
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::All);
    assert!(matches!(suite.check("changed", &solid(11), &Tolerance::exact()), CaseOutcome::Blessed { .. }));
    assert!(suite.check("same", &solid(20), &Tolerance::exact()).passed());
    assert!(matches!(suite.check("fresh", &solid(30), &Tolerance::exact()), CaseOutcome::Blessed { .. }));
    let failure = suite.finish().unwrap_err();
    assert!(failure.blessing_run);
    assert_eq!(failure.how_to_bless, None, "a blessing run has nothing left to bless");
    assert_eq!(failure.blessed, ["changed", "fresh"]);
    assert!(failure.to_string().contains("blessing run"), "{failure}");
    assert_eq!(load_png(&goldens.path().join("changed.png")).unwrap(), solid(11));
    assert_eq!(load_png(&goldens.path().join("fresh.png")).unwrap(), solid(30));
    assert_eq!(files_in(goldens.path()), ["changed.png", "fresh.png", "same.png"]);

    // The next run, without blessing, passes against what was blessed.
    let mut again = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    for (name, image) in [("changed", solid(11)), ("same", solid(20)), ("fresh", solid(30))] {
        assert!(again.check(name, &image, &Tolerance::exact()).passed(), "{name}");
    }
    assert_eq!(again.finish().unwrap().passed, ["changed", "same", "fresh"]);
}

#[test]
fn a_blessing_run_fails_even_when_nothing_changed() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "same", &solid(20));
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::All);
    assert!(suite.check("same", &solid(20), &Tolerance::exact()).passed());
    let failure = suite.finish().unwrap_err();
    assert!(failure.blessing_run && failure.blessed.is_empty() && failure.failing.is_empty());
}

#[test]
fn a_bless_filter_writes_only_the_names_it_matches() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    let mode = BlessMode::from_vars(Some("euler/*,scale"), None).unwrap();
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), mode);
    for name in ["euler/xyz", "euler/zyx", "scale", "scale_negative", "shear"] {
        suite.check(name, &solid(1), &Tolerance::exact());
    }
    assert!(suite.finish().is_err());
    assert_eq!(
        files_in(goldens.path()),
        ["euler/xyz.png", "euler/zyx.png", "scale.png", "scale_negative.new.png", "shear.new.png"]
    );
}

#[test]
fn blessing_is_refused_in_ci_and_off_when_unset() {
    assert_eq!(BlessMode::from_vars(None, Some("true")).unwrap(), BlessMode::Never);
    assert_eq!(BlessMode::from_vars(Some(""), None).unwrap(), BlessMode::Never);
    assert_eq!(BlessMode::from_vars(Some("0"), None).unwrap(), BlessMode::Never);
    let error = BlessMode::from_vars(Some("1"), Some("true")).unwrap_err();
    assert!(error.to_string().contains("refusing to bless goldens in CI"), "{error}");
    assert!(BlessMode::from_vars(Some("shear"), Some("1")).is_err());
    // CI=false or empty is not CI.
    assert_eq!(BlessMode::from_vars(Some("1"), Some("false")).unwrap(), BlessMode::All);
    assert_eq!(BlessMode::from_vars(Some("1"), Some("")).unwrap(), BlessMode::All);
}

#[test]
fn render_errors_and_bad_names_fail_without_panicking() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::All);
    let outcome = suite.check_rendered("boom", &Tolerance::exact(), |_| Err::<Pixmap, _>("no such scene"));
    assert_eq!(outcome, CaseOutcome::Trouble("render failed: no such scene".into()));
    assert!(matches!(suite.check("../escape", &solid(1), &Tolerance::exact()), CaseOutcome::Trouble(_)));
    let failure = suite.finish().unwrap_err();
    assert_eq!(failure.failing.len(), 2);
    assert!(files_in(goldens.path()).is_empty());
}

#[test]
fn check_rendered_passes_the_case_name_and_compares_the_pixmap() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    let mut pixmap = Pixmap::new(5, 4).unwrap();
    pixmap.fill(Color::from_rgba8(0, 100, 200, 128));
    write_golden(goldens.path(), "tinted", &straight_rgba_from_pixmap(&pixmap));
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    let outcome = suite.check_rendered("tinted", &Tolerance::exact(), |name| {
        assert_eq!(name, "tinted");
        Ok::<_, String>(pixmap.clone())
    });
    assert!(outcome.passed());
    suite.finish_or_panic();
}

/// Every `src="…"` in the page, in order.
fn image_sources(html: &str) -> Vec<String> {
    html.split("src=\"").skip(1).filter_map(|rest| rest.split('"').next()).map(String::from).collect()
}

#[test]
fn the_report_shows_each_failing_case_with_images_that_exist() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "ok", &solid(5));
    write_golden(goldens.path(), "quat/slerp", &solid(5));
    write_golden(goldens.path(), "small", &RgbaImage::new(2, 2));
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    suite.check("ok", &solid(5), &Tolerance::exact());
    suite.check("quat/slerp", &solid(6), &Tolerance::exact());
    suite.check("small", &solid(5), &Tolerance::exact());
    suite.check("missing", &solid(7), &Tolerance::exact());
    let failure = suite.finish().unwrap_err();
    let index = failure.report.clone().unwrap();
    assert_eq!(index, report.path().join("index.html"));
    let html = std::fs::read_to_string(&index).unwrap();
    let sources = image_sources(&html);
    // quat/slerp: expected, actual, diff, then the slider's expected and actual.
    for needed in ["expected/quat/slerp.png", "actual/quat/slerp.png", "diff/quat/slerp.png"] {
        assert!(sources.iter().any(|s| s == needed), "{needed} not in {sources:?}");
    }
    assert!(sources.iter().any(|s| s == "actual/missing.png"));
    assert!(html.contains("type=\"range\""), "the expected/actual slider");
    for source in &sources {
        assert!(report.path().join(source).is_file(), "{source} does not exist");
    }
    // Passing cases are listed by name but get no images.
    assert!(html.contains("<li>ok "));
    assert!(!sources.iter().any(|s| s.contains("/ok.png")));
    // The size mismatch names both sizes.
    assert!(html.contains("golden is 2×2, rendered is 8×6"), "{html}");
    assert_eq!(load_png(&report.path().join("actual/quat/slerp.png")).unwrap(), solid(6));
    assert_eq!(load_png(&report.path().join("expected/quat/slerp.png")).unwrap(), solid(5));
    // No external resources.
    assert!(!html.contains("http://") && !html.contains("https://"));
}

#[test]
fn a_name_checked_twice_is_trouble() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "twice", &solid(3));
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    assert!(suite.check("twice", &solid(3), &Tolerance::exact()).passed());
    let again = suite.check("twice", &solid(3), &Tolerance::exact());
    assert_eq!(again, CaseOutcome::Trouble("golden `twice` is checked more than once".into()));
    assert!(suite.finish().is_err());
}

#[test]
fn only_cases_blessing_would_settle_are_in_the_bless_command() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "differs", &solid(10));
    write_golden(goldens.path(), "small", &RgbaImage::new(2, 2));
    write_golden(goldens.path(), "same", &solid(20));
    let mut suite =
        GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never).with_bless_command("bless-it");
    suite.check("differs", &solid(11), &Tolerance::exact());
    suite.check("small", &solid(11), &Tolerance::exact());
    suite.check("same", &solid(20), &Tolerance::exact());
    suite.check("new", &solid(1), &Tolerance::exact());
    suite.check_rendered("broken", &Tolerance::exact(), |_| Err::<Pixmap, _>("no scene"));
    let failure = suite.finish().unwrap_err();
    // A render that failed cannot be blessed; the failing, resized and new cases can, in order.
    assert_eq!(failure.how_to_bless.as_deref(), Some("bless-it differs small new"));
    assert_eq!(failure.failing.len(), 4);
    // The report shows the per-case command.
    let html = std::fs::read_to_string(report.path().join("index.html")).unwrap();
    assert!(html.contains("<code class=\"bless\">bless-it differs</code>"), "{html}");
}

#[test]
fn a_failed_case_in_the_report_has_the_metric_figures() {
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    write_golden(goldens.path(), "moved", &solid(10));
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    suite.check("moved", &solid(12), &Tolerance::exact());
    assert!(suite.finish().is_err());
    let html = std::fs::read_to_string(report.path().join("index.html")).unwrap();
    assert!(html.contains("<tr><th>differing pixels</th><td>48 (100.0000 %)</td></tr>"), "{html}");
}
