//! Keyframe animation in scene files: SLERP moves in equal angle steps and
//! reaches the half-angle rotation half way; LERP does not; ease-in-out timing;
//! frame counts; the camera's tracks.

use gimbal::scene::{Scene, SceneError};
use gimbal::transform::quaternion::{Quaternion, angle_between};
use glam::{Mat3, Mat4, Vec3};

/// A scene with one group object `f` (no mesh, so no mesh loading) and `tracks`.
fn scene(frames: u32, tracks: &str) -> Scene {
    let text = format!("[[object]]\nname = \"f\"\n\n[animation]\nframes = {frames}\nfps = 12\n\n{tracks}");
    Scene::parse("anim.toml", &text).unwrap_or_else(|e| panic!("{e}"))
}

fn rotation_track(interpolation: &str, last: u32, degrees: f32) -> String {
    format!(
        "[[animation.track]]\ntarget = \"f\"\nproperty = \"rotation\"\ninterpolation = \"{interpolation}\"\n\
         keys = [{{ frame = 0, quat = [0, 0, 0, 1] }}, {{ frame = {last}, axis = [0, 1, 0], angle = \"{degrees}deg\" }}]\n"
    )
}

fn quaternion_at(scene: &Scene, frame: u32) -> Quaternion {
    let world = scene.world_matrices(frame).unwrap()[0];
    Quaternion::from_mat3(Mat3::from_mat4(world)).unwrap()
}

/// The angle of the rotation at each frame, measured from frame 0.
fn angles(scene: &Scene) -> Vec<f32> {
    let start = quaternion_at(scene, 0);
    (0..scene.frame_count()).map(|i| angle_between(start, quaternion_at(scene, i))).collect()
}

#[test]
fn slerp_reaches_the_half_angle_half_way_and_steps_evenly() {
    let scene = scene(9, &rotation_track("slerp", 8, 120.0));
    let half = scene.world_matrices(4).unwrap()[0];
    // glam as the independent oracle: 60° about y.
    assert!(half.abs_diff_eq(Mat4::from_rotation_y(60f32.to_radians()), 1e-6), "{half}");
    let angles = angles(&scene);
    for (i, pair) in angles.windows(2).enumerate() {
        let step = (pair[1] - pair[0]).to_degrees();
        assert!((step - 15.0).abs() < 1e-3, "step {i}: {step}° instead of 15°");
    }
    assert!((angles[8].to_degrees() - 120.0).abs() < 1e-3);
}

#[test]
fn lerp_is_slow_at_the_keys_and_fast_in_the_middle() {
    let scene = scene(9, &rotation_track("lerp", 8, 160.0));
    let angles = angles(&scene);
    // The normalized chord between quaternions Ω = 80° apart: at u the
    // rotation angle is 2·atan2(u sin Ω, (1 − u) + u cos Ω).
    let omega = 80f64.to_radians();
    for (i, angle) in angles.iter().enumerate() {
        let u = i as f64 / 8.0;
        let expected = 2.0 * (u * omega.sin()).atan2((1.0 - u) + u * omega.cos());
        assert!((f64::from(*angle) - expected).abs() < 1e-5, "frame {i}: {angle} vs {expected}");
    }
    let first_step = (angles[1] - angles[0]).to_degrees();
    let middle_step = (angles[5] - angles[4]).to_degrees();
    assert!(middle_step - first_step > 3.0, "LERP steps {first_step}° then {middle_step}°: not uneven");
    // By symmetry the midpoint is still the half-angle rotation.
    assert!((angles[4].to_degrees() - 80.0).abs() < 1e-3);
}

#[test]
fn lerp_takes_the_long_way_where_nlerp_and_slerp_take_the_short_one() {
    // 270° about y is the same rotation as −90°; its quaternion has w < 0.
    let long = |interpolation| angles(&scene(3, &rotation_track(interpolation, 2, 270.0)))[1].to_degrees();
    assert!((long("slerp") - 45.0).abs() < 1e-3, "slerp midpoint {}", long("slerp"));
    assert!((long("nlerp") - 45.0).abs() < 1e-3, "nlerp midpoint {}", long("nlerp"));
    assert!((long("lerp") - 135.0).abs() < 1e-3, "lerp midpoint {}", long("lerp"));
}

#[test]
fn euler_interpolation_moves_each_angle_on_its_own() {
    let track = "[[animation.track]]\ntarget = \"f\"\nproperty = \"rotation\"\ninterpolation = \"euler\"\n\
        keys = [{ frame = 0, euler = \"zyx 0deg 0deg 0deg intrinsic\" }, { frame = 2, euler = \"zyx 90deg 60deg 0deg intrinsic\" }]\n";
    let scene = scene(3, track);
    let middle = scene.world_matrices(1).unwrap()[0];
    // Intrinsic zyx (45°, 30°, 0°) = Rz(45°)·Ry(30°).
    let expected = Mat4::from_rotation_z(45f32.to_radians()) * Mat4::from_rotation_y(30f32.to_radians());
    assert!(middle.abs_diff_eq(expected, 1e-6), "{middle}");
}

