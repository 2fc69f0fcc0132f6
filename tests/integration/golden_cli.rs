//! `gimbal diff` and `gimbal golden check/bless` as a user runs them: exit
//! codes, messages, JSON, diff images and the report.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gimbal::golden::{encode_png, load_png};
use image::{Rgba, RgbaImage};

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).env_remove("CI").output().unwrap()
}

fn code(output: &Output) -> i32 {
    output.status.code().expect("gimbal was killed by a signal")
}

fn stdout(output: &Output) -> String {
    String::from_utf8(output.stdout.clone()).unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8(output.stderr.clone()).unwrap()
}

fn save(path: &Path, image: &RgbaImage) -> String {
    std::fs::write(path, encode_png(image).unwrap()).unwrap();
    path.to_str().unwrap().to_string()
}

fn gradient(width: u32, height: u32) -> RgbaImage {
    RgbaImage::from_fn(width, height, |x, y| Rgba([(x * 9) as u8, (y * 13) as u8, 128, 255]))
}

/// `gradient` with `n` pixels along the diagonal moved by `delta` in red.
fn changed(n: u32, delta: u8) -> RgbaImage {
    let mut image = gradient(20, 16);
    for i in 0..n {
        let mut p = *image.get_pixel(i, i % 16);
        p.0[0] = p.0[0].wrapping_add(delta);
        image.put_pixel(i, i % 16, p);
    }
    image
}

struct Pair {
    _dir: tempfile::TempDir,
    expected: String,
    actual: String,
    root: PathBuf,
}

fn pair(expected: &RgbaImage, actual: &RgbaImage) -> Pair {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().to_path_buf();
    let expected = save(&root.join("expected.png"), expected);
    let actual = save(&root.join("actual.png"), actual);
    Pair { _dir: dir, expected, actual, root }
}

#[test]
fn identical_images_exit_0_with_infinite_psnr() {
    let p = pair(&gradient(20, 16), &gradient(20, 16));
    let out = gimbal(&["diff", &p.expected, &p.actual]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("differing pixels: 0 of 320"), "{text}");
    assert!(text.contains("PSNR: inf"), "{text}");
    assert!(text.contains("result: pass"), "{text}");
}

#[test]
fn n_changed_pixels_exit_1_and_are_counted() {
    let p = pair(&gradient(20, 16), &changed(7, 50));
    let out = gimbal(&["diff", &p.expected, &p.actual]);
    assert_eq!(code(&out), 1);
    assert!(stdout(&out).contains("differing pixels: 7 of 320"), "{}", stdout(&out));
    assert!(stdout(&out).contains("max channel delta: 50"), "{}", stdout(&out));
    // The pixel limit is inclusive.
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--max-diff-pixels", "7"])), 0);
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--max-diff-pixels", "6"])), 1);
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--max-diff-ratio", "0.021875"])), 0); // 7/320
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--max-diff-ratio", "0.0218"])), 1);
}

#[test]
fn threshold_t_passes_delta_t_and_fails_delta_t_plus_1() {
    let p = pair(&gradient(20, 16), &changed(3, 12));
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--threshold", "12"])), 0);
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--threshold", "11"])), 1);
}

#[test]
fn json_has_exactly_the_documented_keys() {
    let p = pair(&gradient(20, 16), &changed(4, 255));
    let out = gimbal(&["diff", &p.expected, &p.actual, "--json"]);
    assert_eq!(code(&out), 1);
    let value: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let object = value.as_object().unwrap();
    let mut keys: Vec<&str> = object.keys().map(String::as_str).collect();
    keys.sort();
    assert_eq!(keys, ["differing_pixels", "max_delta", "mean_delta", "pass", "psnr", "ratio"]);
    assert_eq!(object["differing_pixels"], 4);
    assert_eq!(object["ratio"], 4.0 / 320.0);
    assert_eq!(object["pass"], false);
    assert!(object["psnr"].as_f64().unwrap() > 0.0);
    assert!(object["max_delta"].as_u64().unwrap() > 0);

    // Identical: PSNR is infinite, written as null so the JSON stays valid.
    let same = pair(&gradient(20, 16), &gradient(20, 16));
    let out = gimbal(&["diff", &same.expected, &same.actual, "--json"]);
    let value: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(value["psnr"], serde_json::Value::Null);
    assert_eq!(value["pass"], true);
    assert_eq!(value["differing_pixels"], 0);
}

