//! Hierarchies: a child's world matrix is its parent's world matrix times its
//! own local matrix, the lecture's child → parent change of basis up the chain.

use gimbal::scene::Scene;
use gimbal::transform::op::{Op, compose};
use glam::{Mat4, Vec3};

fn local(ops: &[&str]) -> Mat4 {
    let ops: Vec<Op> = ops.iter().map(|s| s.parse().unwrap()).collect();
    compose(&ops).unwrap()
}

/// hand → arm → base, listed child first so the order must come from the links.
const CHAIN: &str = r#"
[[object]]
name = "hand"
parent = "arm"
primitive = "cube"
transform = ["rotate-y 90deg", "translate 0 0 1"]

[[object]]
name = "arm"
parent = "base"
transform = ["scale 2", "translate 0 1 0"]

[[object]]
name = "base"
primitive = "cube"
transform = ["rotate-z 30deg", "translate 1 0 0"]
"#;

#[test]
fn a_three_level_chain_composes_parent_world_times_local() {
    let scene = Scene::parse("chain.toml", CHAIN).unwrap();
    let world = scene.world_matrices(0).unwrap();
    let base = local(&["rotate-z 30deg", "translate 1 0 0"]);
    let arm = local(&["scale 2", "translate 0 1 0"]);
    let hand = local(&["rotate-y 90deg", "translate 0 0 1"]);
    assert_eq!(world[2], base);
    assert_eq!(world[1], base * arm);
    assert_eq!(world[0], (base * arm) * hand);
}

#[test]
fn the_chain_carries_a_point_as_worked_by_hand() {
    let scene = Scene::parse("chain.toml", CHAIN).unwrap();
    let world = scene.world_matrices(0).unwrap();
    // The hand's origin: (0, 0, 1) in the arm's frame; scaled by 2 and moved up
    // 1, (0, 1, 2) in the base's frame; turned 30° about z and moved right 1,
    // (1 − sin 30°, cos 30°, 2) = (0.5, √3/2, 2) in the world.
    let origin = world[0].transform_point3(Vec3::ZERO);
    let expected = Vec3::new(0.5, 0.75f32.sqrt(), 2.0);
    assert!(origin.abs_diff_eq(expected, 1e-6), "{origin}");
    // Its local x axis, turned 90° about y to −z, stays −z through the arm and the base's z rotation, scaled by 2.
    let x_axis = world[0].transform_vector3(Vec3::X);
    assert!(x_axis.abs_diff_eq(Vec3::new(0.0, 0.0, -2.0), 1e-6), "{x_axis}");
}

#[test]
fn frames_draw_meshes_at_their_world_matrices_and_skip_groups() {
    let scene = Scene::parse("chain.toml", CHAIN).unwrap();
    let world = scene.world_matrices(0).unwrap();
    let frame = scene.frame(0).unwrap();
    // `arm` is a group: only `hand` and `base` are drawn, in file order.
    assert_eq!(frame.items.len(), 2);
    assert_eq!(frame.items[0].model, world[0]);
    assert_eq!(frame.items[1].model, world[2]);
    // Both use the cube, loaded once.
    assert_eq!(scene.meshes().len(), 1);
    assert!(std::ptr::eq(frame.items[0].mesh, frame.items[1].mesh));
}

#[test]
fn an_animated_parent_carries_its_children() {
    let text = format!(
        "{CHAIN}\n[animation]\nframes = 3\n\n[[animation.track]]\ntarget = \"base\"\nproperty = \"translation\"\n\
         keys = [{{ frame = 0, value = [0, 0, 0] }}, {{ frame = 2, value = [0, 0, -4] }}]\n"
    );
    let scene = Scene::parse("chain.toml", &text).unwrap();
    let still = scene.world_matrices(0).unwrap();
    let moved = scene.world_matrices(1).unwrap();
    let shift = Mat4::from_translation(Vec3::new(0.0, 0.0, -2.0));
    for i in 0..3 {
        assert!(moved[i].abs_diff_eq(shift * still[i], 1e-6), "object {i}");
    }
}

#[test]
fn a_mesh_file_is_loaded_once_and_keeps_its_materials_unless_overridden() {
    let obj = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/meshes/airplane.obj");
    let text = format!(
        "[[object]]\nname = \"a\"\nmesh = {obj:?}\n\n[[object]]\nname = \"b\"\nmesh = {obj:?}\ncolor = \"#ff0000\"\n"
    );
    let scene = Scene::parse("planes.toml", &text).unwrap();
    assert_eq!(scene.meshes().len(), 1, "one file, one load");
    assert!(!scene.meshes()[0].materials().is_empty(), "the MTL materials are loaded");
    let frame = scene.frame(0).unwrap();
    assert_eq!(frame.items[0].color, None, "no override: the MTL colors apply");
    assert_eq!(frame.items[1].color, Some(Vec3::new(1.0, 0.0, 0.0)), "#ff0000 in linear RGB");
}
