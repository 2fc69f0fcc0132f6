//! The golden suite is exhaustive: every op of the transform vocabulary, every
//! Euler order in both frames, every transformation type of issue 5 and every
//! renderer feature has a golden scene (and so a golden image, which
//! tests/golden.rs demands). Each test fails naming what is missing.

use std::collections::BTreeSet;

use gimbal::camera::Projection;
use gimbal::raster::{Shading, Ssaa};
use gimbal::scene::Scene;
use gimbal::transform::euler::{Order, RotationAxes};
use gimbal::transform::op::{OP_NAMES, Op};

use crate::golden_support::{golden_dir, scene_path, scene_paths};

/// Every op string in a scene file's `[[object]]` transforms, parsed.
fn scene_ops(path: &std::path::Path) -> Vec<Op> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let table: toml::Table = text.parse().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let objects = table.get("object").and_then(toml::Value::as_array).cloned().unwrap_or_default();
    objects
        .iter()
        .filter_map(|object| object.get("transform").and_then(toml::Value::as_array).cloned())
        .flatten()
        .map(|op| {
            let text =
                op.as_str().unwrap_or_else(|| panic!("{}: a transform that is not a string", path.display()));
            text.parse().unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        })
        .collect()
}

fn all_ops() -> Vec<Op> {
    scene_paths().iter().flat_map(|(_, path)| scene_ops(path)).collect()
}

fn load(path: &std::path::Path) -> Scene {
    Scene::load(path).unwrap_or_else(|e| panic!("{e}"))
}

/// Fails listing `missing` when it is not empty.
fn assert_none_missing(what: &str, missing: &[String]) {
    assert!(missing.is_empty(), "no golden scene for {what}: {}", missing.join(", "));
}

#[test]
fn every_op_name_has_a_golden_scene() {
    let used: BTreeSet<&str> = all_ops().iter().map(Op::name).collect();
    let missing: Vec<String> =
        OP_NAMES.iter().filter(|name| !used.contains(*name)).map(|n| n.to_string()).collect();
    assert_none_missing("these ops", &missing);
}

#[test]
fn every_euler_order_has_a_golden_in_both_frames() {
    let used: BTreeSet<(String, String)> = all_ops()
        .iter()
        .filter_map(|op| match op {
            Op::Euler(e) => Some((e.order.to_string(), e.axes.to_string())),
            _ => None,
        })
        .collect();
    let mut missing = Vec::new();
    for order in Order::ALL {
        for frame in [RotationAxes::Extrinsic, RotationAxes::Intrinsic] {
            let key = (order.to_string(), frame.to_string());
            if !used.contains(&key) {
                missing.push(format!("euler {} {}", key.0, key.1));
            }
        }
    }
    assert_none_missing("these Euler orders", &missing);
    assert_eq!(used.len(), 24, "{used:?}");
}

/// The transformation types issue 5 §2 lists, each with the scene that shows it.
const TRANSFORMATION_SCENES: &[&str] = &[
    "translate",
    "scale_uniform",
    "scale_per_axis",
    "scale_negative",
    "shear_xy",
    "shear_xz",
    "shear_yx",
    "shear_yz",
    "shear_zx",
    "shear_zy",
    "reflect_xy",
    "reflect_xz",
    "reflect_yz",
    "rotate_x",
    "rotate_y",
    "rotate_z",
    "rotate_2d_origin",
    "rotate_2d_about_point",
    "gimbal_lock",
    "axis_through_point",
    "axis_through_point_seven_steps",
    "axis_through_point_matrix",
    "quaternion",
    "quaternion_concatenation",
    "lerp_midpoint",
    "slerp_midpoint",
    "general_p_row",
    "general_o_corner",
    "ortho",
    "perspective",
    "look_at",
    "hierarchy",
    "change_of_basis",
    "km_inverse",
];

#[test]
fn every_transformation_type_has_its_scene_and_golden() {
    let mut missing = Vec::new();
    for name in TRANSFORMATION_SCENES {
        if !scene_path(name).exists() {
            missing.push(format!("{name} (assets/scenes/golden/{name}.toml)"));
        } else if !golden_dir().join(format!("{name}.png")).exists() {
            missing.push(format!("{name} (golden/{name}.png)"));
        }
    }
    assert_none_missing("these transformation types", &missing);
}

/// The renderer features issue 5 §2 lists; [`features_of`] finds them in a scene.
const FEATURES: &[&str] = &[
    "shading unlit",
    "shading flat",
    "shading gouraud",
    "shading phong",
    "shading normals",
    "ssaa 1",
    "ssaa 4",
    "ssaa 16",
    "wireframe overlay",
    "texture",
    "near-plane clipping",
    "orthographic",
    "perspective",
];

