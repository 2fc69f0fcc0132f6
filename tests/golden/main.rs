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

use gimbal::golden::{DEFAULT_REPORT_DIR, GoldenSuite};

use golden_support::{crate_root, golden_dir, golden_scenes};

#[test]
fn every_golden_scene_matches_its_golden() {
    let mut suite = GoldenSuite::from_env(golden_dir(), crate_root().join(DEFAULT_REPORT_DIR))
        .unwrap_or_else(|error| panic!("{error}"));
    let scenes = golden_scenes();
    scenes.check_all(&mut suite);
    let summary = suite.finish_or_panic();
    assert_eq!(summary.passed.len(), scenes.len());
}
