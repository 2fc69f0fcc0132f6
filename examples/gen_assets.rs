//! Regenerates `assets/meshes/*.obj` and `assets/textures/checker.png` from the
//! primitives in `gimbal::mesh::primitives`, so the shipped assets can always be rebuilt
//! (and `tests/mesh_assets.rs` checks they still match their generator).
//!
//! Run from the repository root: `cargo run --example gen_assets`.

use std::path::Path;

use gimbal::mesh::{WriteOptions, primitives};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
    let meshes = root.join("meshes");
    std::fs::create_dir_all(&meshes)?;
    std::fs::create_dir_all(root.join("textures"))?;
    // Textures go to assets/textures/<material>.png, referenced as ../textures/... .
    let options = WriteOptions { texture_folder: "../textures".to_string() };
    for (name, build) in primitives::NAMED {
        let mesh = build()?;
        let path = meshes.join(format!("{name}.obj"));
        mesh.write_obj_with(&path, &options)?;
        println!("wrote {} ({} triangles)", path.display(), mesh.triangle_count());
    }
    Ok(())
}
