//! `[golden]`: which frame a golden shows and how exactly it must match.

use gimbal::scene::{GoldenSettings, Scene};

const ANIMATED: &str = "[animation]\nframes = 5\n";

fn parse(golden: &str) -> Result<Scene, String> {
    Scene::parse("g.toml", &format!("{ANIMATED}[golden]\n{golden}")).map_err(|e| e.to_string())
}

#[test]
fn defaults_are_frame_zero_and_exact() {
    let scene = Scene::parse("g.toml", ANIMATED).unwrap();
    assert_eq!(scene.golden(), &GoldenSettings::default());
    assert!(scene.golden().is_exact());
}

#[test]
fn a_frame_and_a_reasoned_tolerance_are_kept() {
    let scene =
        parse("frame = 2\nthreshold = 2\nmax_diff_pixels = 10\naa = true\nreason = \"libm differs\"\n")
            .unwrap();
    let golden = scene.golden();
    assert_eq!((golden.frame, golden.threshold, golden.max_diff_pixels, golden.aa), (2, 2, Some(10), true));
    assert_eq!(golden.reason.as_deref(), Some("libm differs"));
}

#[test]
fn bad_golden_tables_are_refused() {
    let message = parse("frame = 5\n").unwrap_err();
    assert!(
        message.starts_with("g.toml:4:9: golden frame 5 is outside the scene's frames 0..5"),
        "{message}"
    );
    let message = parse("threshold = 3\n").unwrap_err();
    assert!(message.starts_with("g.toml:3:1: a golden tolerance needs `reason"), "{message}");
    let message = parse("max_diff_ratio = 1.5\nreason = \"x\"\n").unwrap_err();
    assert!(message.starts_with("g.toml:4:18: max_diff_ratio must be in 0..=1"), "{message}");
    let message = parse("max_diff_ratio = 0.1\nmax_diff_pixels = 3\nreason = \"x\"\n").unwrap_err();
    assert!(message.contains("not both"), "{message}");
    let message = parse("threshold = 300\n").unwrap_err();
    assert!(message.starts_with("g.toml:4:13:"), "{message}");
    let message = parse("tolerance = 3\n").unwrap_err();
    assert!(message.contains("unknown field `tolerance`"), "{message}");
}