#[test]
fn out_writes_a_diff_image_with_the_changed_pixels_red() {
    let p = pair(&gradient(20, 16), &changed(5, 30));
    let out_path = p.root.join("diff.png");
    let out = gimbal(&["diff", &p.expected, &p.actual, "--out", out_path.to_str().unwrap()]);
    assert_eq!(code(&out), 1);
    let diff = load_png(&out_path).unwrap();
    let red: Vec<(u32, u32)> =
        diff.enumerate_pixels().filter(|(_, _, p)| p.0 == [255, 0, 0, 255]).map(|(x, y, _)| (x, y)).collect();
    assert_eq!(red, [(0, 0), (1, 1), (2, 2), (3, 3), (4, 4)]);
}

#[test]
fn a_size_mismatch_exits_2_naming_both_files_and_sizes() {
    let p = pair(&RgbaImage::new(3, 2), &RgbaImage::new(4, 2));
    let out = gimbal(&["diff", &p.expected, &p.actual]);
    assert_eq!(code(&out), 2);
    let message = stderr(&out);
    assert!(message.starts_with("error: size mismatch"), "{message}");
    assert!(message.contains(&format!("{} is 3×2", p.expected)), "{message}");
    assert!(message.contains(&format!("{} is 4×2", p.actual)), "{message}");
    assert!(stdout(&out).is_empty());
}

#[test]
fn a_missing_file_exits_2_naming_it() {
    let p = pair(&gradient(2, 2), &gradient(2, 2));
    let gone = p.root.join("gone.png");
    let out = gimbal(&["diff", &p.expected, gone.to_str().unwrap()]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains(&format!("{} does not exist", gone.display())), "{}", stderr(&out));
}

#[test]
fn an_unreadable_image_exits_2_naming_it() {
    let p = pair(&gradient(2, 2), &gradient(2, 2));
    let junk = p.root.join("junk.png");
    std::fs::write(&junk, b"not a png at all").unwrap();
    let out = gimbal(&["diff", junk.to_str().unwrap(), &p.actual]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains(&format!("{} is not a readable PNG image", junk.display())),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_flags_are_usage_errors_with_exit_2() {
    let p = pair(&gradient(2, 2), &gradient(2, 2));
    let both = gimbal(&["diff", &p.expected, &p.actual, "--max-diff-pixels", "1", "--max-diff-ratio", "0.1"]);
    assert_eq!(code(&both), 2);
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual, "--threshold", "256"])), 2);
    let ratio = gimbal(&["diff", &p.expected, &p.actual, "--max-diff-ratio", "1.5"]);
    assert_eq!(code(&ratio), 2);
    assert!(stderr(&ratio).contains("0..=1"), "{}", stderr(&ratio));
}

#[test]
fn transparent_pixels_with_different_color_bytes_are_equal() {
    let p = pair(
        &RgbaImage::from_pixel(4, 4, Rgba([9, 9, 9, 0])),
        &RgbaImage::from_pixel(4, 4, Rgba([200, 0, 50, 0])),
    );
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual])), 0);
}

/// A black band whose left edge is anti-aliased: column 3 is partly covered.
fn soft_edge(coverage: u8) -> RgbaImage {
    RgbaImage::from_fn(12, 8, |x, _| match x {
        0..=2 => Rgba([255, 255, 255, 255]),
        3 => Rgba([255 - coverage, 255 - coverage, 255 - coverage, 255]),
        _ => Rgba([0, 0, 0, 255]),
    })
}