#[test]
fn ease_in_out_has_exact_endpoints_and_is_symmetric() {
    let track = "[[animation.track]]\ntarget = \"f\"\nproperty = \"translation\"\ntiming = \"ease-in-out\"\n\
        keys = [{ frame = 0, value = [0, 0, 0] }, { frame = 8, value = [8, 0, 0] }]\n";
    let scene = scene(9, track);
    let x = |i| scene.world_matrices(i).unwrap()[0].w_axis.x;
    assert_eq!(x(0), 0.0);
    assert_eq!(x(8), 8.0);
    assert_eq!(x(4), 4.0);
    // u = 1/4: 8 · (1/16) · (3 − 1/2) = 1.25, exactly representable.
    assert_eq!(x(2), 1.25);
    for i in 0..=8 {
        assert!((x(i) + x(8 - i) - 8.0).abs() < 1e-6, "frame {i}");
    }
    assert!(x(1) < 1.0 && x(7) > 7.0, "ease-in-out starts and ends slower than linear");
}

#[test]
fn tracks_hold_outside_their_keys_and_compose_t_r_s() {
    let text = "[[object]]\nname = \"f\"\n\n[animation]\nframes = 10\n\n\
        [[animation.track]]\ntarget = \"f\"\nproperty = \"translation\"\n\
        keys = [{ frame = 3, value = [1, 2, 3] }, { frame = 5, value = [3, 2, 1] }]\n\n\
        [[animation.track]]\ntarget = \"f\"\nproperty = \"scale\"\nkeys = [{ frame = 0, uniform = 2 }]\n";
    let scene = Scene::parse("hold.toml", text).unwrap();
    let world = |i| scene.world_matrices(i).unwrap()[0];
    let scale = Mat4::from_scale(Vec3::splat(2.0));
    assert_eq!(world(0), Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * scale);
    assert_eq!(world(4), Mat4::from_translation(Vec3::new(2.0, 2.0, 2.0)) * scale);
    assert_eq!(world(9), Mat4::from_translation(Vec3::new(3.0, 2.0, 1.0)) * scale);
}

#[test]
fn a_rotation_track_turns_the_object_about_its_own_origin_after_its_ops() {
    let text = "[[object]]\nname = \"f\"\ntransform = [\"scale 2\", \"translate 3 0 0\"]\n\n[animation]\nframes = 2\n\n\
        [[animation.track]]\ntarget = \"f\"\nproperty = \"rotation\"\n\
        keys = [{ frame = 1, axis = [0, 0, 1], angle = \"90deg\" }]\n";
    let scene = Scene::parse("spin.toml", text).unwrap();
    let world = scene.world_matrices(0).unwrap()[0];
    // ops · R: the origin stays where the ops put it ...
    assert!(world.transform_point3(Vec3::ZERO).abs_diff_eq(Vec3::new(3.0, 0.0, 0.0), 1e-6));
    // ... and the object's x axis turns to y, then is scaled by 2.
    assert!(world.transform_vector3(Vec3::X).abs_diff_eq(Vec3::new(0.0, 2.0, 0.0), 1e-6));
    let ops = Mat4::from_translation(Vec3::new(3.0, 0.0, 0.0)) * Mat4::from_scale(Vec3::splat(2.0));
    assert!(world.abs_diff_eq(ops * Mat4::from_rotation_z(90f32.to_radians()), 1e-6));
}

#[test]
fn frame_count_and_range() {
    let scene = scene(17, &rotation_track("slerp", 16, 90.0));
    assert_eq!(scene.frame_count(), 17);
    assert_eq!(scene.fps(), 12.0);
    assert!(scene.frame(16).is_ok());
    assert!(matches!(scene.frame(17), Err(SceneError::FrameOutOfRange { frame: 17, count: 17 })));
    let still = Scene::parse("still.toml", "[[object]]\nname = \"f\"\n").unwrap();
    assert_eq!(still.frame_count(), 1);
    assert!(matches!(still.frame(1), Err(SceneError::FrameOutOfRange { .. })));
}

#[test]
fn a_camera_rotation_track_orbits_the_eye_about_the_target() {
    let text = "[camera]\neye = [0, 1, 5]\ntarget = [0, 1, 0]\n\n[animation]\nframes = 3\n\n\
        [[animation.track]]\ntarget = \"camera\"\nproperty = \"rotation\"\n\
        keys = [{ frame = 0, axis = [0, 1, 0], angle = \"0deg\" }, { frame = 2, axis = [0, 1, 0], angle = \"120deg\" }]\n";
    let scene = Scene::parse("orbit.toml", text).unwrap();
    // Half way, 60° about y: (0, 0, 5) turns to (5 sin 60°, 0, 5 cos 60°).
    let middle = scene.camera_at(1).unwrap();
    let expected = Vec3::new(5.0 * 0.75f32.sqrt(), 1.0, 2.5);
    assert!(middle.eye.abs_diff_eq(expected, 1e-5), "{}", middle.eye);
    assert_eq!(middle.target, Vec3::new(0.0, 1.0, 0.0));
    assert!(middle.up.abs_diff_eq(Vec3::Y, 1e-6), "the up vector turns about itself: {}", middle.up);
}

#[test]
fn a_camera_translation_track_moves_the_eye() {
    let text = "[animation]\nframes = 3\n\n[[animation.track]]\ntarget = \"camera\"\nproperty = \"translation\"\n\
        keys = [{ frame = 0, value = [0, 0, 4] }, { frame = 2, value = [0, 0, 8] }]\n";
    let scene = Scene::parse("dolly.toml", text).unwrap();
    assert_eq!(scene.camera_at(1).unwrap().eye, Vec3::new(0.0, 0.0, 6.0));
    let frame = scene.frame(1).unwrap();
    // The view matrix puts the origin 6 units in front of the camera.
    assert!(frame.view.transform_point3(Vec3::ZERO).abs_diff_eq(Vec3::new(0.0, 0.0, -6.0), 1e-6));
}
