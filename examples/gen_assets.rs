//! Regenerates `assets/meshes/*.obj` and `assets/textures/checker.png` from the
//! primitives in `gimbal::mesh::primitives`, so the shipped assets can always be rebuilt
//! (and `tests/mesh_assets.rs` checks they still match their generator).
//!
//! Run from the repository root: `cargo run --example gen_assets`.

use std::path::Path;

use gimbal::mesh::{Mesh, WriteOptions, primitives};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
    let meshes = root.join("meshes");
    std::fs::create_dir_all(&meshes)?;
    std::fs::create_dir_all(root.join("textures"))?;
    let assets: [(&str, Mesh); 8] = [
        ("cube", primitives::cube()),
        ("uv_sphere", primitives::uv_sphere(32, 16)?),
        ("icosphere", primitives::icosphere(3)?),
        ("torus", primitives::torus(1.0, 0.35, 48, 24)?),
        ("airplane", primitives::airplane()),
        ("arrow", primitives::arrow()),
        ("letter_f", primitives::letter_f()),
        ("textured_cube", primitives::textured_cube()),
    ];
    // Textures go to assets/textures/<material>.png, referenced as ../textures/... .
    let options = WriteOptions { texture_folder: "../textures".to_string() };
    for (name, mesh) in &assets {
        let path = meshes.join(format!("{name}.obj"));
        mesh.write_obj_with(&path, &options)?;
        println!("wrote {} ({} triangles)", path.display(), mesh.triangle_count());
    }
    Ok(())
}
