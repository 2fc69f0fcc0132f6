//! Every op in a scene file produces exactly the matrix the library builds for
//! the same string, alone and composed in the listed order.

use gimbal::scene::Scene;
use gimbal::transform::op::{OP_NAMES, Op, compose};
use glam::Mat4;

/// At least one sample of every op and every variant of its arguments.
fn samples() -> Vec<String> {
    let mut ops: Vec<String> = [
        "translate 1 -2 0.5",
        "scale 2",
        "scale 1 2 -3",
        "reflect xy",
        "reflect xz",
        "reflect yz",
        "rotate-x 30deg",
        "rotate-y -45deg",
        "rotate-z 0.5rad",
        "rotate-2d 40deg",
        "rotate-2d -30deg about 0.5 -0.25",
        "axis 1 2 3 40deg",
        "axis 1 1 0 60deg through 0.5 0 0",
        "quat 0.5 0.5 0.5 0.5",
        "matrix 1 0.5 0 1  0 1 0 2  0.25 0 1 3  0 0 0.3 2",
        "perspective 60deg 1.5 0.5 20",
        "ortho -2 2 -1 1 0.1 10",
        "basis 1 0.3 0  -0.2 1 0  0 0 1",
        "basis 0 -1 0  1 0 0  0 0 1  2 2 0",
    ]
    .map(String::from)
    .to_vec();
    for pair in ["xy", "xz", "yx", "yz", "zx", "zy"] {
        ops.push(format!("shear {pair} 0.5"));
    }
    for order in ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] {
        ops.push(format!("euler {order} 30deg 20deg 50deg"));
        ops.push(format!("euler {order} 30deg 20deg 50deg intrinsic"));
    }
    ops
}

fn scene_with(ops: &[String]) -> Scene {
    let list: Vec<String> = ops.iter().map(|op| format!("{op:?}")).collect();
    let text =
        format!("[[object]]\nname = \"f\"\nprimitive = \"letter_f\"\ntransform = [{}]\n", list.join(", "));
    Scene::parse("ops.toml", &text).unwrap_or_else(|e| panic!("{e}"))
}

fn library_matrix(op: &str) -> Mat4 {
    op.parse::<Op>().unwrap_or_else(|e| panic!("{e}")).matrix().unwrap()
}

#[test]
fn the_samples_cover_every_op_name() {
    let samples = samples();
    for name in OP_NAMES {
        assert!(
            samples.iter().any(|s| s.split_whitespace().next() == Some(name)),
            "no scene sample of `{name}`"
        );
    }
}

#[test]
fn each_op_gives_exactly_the_library_matrix() {
    for op in samples() {
        let scene = scene_with(std::slice::from_ref(&op));
        let expected = library_matrix(&op);
        assert_eq!(scene.objects()[0].local, expected, "`{op}`");
        // And that is the model matrix the rasterizer receives.
        assert_eq!(scene.frame(0).unwrap().items[0].model, expected, "`{op}`");
    }
}

#[test]
fn ops_compose_in_the_listed_order() {
    let chain: Vec<String> = ["scale 1 2 1", "rotate-z 90deg", "translate 1 0 0"].map(String::from).to_vec();
    let scene = scene_with(&chain);
    let ops: Vec<Op> = chain.iter().map(|s| s.parse().unwrap()).collect();
    let expected = compose(&ops).unwrap();
    assert_eq!(scene.objects()[0].local, expected);
    // [A, B, C] is C · B · A: the point (0, 1, 0) is stretched to (0, 2, 0),
    // turned to (−2, 0, 0), then moved to (−1, 0, 0).
    let p = scene.objects()[0].local.transform_point3(glam::Vec3::Y);
    assert!(p.abs_diff_eq(glam::Vec3::new(-1.0, 0.0, 0.0), 1e-6), "{p}");
    // The reverse order is a different matrix, so order really is kept.
    let reversed: Vec<String> = chain.iter().rev().cloned().collect();
    assert_ne!(scene_with(&reversed).objects()[0].local, expected);
}

#[test]
fn a_long_chain_of_every_sample_matches_compose() {
    // Projections are left out: their product with everything else can be singular.
    let chain: Vec<String> =
        samples().into_iter().filter(|s| !s.starts_with("perspective") && !s.starts_with("ortho")).collect();
    let ops: Vec<Op> = chain.iter().map(|s| s.parse().unwrap()).collect();
    assert_eq!(scene_with(&chain).objects()[0].local, compose(&ops).unwrap());
}