#[test]
fn aa_ignores_a_shifted_edge_but_not_a_real_change() {
    let p = pair(&soft_edge(180), &soft_edge(100));
    assert_eq!(code(&gimbal(&["diff", &p.expected, &p.actual])), 1);
    let out = gimbal(&["diff", &p.expected, &p.actual, "--aa"]);
    assert_eq!(code(&out), 0, "{}", stdout(&out));
    assert!(stdout(&out).contains("anti-aliased pixels ignored: 8"), "{}", stdout(&out));
    let mut hole = soft_edge(100);
    for y in 2..5 {
        for x in 7..10 {
            hole.put_pixel(x, y, Rgba([255, 255, 255, 255]));
        }
    }
    let real = pair(&soft_edge(180), &hole);
    assert_eq!(code(&gimbal(&["diff", &real.expected, &real.actual, "--aa"])), 1);
}

// ---- gimbal golden check ----

struct Dirs {
    _root: tempfile::TempDir,
    actual: PathBuf,
    golden: PathBuf,
    report: PathBuf,
}

fn dirs() -> Dirs {
    let root = tempfile::tempdir().unwrap();
    let (actual, golden, report) =
        (root.path().join("actual"), root.path().join("golden"), root.path().join("report"));
    std::fs::create_dir_all(&actual).unwrap();
    std::fs::create_dir_all(&golden).unwrap();
    Dirs { _root: root, actual, golden, report }
}

fn check(d: &Dirs, extra: &[&str]) -> Output {
    let mut args = vec![
        "golden",
        "check",
        d.actual.to_str().unwrap(),
        d.golden.to_str().unwrap(),
        "--report",
        d.report.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    gimbal(&args)
}

#[test]
fn check_passes_when_every_golden_matches() {
    let d = dirs();
    for name in ["a.png", "b.png"] {
        save(&d.actual.join(name), &gradient(6, 5));
        save(&d.golden.join(name), &gradient(6, 5));
    }
    save(&d.golden.join("pending.new.png"), &gradient(1, 1)); // awaiting review, not a golden
    let out = check(&d, &[]);
    assert_eq!(code(&out), 0, "{}{}", stdout(&out), stderr(&out));
    assert!(stdout(&out).contains("2 cases: 2 passed"), "{}", stdout(&out));
    assert!(d.report.join("index.html").is_file());
}

#[test]
fn check_lists_missing_and_extra_and_reports_failures() {
    let d = dirs();
    save(&d.actual.join("same.png"), &gradient(6, 5));
    save(&d.golden.join("same.png"), &gradient(6, 5));
    save(&d.actual.join("moved.png"), &changed(2, 40));
    save(&d.golden.join("moved.png"), &gradient(20, 16));
    save(&d.golden.join("lost.png"), &gradient(3, 3));
    save(&d.actual.join("new one.png"), &gradient(3, 3));
    let out = check(&d, &[]);
    assert_eq!(code(&out), 1);
    let text = stdout(&out);
    assert!(text.contains("FAILED moved: 2 differing pixels"), "{text}");
    assert!(
        text.contains(&format!("missing (in {}, not in {}): lost", d.golden.display(), d.actual.display())),
        "{text}"
    );
    assert!(
        text.contains(&format!("extra (in {}, not in {}): new one", d.actual.display(), d.golden.display())),
        "{text}"
    );
    assert!(text.contains(&format!("report: {}", d.report.join("index.html").display())), "{text}");
    // The line that blesses the failed case (the missing render cannot be blessed from ACTUAL_DIR).
    let bless = format!(
        "to bless after a look at the report: gimbal golden bless --from {} --to {} moved\n",
        d.report.join("actual").display(),
        d.golden.display()
    );
    assert!(text.contains(&bless), "{text}");

    let html = std::fs::read_to_string(d.report.join("index.html")).unwrap();
    let sources: Vec<&str> = html.split("src=\"").skip(1).filter_map(|r| r.split('"').next()).collect();
    for needed in [
        "expected/moved.png",
        "actual/moved.png",
        "diff/moved.png",
        "expected/lost.png",
        "actual/new%20one.png",
    ] {
        assert!(sources.contains(&needed), "{needed} not in {sources:?}");
    }
    for source in &sources {
        let on_disk = source.replace("%20", " ");
        assert!(d.report.join(&on_disk).is_file(), "{source} does not exist");
    }
    assert_eq!(load_png(&d.report.join("actual/moved.png")).unwrap(), changed(2, 40));
}

#[test]
fn check_with_tolerance_flags_passes_a_small_change() {
    let d = dirs();
    save(&d.actual.join("x.png"), &changed(2, 40));
    save(&d.golden.join("x.png"), &gradient(20, 16));
    assert_eq!(code(&check(&d, &["--max-diff-pixels", "2"])), 0);
    assert_eq!(code(&check(&d, &["--threshold", "40"])), 0);
    assert_eq!(code(&check(&d, &["--threshold", "39"])), 1);
}

#[test]
fn check_fails_on_a_missing_render_even_if_the_rest_match() {
    let d = dirs();
    save(&d.golden.join("lost.png"), &gradient(3, 3));
    assert_eq!(code(&check(&d, &[])), 1);
}

#[test]
fn check_of_a_folder_that_does_not_exist_exits_2() {
    let d = dirs();
    let nowhere = d.actual.join("nowhere");
    let out = gimbal(&["golden", "check", nowhere.to_str().unwrap(), d.golden.to_str().unwrap()]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).contains(&format!("error: {} is not a directory", nowhere.display())),
        "{}",
        stderr(&out)
    );
}

