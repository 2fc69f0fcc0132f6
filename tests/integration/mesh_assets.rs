//! The shipped assets are exactly what their generator (examples/gen_assets.rs) makes:
//! loading each OBJ gives the primitive bit for bit, textures included.

use std::path::PathBuf;

use gimbal::mesh::{LoadOptions, Mesh, MeshWriteError, primitives};
use gimbal::texture::Texture;

fn asset(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets").join(name)
}

#[test]
fn every_mesh_asset_loads_as_its_primitive() {
    let shipped: Vec<String> = std::fs::read_dir(asset("meshes"))
        .unwrap()
        .filter_map(|entry| entry.unwrap().file_name().into_string().ok())
        .filter_map(|file| file.strip_suffix(".obj").map(str::to_string))
        .collect();
    assert_eq!(shipped.len(), primitives::NAMED.len(), "assets/meshes holds {shipped:?}");
    for (name, build) in primitives::NAMED {
        let primitive = build().unwrap();
        let path = asset(&format!("meshes/{name}.obj"));
        let (loaded, report) = Mesh::load_obj_with(&path, &LoadOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e} (rerun `cargo run --example gen_assets`?)"));
        assert!(report.warnings.is_empty(), "{name}: {:?}", report.warnings);
        assert_eq!(report.degenerate_triangles, 0);
        assert!(
            loaded == primitive,
            "{name}.obj drifted from its generator: rerun `cargo run --example gen_assets`"
        );
    }
}

#[test]
fn checker_png_is_the_generated_checkerboard() {
    let loaded = Texture::load(&asset("textures/checker.png")).unwrap();
    assert_eq!(loaded, primitives::checker_texture());
    let decoded = gimbal::golden::load_png(&asset("textures/checker.png")).unwrap();
    assert_eq!(decoded.as_raw(), &primitives::checker_rgba8());
}

#[test]
fn a_written_textured_mesh_loads_back_identical() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("plane.obj");
    let plane = primitives::checker_plane(3).unwrap();
    plane.write_obj(&path).unwrap();
    assert!(dir.path().join("plane.mtl").exists() && dir.path().join("checker.png").exists());
    assert_eq!(Mesh::load_obj(&path).unwrap(), plane);
}

#[test]
fn writing_refuses_names_that_would_not_survive() {
    let dir = tempfile::tempdir().unwrap();
    let named = |name: &str| {
        let mut data = primitives::cube().into_data();
        data.parts[0].name = name.into();
        Mesh::new(data).unwrap()
    };
    let error = named("two\nlines").write_obj(&dir.path().join("bad.obj")).unwrap_err();
    assert!(error.to_string().contains("part name `two\nlines`"), "{error}");
    assert!(matches!(
        named("tag#1").write_obj(&dir.path().join("bad.obj")),
        Err(MeshWriteError::BadName { what: "part", .. })
    ));
    // A mesh with an index out of range cannot be built, so it never reaches the writer.
    let mut data = named("ok").into_data();
    data.indices[0] = 99;
    assert!(Mesh::new(data).unwrap_err().to_string().contains("index 99"));
    assert!(!dir.path().join("bad.obj").exists());
}

#[test]
fn a_partly_painted_mesh_gets_an_explicit_default_material() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mixed.obj");
    let mut plane = primitives::airplane().into_data();
    plane.parts[1].material = None;
    let plane = Mesh::new(plane).unwrap();
    plane.write_obj(&path).unwrap();
    let loaded = Mesh::load_obj(&path).unwrap();
    let material = &loaded.materials()[loaded.parts()[1].material.unwrap()];
    assert_eq!(material.name, "gimbal_default");
    assert_eq!(loaded.parts()[2].material, plane.parts()[2].material, "later parts keep their own");
}

#[test]
fn texture_file_names_cannot_escape_their_folder() {
    let dir = tempfile::tempdir().unwrap();
    let mut cube = primitives::textured_cube();
    cube.materials_mut()[0].name = "../up and/away".to_string();
    cube.write_obj(&dir.path().join("cube.obj")).unwrap();
    assert!(dir.path().join("___up_and_away.png").exists());
    let loaded = Mesh::load_obj(&dir.path().join("cube.obj")).unwrap();
    assert_eq!(loaded.materials()[0].diffuse_texture, cube.materials()[0].diffuse_texture);
}