/// The features a golden scene exercises, read from the loaded scene (not its
/// name): what its objects, settings and camera actually do at the golden frame.
fn features_of(scene: &Scene) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let drawn: Vec<_> = scene.objects().iter().filter(|o| o.mesh.is_some()).collect();
    for object in &drawn {
        let mode = match object.shading {
            Shading::Unlit => "unlit",
            Shading::Flat => "flat",
            Shading::Gouraud => "gouraud",
            Shading::Phong => "phong",
            Shading::Normals => "normals",
        };
        found.insert(format!("shading {mode}"));
        if object.wireframe {
            found.insert("wireframe overlay".to_string());
        }
    }
    let samples = match scene.settings().ssaa {
        Ssaa::X1 => 1,
        Ssaa::X4 => 4,
        Ssaa::X16 => 16,
    };
    found.insert(format!("ssaa {samples}"));
    let frame = scene.golden().frame;
    let camera = scene.camera_at(frame).unwrap_or_else(|e| panic!("{e}"));
    found.insert(
        match camera.projection {
            Projection::Perspective { .. } => "perspective",
            Projection::Orthographic { .. } => "orthographic",
        }
        .to_string(),
    );
    let world = scene.world_matrices(frame).unwrap_or_else(|e| panic!("{e}"));
    let view = camera.view().unwrap_or_else(|e| panic!("{e}"));
    for (object, world) in scene.objects().iter().zip(&world) {
        let Some(mesh) = object.mesh.map(|i| &scene.meshes()[i]) else { continue };
        if mesh.materials().iter().any(|m| m.diffuse_texture.is_some()) {
            found.insert("texture".to_string());
        }
        // The near plane cuts the mesh when some vertex is nearer than it and some farther.
        let depths: Vec<f32> =
            mesh.positions().iter().map(|&p| -(view * *world).transform_point3(p).z).collect();
        let nearer = depths.iter().any(|&d| d < camera.near());
        let farther = depths.iter().any(|&d| d > camera.near());
        if nearer && farther {
            found.insert("near-plane clipping".to_string());
        }
    }
    found
}

#[test]
fn every_renderer_feature_has_a_golden_scene() {
    let mut seen = BTreeSet::new();
    for (_, path) in scene_paths() {
        seen.extend(features_of(&load(&path)));
    }
    let missing: Vec<String> =
        FEATURES.iter().filter(|f| !seen.contains(**f)).map(|f| f.to_string()).collect();
    assert_none_missing("these renderer features", &missing);
}

#[test]
fn the_feature_scenes_show_the_feature_their_name_claims() {
    // The coverage above could be met by accident; the named scenes must each show theirs.
    let claims = [
        ("feature_shading_unlit", "shading unlit"),
        ("feature_shading_flat", "shading flat"),
        ("feature_shading_gouraud", "shading gouraud"),
        ("feature_shading_phong", "shading phong"),
        ("feature_shading_normals", "shading normals"),
        ("feature_ssaa_1", "ssaa 1"),
        ("feature_ssaa_4", "ssaa 4"),
        ("feature_ssaa_16", "ssaa 16"),
        ("feature_wireframe", "wireframe overlay"),
        ("feature_texture", "texture"),
        ("feature_near_clip", "near-plane clipping"),
        ("ortho", "orthographic"),
        ("perspective", "perspective"),
    ];
    for (name, feature) in claims {
        let features = features_of(&load(&scene_path(name)));
        assert!(features.contains(feature), "{name} does not show `{feature}`: {features:?}");
    }
    // And a scene that does not cut its mesh is not counted as near-plane clipping.
    assert!(!features_of(&load(&scene_path("rotate_z"))).contains("near-plane clipping"));
}

#[test]
fn every_golden_image_has_its_scene_and_none_awaits_review() {
    let scenes: BTreeSet<String> = scene_paths().into_iter().map(|(name, _)| name).collect();
    let dir = golden_dir();
    let mut orphans = Vec::new();
    let mut pending = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let file = entry.unwrap().file_name().to_string_lossy().into_owned();
        if let Some(name) = file.strip_suffix(".new.png") {
            pending.push(name.to_string());
        } else if let Some(name) = file.strip_suffix(".png")
            && !scenes.contains(name)
        {
            orphans.push(name.to_string());
        }
    }
    assert!(orphans.is_empty(), "goldens without a scene in assets/scenes/golden/: {}", orphans.join(", "));
    assert!(
        pending.is_empty(),
        "review copies awaiting a look (rename to NAME.png once right): {}",
        pending.join(", ")
    );
}