#[test]
fn check_reports_an_unreadable_png_as_a_failing_case() {
    let d = dirs();
    std::fs::write(d.actual.join("bad.png"), b"junk").unwrap();
    save(&d.golden.join("bad.png"), &gradient(3, 3));
    let out = check(&d, &[]);
    assert_eq!(code(&out), 1);
    assert!(stdout(&out).contains("TROUBLE bad:"), "{}", stdout(&out));
    assert!(stdout(&out).contains("is not a readable PNG image"), "{}", stdout(&out));
}

// ---- gimbal golden bless ----

#[test]
fn bless_copies_reviewed_images_and_removes_the_review_copy() {
    let d = dirs();
    save(&d.actual.join("rot.png"), &gradient(4, 4));
    save(&d.golden.join("rot.new.png"), &gradient(4, 4));
    let before = std::fs::read(d.actual.join("rot.png")).unwrap();
    let from = d.actual.to_str().unwrap();
    let to = d.golden.to_str().unwrap();
    let out = gimbal(&["golden", "bless", "--from", from, "--to", to, "rot.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(std::fs::read(d.golden.join("rot.png")).unwrap(), before);
    assert!(!d.golden.join("rot.new.png").exists());
    assert!(stdout(&out).contains("blessed"));
}

#[test]
fn bless_writes_nothing_when_a_name_is_missing_or_in_ci() {
    let d = dirs();
    save(&d.actual.join("good.png"), &gradient(4, 4));
    let from = d.actual.to_str().unwrap();
    let to = d.golden.to_str().unwrap();
    let out = gimbal(&["golden", "bless", "--from", from, "--to", to, "good", "typo"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("typo.png does not exist"), "{}", stderr(&out));
    assert!(!d.golden.join("good.png").exists(), "nothing is written when one name fails");

    let in_ci = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["golden", "bless", "--from", from, "--to", to, "good"])
        .env("CI", "true")
        .output()
        .unwrap();
    assert_eq!(code(&in_ci), 2);
    assert!(stderr(&in_ci).contains("refusing to bless goldens in CI"), "{}", stderr(&in_ci));
    assert!(!d.golden.join("good.png").exists());
}

#[test]
fn check_writes_its_report_to_target_golden_report_by_default() {
    let d = dirs();
    save(&d.actual.join("a.png"), &gradient(6, 5));
    save(&d.golden.join("a.png"), &gradient(6, 5));
    let cwd = d.actual.parent().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .current_dir(cwd)
        .args(["golden", "check", "actual", "golden"])
        .output()
        .unwrap();
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(stdout(&out).contains("report: target/golden-report/index.html"), "{}", stdout(&out));
    assert!(cwd.join("target/golden-report/index.html").is_file());
}
