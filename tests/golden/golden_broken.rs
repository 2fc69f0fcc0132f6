//! The golden suite catches a broken transform: a golden scene's text is
//! changed the way a real bug would change the matrix (a flipped sign, a
//! swapped order, a transposed factor, the wrong plane), rendered, and the
//! comparison with the real, reviewed golden must fail with differing pixels.
//! The same scene text unchanged must still match, so the failures come from
//! the change alone.

use gimbal::golden::{compare, load_png, straight_rgba_from_pixmap};
use gimbal::scene::Scene;

use crate::golden_support::{golden_dir, scene_path};

/// Renders golden scene `name` with `from` replaced by `to` in its text, and
/// returns the differing-pixel count against golden/NAME.png.
fn differing_pixels_after(name: &str, from: &str, to: &str) -> u64 {
    let path = scene_path(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(text.matches(from).count(), 1, "`{from}` should occur once in {}", path.display());
    let broken = text.replace(from, to);
    let golden = load_png(&golden_dir().join(format!("{name}.png"))).unwrap_or_else(|e| panic!("{e}"));
    let differing = |source: &str| {
        let scene = Scene::parse(&path, source).unwrap_or_else(|e| panic!("{e}"));
        let actual = straight_rgba_from_pixmap(&scene.render_golden().unwrap_or_else(|e| panic!("{e}")));
        let stats = compare(&golden, &actual, &scene.golden().tolerance()).unwrap_or_else(|e| panic!("{e}"));
        (stats.differing_pixels, stats.pass)
    };
    // Control: the unchanged text (parsed the same way) matches its golden.
    assert_eq!(differing(&text), (0, true), "{name} unchanged should match its golden");
    let (count, pass) = differing(&broken);
    assert!(!pass, "{name} with `{from}` → `{to}` still matches its golden");
    count
}

/// A broken scene must differ in more than a few edge pixels: the F moved.
const AT_LEAST: u64 = 200;

#[test]
fn a_flipped_rotation_sign_is_caught() {
    let count = differing_pixels_after("rotate_z", "rotate-z 35deg", "rotate-z -35deg");
    assert!(count >= AT_LEAST, "{count}");
}

#[test]
fn a_transposed_shear_factor_is_caught() {
    // x' = x + 0.5 y becomes y' = y + 0.5 x: the lecture's s_x1 read as s_y1.
    let count = differing_pixels_after("shear_xy", "shear xy 0.5", "shear yx 0.5");
    assert!(count >= AT_LEAST, "{count}");
}

#[test]
fn extrinsic_read_as_intrinsic_is_caught() {
    let count = differing_pixels_after(
        "euler_xyz_extrinsic",
        "euler xyz 30deg 20deg 50deg extrinsic",
        "euler xyz 30deg 20deg 50deg intrinsic",
    );
    assert!(count >= AT_LEAST, "{count}");
}

#[test]
fn the_wrong_reflection_plane_is_caught() {
    let count = differing_pixels_after("reflect_xy", "\"reflect xy\"", "\"reflect xz\"");
    assert!(count >= AT_LEAST, "{count}");
}

#[test]
fn swapped_op_order_is_caught() {
    // T·R against R·T: the translation turned with the F.
    let count = differing_pixels_after(
        "rotate_2d_about_point",
        "\"rotate-2d 60deg about -0.45 -0.7\"",
        "\"rotate-2d 60deg about 0.45 0.7\"",
    );
    assert!(count >= AT_LEAST, "{count}");
}

#[test]
fn a_transposed_matrix_op_is_caught() {
    // The general form's P row written as a column (the lecture's row-vector habit).
    let path = scene_path("general_p_row");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let line = text.lines().find(|l| l.starts_with("transform")).unwrap_or_else(|| panic!("no transform"));
    let numbers: Vec<f32> = line.split(['"', ' ']).filter_map(|word| word.parse().ok()).collect();
    assert_eq!(numbers.len(), 16, "{line}");
    let transposed: Vec<String> = (0..16).map(|i| numbers[(i % 4) * 4 + i / 4].to_string()).collect();
    let matrix_op = line.split('"').nth(1).unwrap_or_else(|| panic!("{line}"));
    let count =
        differing_pixels_after("general_p_row", matrix_op, &format!("matrix {}", transposed.join(" ")));
    assert!(count >= AT_LEAST, "{count}");
}

#[test]
fn a_broken_scene_in_the_suite_is_named_and_reported_with_its_three_images() {
    use gimbal::golden::{BlessMode, CaseOutcome, GoldenSuite};
    // The real goldens of two scenes, copied, so the report goes to a scratch folder.
    let goldens = tempfile::tempdir().unwrap();
    let report = tempfile::tempdir().unwrap();
    for name in ["rotate_z", "shear_xy"] {
        let file = format!("{name}.png");
        std::fs::copy(golden_dir().join(&file), goldens.path().join(&file)).unwrap();
    }
    let mut suite = GoldenSuite::new(goldens.path(), report.path(), BlessMode::Never);
    let render = |name: &str, from: &str, to: &str| {
        let path = scene_path(name);
        let text = std::fs::read_to_string(&path).unwrap().replace(from, to);
        Scene::parse(&path, &text).unwrap().render_golden()
    };
    let good = suite.check_rendered("shear_xy", &gimbal::golden::Tolerance::EXACT, |n| render(n, "", ""));
    assert!(good.passed(), "{good:?}");
    let bad = suite.check_rendered("rotate_z", &gimbal::golden::Tolerance::EXACT, |n| {
        render(n, "rotate-z 35deg", "rotate-z -35deg")
    });
    assert!(matches!(&bad, CaseOutcome::Failed(stats) if stats.differing_pixels >= AT_LEAST), "{bad:?}");
    let failure = suite.finish().expect_err("a broken scene fails the run");
    assert_eq!(failure.failing.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), ["rotate_z"]);
    assert!(failure.to_string().contains("rotate_z: "), "{failure}");
    let index = report.path().join("index.html");
    let html = std::fs::read_to_string(&index).unwrap();
    // Each image the report shows for the failing case exists beside it; the passing case shows none.
    let sources: Vec<&str> = html.split("src=\"").skip(1).filter_map(|rest| rest.split('"').next()).collect();
    // (The expected/actual toggle shows the first two again.)
    let rotate: std::collections::BTreeSet<&str> =
        sources.iter().copied().filter(|s| s.contains("rotate_z")).collect();
    let three = ["actual/rotate_z.png", "diff/rotate_z.png", "expected/rotate_z.png"];
    assert_eq!(rotate.iter().copied().collect::<Vec<_>>(), three, "{sources:?}");
    for source in rotate {
        assert!(report.path().join(source).is_file(), "{source} missing from the report");
    }
    assert!(!sources.iter().any(|s| s.contains("shear_xy")), "{sources:?}");
}
