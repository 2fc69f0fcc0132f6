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

fn golden_local(name: &str) -> glam::Mat4 {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/golden").join(name);
    Scene::load(&path).unwrap_or_else(|e| panic!("{e}")).objects()[0].local
}

#[test]
fn the_three_axis_through_a_point_scenes_encode_one_rotation() {
    let closed = golden_local("axis_through_point.toml");
    let steps = golden_local("axis_through_point_seven_steps.toml");
    let matrix = golden_local("axis_through_point_matrix.toml");
    // glam as the oracle: 60° about (1, 1, 0)/√2 through (0.5, 0, 0).
    let p0 = glam::Vec3::new(0.5, 0.0, 0.0);
    let expected = glam::Mat4::from_translation(p0)
        * glam::Mat4::from_axis_angle(glam::Vec3::new(1.0, 1.0, 0.0).normalize(), 60f32.to_radians())
        * glam::Mat4::from_translation(-p0);
    for (name, m) in [("closed form", closed), ("seven steps", steps), ("matrix", matrix)] {
        assert!(m.abs_diff_eq(expected, 1e-6), "{name}: {m}");
    }
    // The point p0 is on the axis, so it stays put.
    assert!(closed.transform_point3(p0).abs_diff_eq(p0, 1e-6));
}

#[test]
fn the_km_inverse_scene_sends_u_v_w_to_x_y_z() {
    let m = golden_local("km_inverse.toml");
    let pairs = [
        ((1.0, 1.0, 0.0), (1.0, 0.5, 0.0)),
        ((0.0, 1.0, 0.0), (-0.5, 1.0, 0.0)),
        ((0.0, 0.0, 1.0), (0.0, 0.0, 1.5)),
    ];
    for ((ux, uy, uz), (xx, xy, xz)) in pairs {
        let sent = m.transform_vector3(glam::Vec3::new(ux, uy, uz));
        assert!(sent.abs_diff_eq(glam::Vec3::new(xx, xy, xz), 1e-6), "{sent}");
    }
}

#[test]
fn the_quaternion_scenes_rotate_as_described() {
    // 120° about (1, 1, 1) cycles the axes: x → y, y → z, z → x.
    let q = golden_local("quaternion.toml");
    assert!(q.transform_vector3(glam::Vec3::X).abs_diff_eq(glam::Vec3::Y, 1e-6));
    assert!(q.transform_vector3(glam::Vec3::Y).abs_diff_eq(glam::Vec3::Z, 1e-6));
    // Then 90° about y: x → y stays y; z → x → −z.
    let both = golden_local("quaternion_concatenation.toml");
    assert!(both.transform_vector3(glam::Vec3::X).abs_diff_eq(glam::Vec3::Y, 1e-6));
    assert!(both.transform_vector3(glam::Vec3::Z).abs_diff_eq(-glam::Vec3::Z, 1e-6));
}

#[test]
fn the_quarter_point_scenes_differ_and_the_midpoints_agree() {
    let load = |name: &str| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/golden").join(name);
        let scene = Scene::load(&path).unwrap();
        scene.world_matrices(scene.golden().frame).unwrap()[0]
    };
    assert!(load("lerp_midpoint.toml").abs_diff_eq(load("slerp_midpoint.toml"), 1e-6));
    let (lerp, slerp) = (load("lerp_quarter.toml"), load("slerp_quarter.toml"));
    assert!(!lerp.abs_diff_eq(slerp, 1e-2), "the quarter points should differ visibly");
    // SLERP: exactly a quarter of 170°.
    assert!(slerp.abs_diff_eq(glam::Mat4::from_rotation_y(42.5f32.to_radians()), 1e-6));
}
