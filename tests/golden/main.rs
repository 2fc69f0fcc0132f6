//! The golden suite: every scene in assets/scenes/golden/ rendered with the
//! library and compared with golden/NAME.png.
//!
//! ```text
//! cargo test --test golden                          # compare; a failure writes target/golden-report/index.html
//! GIMBAL_BLESS=1 cargo test --test golden           # write every golden that differs or is missing, then fail
//! GIMBAL_BLESS='shear_*,rotate_z' cargo test --test golden   # bless only these (exact names, or prefix*)
//! ```
//!
//! Each scene says which frame its golden shows and how exactly it must match
//! (its `[golden]` table; frame 0 and exact when absent, and a tolerance must
//! carry its reason). A missing golden is written as NAME.new.png for review
//! and fails; a blessing run always fails, so nothing passes silently.
//! Blessing is refused when `CI` is set.

mod golden_broken;
mod golden_claims;
mod golden_coverage;
mod golden_support;

use gimbal::golden::{GoldenSuite, Tolerance, suite::DEFAULT_REPORT_DIR};
use tiny_skia::Pixmap;

use golden_support::{crate_root, golden_dir, load_scene, render_golden, scene_paths, tolerance_of};

#[test]
fn every_golden_scene_matches_its_golden() {
    let root = crate_root();
    let mut suite = GoldenSuite::from_env(golden_dir(), root.join(DEFAULT_REPORT_DIR))
        .unwrap_or_else(|error| panic!("{error}"));
    let paths = scene_paths();
    assert!(!paths.is_empty(), "no scenes in assets/scenes/golden/");
    for (name, path) in &paths {
        match load_scene(path).and_then(|scene| Ok((tolerance_of(&scene)?, scene))) {
            Ok((tolerance, scene)) => suite.check_rendered(name, &tolerance, |_| render_golden(&scene)),
            // A scene that does not load still goes through the suite, so the
            // failure is named with the others and shown in the report.
            Err(error) => suite.check_rendered(name, &Tolerance::EXACT, |_| Err::<Pixmap, _>(error)),
        };
    }
    let summary = suite.finish_or_panic();
    assert_eq!(summary.passed.len(), paths.len());
}
