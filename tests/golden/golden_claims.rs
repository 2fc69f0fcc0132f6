//! What some goldens claim about each other, checked on the reviewed images:
//! the lecture's equal constructions render the same pixels, and the pairs
//! that must differ do.

use gimbal::golden::{Tolerance, compare, load_png, straight_rgba_from_pixmap};
use gimbal::scene::Scene;
use image::RgbaImage;

use crate::golden_support::{golden_dir, scene_path};

fn golden(name: &str) -> RgbaImage {
    load_png(&golden_dir().join(format!("{name}.png"))).unwrap_or_else(|e| panic!("{e}"))
}

fn differing(a: &RgbaImage, b: &RgbaImage) -> u64 {
    compare(a, b, &Tolerance::EXACT).unwrap_or_else(|e| panic!("{e}")).differing_pixels
}

#[test]
fn the_seven_steps_the_closed_form_and_the_matrix_render_one_golden() {
    let closed = golden("axis_through_point");
    assert_eq!(differing(&closed, &golden("axis_through_point_seven_steps")), 0);
    assert_eq!(differing(&closed, &golden("axis_through_point_matrix")), 0);
}

#[test]
fn lerp_and_slerp_meet_at_the_midpoint_and_part_at_the_quarter() {
    assert_eq!(differing(&golden("lerp_midpoint"), &golden("slerp_midpoint")), 0);
    assert!(differing(&golden("lerp_quarter"), &golden("slerp_quarter")) > 0);
}

#[test]
fn extrinsic_and_intrinsic_goldens_of_one_order_differ() {
    for order in ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] {
        let (e, i) =
            (golden(&format!("euler_{order}_extrinsic")), golden(&format!("euler_{order}_intrinsic")));
        assert!(differing(&e, &i) > 200, "euler {order}: extrinsic and intrinsic look alike");
    }
}

#[test]
fn intrinsic_abc_renders_as_extrinsic_cba() {
    // euler xyz (a, b, c) intrinsic is the extrinsic zyx with the angles reversed.
    let path = scene_path("euler_xyz_intrinsic");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let from = "euler xyz 30deg 20deg 50deg intrinsic";
    assert_eq!(text.matches(from).count(), 1);
    let swapped = text.replace(from, "euler zyx 50deg 20deg 30deg extrinsic");
    let scene = Scene::parse(&path, &swapped).unwrap_or_else(|e| panic!("{e}"));
    let image = straight_rgba_from_pixmap(&scene.render_golden().unwrap_or_else(|e| panic!("{e}")));
    assert_eq!(differing(&golden("euler_xyz_intrinsic"), &image), 0);
}

#[test]
fn in_gimbal_lock_the_first_and_third_angles_trade() {
    // At a 90° middle angle only the difference of the outer angles shows: (40, 90, 10) as (30, 90, 0).
    let path = scene_path("gimbal_lock");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let from = "euler xyz 40deg 90deg 10deg";
    assert_eq!(text.matches(from).count(), 1);
    let render = |op: &str| {
        let scene = Scene::parse(&path, &text.replace(from, op)).unwrap_or_else(|e| panic!("{e}"));
        straight_rgba_from_pixmap(&scene.render_golden().unwrap_or_else(|e| panic!("{e}")))
    };
    let locked = golden("gimbal_lock");
    let traded = differing(&locked, &render("euler xyz 30deg 90deg 0deg"));
    let unlocked = differing(&locked, &render("euler xyz 30deg 80deg 0deg"));
    assert_eq!(traded, 0);
    assert!(unlocked > 200, "{unlocked}");
}

#[test]
fn the_2d_rotation_about_the_origin_is_rotate_z() {
    // rotate-2d embeds the 2D matrix in x and y: the same rotation as rotate-z.
    let path = scene_path("rotate_2d_origin");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let swapped = text.replace("\"rotate-2d 50deg\"", "\"rotate-z 50deg\"");
    assert_ne!(swapped, text);
    let scene = Scene::parse(&path, &swapped).unwrap_or_else(|e| panic!("{e}"));
    let image = straight_rgba_from_pixmap(&scene.render_golden().unwrap_or_else(|e| panic!("{e}")));
    assert_eq!(differing(&golden("rotate_2d_origin"), &image), 0);
}

#[test]
fn the_near_plane_really_cuts_the_near_clip_golden() {
    let path = scene_path("feature_near_clip");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(text.matches("near = 2.45").count(), 1);
    let scene =
        Scene::parse(&path, &text.replace("near = 2.45", "near = 0.1")).unwrap_or_else(|e| panic!("{e}"));
    let uncut = straight_rgba_from_pixmap(&scene.render_golden().unwrap_or_else(|e| panic!("{e}")));
    assert!(differing(&golden("feature_near_clip"), &uncut) > 200);
}

#[test]
fn each_feature_golden_differs_from_its_siblings() {
    let groups: [&[&str]; 2] = [
        &[
            "feature_shading_unlit",
            "feature_shading_flat",
            "feature_shading_gouraud",
            "feature_shading_phong",
            "feature_shading_normals",
        ],
        &["feature_ssaa_1", "feature_ssaa_4", "feature_ssaa_16"],
    ];
    for group in groups {
        for (i, a) in group.iter().enumerate() {
            for b in &group[i + 1..] {
                assert!(differing(&golden(a), &golden(b)) > 0, "{a} and {b} are the same image");
            }
        }
    }
    // Without its wireframe the F is another picture.
    let path = scene_path("feature_wireframe");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let plain = text.replace("wireframe = true", "wireframe = false");
    assert_ne!(plain, text);
    let scene = Scene::parse(&path, &plain).unwrap_or_else(|e| panic!("{e}"));
    let image = straight_rgba_from_pixmap(&scene.render_golden().unwrap_or_else(|e| panic!("{e}")));
    assert!(differing(&golden("feature_wireframe"), &image) > 200);
}
