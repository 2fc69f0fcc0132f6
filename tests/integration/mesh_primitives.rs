//! Every primitive keeps the `Mesh` guarantees, is counter-clockwise from outside with
//! normals that agree, and (when closed) is watertight; plus shape-specific facts.

use std::collections::HashMap;

use gimbal::mesh::{Bounds, Mesh, MeshData, face_cross, primitives};
use glam::{Vec2, Vec3};

/// Every primitive, whether it is a closed surface, and its name.
fn all_primitives() -> Vec<(&'static str, Mesh, bool)> {
    vec![
        ("cube", primitives::cube(), true),
        ("textured_cube", primitives::textured_cube(), true),
        ("uv_sphere 3x2", primitives::uv_sphere(3, 2).unwrap(), true),
        ("uv_sphere 32x16", primitives::uv_sphere(32, 16).unwrap(), true),
        ("icosphere 0", primitives::icosphere(0).unwrap(), true),
        ("icosphere 3", primitives::icosphere(3).unwrap(), true),
        ("torus", primitives::torus(1.0, 0.35, 48, 24).unwrap(), true),
        ("torus 3x3", primitives::torus(1.0, 0.5, 3, 3).unwrap(), true),
        ("airplane", primitives::airplane(), true),
        ("arrow", primitives::arrow(), true),
        ("letter_f", primitives::letter_f(), true),
        ("grid_quad 1", primitives::grid_quad(1).unwrap(), false),
        ("grid_quad 16", primitives::grid_quad(16).unwrap(), false),
        ("fan 64", primitives::fan(64).unwrap(), false),
        ("checker_plane", primitives::checker_plane(4).unwrap(), false),
    ]
}

/// Each vertex's index among distinct positions (−0 equal to +0).
fn weld(mesh: &Mesh) -> Vec<usize> {
    let mut ids: HashMap<[u32; 3], usize> = HashMap::new();
    mesh.positions()
        .iter()
        .map(|p| {
            let key = [(p.x + 0.0).to_bits(), (p.y + 0.0).to_bits(), (p.z + 0.0).to_bits()];
            let next = ids.len();
            *ids.entry(key).or_insert(next)
        })
        .collect()
}

/// Directed edges between welded positions, with how often each occurs.
fn directed_edges(mesh: &Mesh) -> HashMap<(usize, usize), usize> {
    let welded = weld(mesh);
    let mut edges = HashMap::new();
    for t in mesh.indices().chunks_exact(3) {
        let w = [welded[t[0] as usize], welded[t[1] as usize], welded[t[2] as usize]];
        for k in 0..3 {
            *edges.entry((w[k], w[(k + 1) % 3])).or_insert(0) += 1;
        }
    }
    edges
}

/// The volume enclosed, positive when the triangles face outward (divergence theorem).
fn signed_volume(mesh: &Mesh) -> f64 {
    (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t).map(|p| p.as_dvec3());
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

#[test]
fn every_primitive_keeps_the_mesh_guarantees() {
    for (name, mesh, _) in all_primitives() {
        Mesh::new(mesh.clone().into_data()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut used = vec![false; mesh.positions().len()];
        mesh.indices().iter().for_each(|&i| used[i as usize] = true);
        assert!(used.iter().all(|&u| u), "{name}: a vertex is unused");
        assert_eq!(mesh.degenerate_triangle_count(), 0, "{name}");
        for n in mesh.normals() {
            assert!((n.length() - 1.0).abs() < 1e-6, "{name}: normal {n} not unit");
        }
    }
}

#[test]
fn vertex_normals_agree_with_the_winding() {
    for (name, mesh, _) in all_primitives() {
        for t in 0..mesh.triangle_count() {
            let [a, b, c] = mesh.triangle_positions(t);
            let face = face_cross(a, b, c).normalize();
            for k in 0..3 {
                let normal = mesh.normals()[mesh.indices()[3 * t + k] as usize];
                // Smooth normals lean away from the face normal by less than a right angle.
                assert!(normal.dot(face) > 0.2, "{name}: triangle {t} corner {k}: {normal} vs face {face}");
            }
        }
    }
}

#[test]
fn closed_primitives_are_watertight_and_face_outward() {
    for (name, mesh, closed) in all_primitives().into_iter().filter(|p| p.2) {
        let edges = directed_edges(&mesh);
        for (&(a, b), &count) in &edges {
            assert_eq!(count, 1, "{name}: edge {a}->{b} used {count} times in one direction");
            assert_eq!(edges.get(&(b, a)), Some(&1), "{name}: edge {a}->{b} has no opposite twin");
        }
        assert!(closed && signed_volume(&mesh) > 0.0, "{name}: faces point inward");
    }
}

#[test]
fn open_primitives_are_manifold_with_the_expected_boundary() {
    let expected_boundary = [("grid_quad 1", 4), ("grid_quad 16", 64), ("fan 64", 64), ("checker_plane", 4)];
    for (name, mesh, _) in all_primitives().into_iter().filter(|p| !p.2) {
        let edges = directed_edges(&mesh);
        assert!(edges.values().all(|&count| count == 1), "{name}: a directed edge repeats");
        let boundary = edges.keys().filter(|(a, b)| !edges.contains_key(&(*b, *a))).count();
        let expected = expected_boundary.iter().find(|e| e.0 == name).unwrap().1;
        assert_eq!(boundary, expected, "{name}");
        assert!(mesh.normals().iter().all(|&n| n == Vec3::Z), "{name}: flat shapes face +Z");
        for t in 0..mesh.triangle_count() {
            let [a, b, c] = mesh.triangle_positions(t);
            assert!(face_cross(a, b, c).z > 0.0, "{name}: triangle {t} is clockwise from +Z");
        }
    }
}

#[test]
fn cube_has_axis_aligned_faces_and_unit_uvs() {
    let cube = primitives::cube();
    assert_eq!((cube.positions().len(), cube.triangle_count()), (24, 12));
    assert_eq!(cube.bounds(), Some(Bounds { min: Vec3::splat(-1.0), max: Vec3::ONE }));
    for (p, n) in cube.positions().iter().zip(cube.normals()) {
        // Each vertex lies on the face its normal names, and normals are exact axes.
        assert_eq!(p.dot(*n), 1.0);
        assert_eq!(n.abs().max_element(), 1.0);
        assert_eq!(n.abs().element_sum(), 1.0);
    }
    for uv in cube.uvs() {
        assert!(uv.x == 0.0 || uv.x == 1.0);
        assert!(uv.y == 0.0 || uv.y == 1.0);
    }
    // The +Z face reads upright from the front: u with +X, v with +Y.
    for ((p, n), uv) in cube.positions().iter().zip(cube.normals()).zip(cube.uvs()) {
        if *n == Vec3::Z {
            assert_eq!(*uv, Vec2::new((p.x + 1.0) / 2.0, (p.y + 1.0) / 2.0));
        }
    }
}

#[test]
fn spheres_lie_on_the_unit_sphere_with_radial_normals() {
    for mesh in [primitives::uv_sphere(32, 16).unwrap(), primitives::icosphere(3).unwrap()] {
        for (p, n) in mesh.positions().iter().zip(mesh.normals()) {
            assert!((p.length() - 1.0).abs() < 1e-6, "{p}");
            assert!((*n - p.normalize()).length() < 1e-6);
        }
    }
    assert_eq!(primitives::icosphere(2).unwrap().positions().len(), 10 * 16 + 2);
    let sphere = primitives::uv_sphere(8, 4).unwrap();
    let poles: Vec<(Vec3, Vec2)> = sphere
        .positions()
        .iter()
        .zip(sphere.uvs())
        .filter(|(p, _)| p.y.abs() == 1.0)
        .map(|(p, uv)| (*p, *uv))
        .collect();
    assert_eq!(poles.len(), 2 * 8, "one pole vertex per slice at each pole");
    assert!(poles.iter().all(|(p, uv)| p.x == 0.0 && p.z == 0.0 && uv.y == (p.y + 1.0) / 2.0));
    // Each pole vertex sits at the middle u of the one slice it closes.
    for t in sphere.indices().chunks_exact(3) {
        let corners: Vec<(Vec3, Vec2)> =
            t.iter().map(|&i| (sphere.positions()[i as usize], sphere.uvs()[i as usize])).collect();
        if let Some((_, pole_uv)) = corners.iter().find(|(p, _)| p.y.abs() == 1.0) {
            let others: Vec<f32> =
                corners.iter().filter(|(p, _)| p.y.abs() != 1.0).map(|(_, uv)| uv.x).collect();
            assert_eq!(pole_uv.x, (others[0] + others[1]) / 2.0);
        }
    }
}

#[test]
fn torus_surface_is_minor_radius_from_the_ring() {
    let (major, minor) = (1.0, 0.35);
    let torus = primitives::torus(major, minor, 48, 24).unwrap();
    for (p, n) in torus.positions().iter().zip(torus.normals()) {
        let ring_point = Vec3::new(p.x, 0.0, p.z).normalize() * major;
        assert!(((*p - ring_point).length() - minor).abs() < 1e-6);
        assert!((*n - (*p - ring_point) / minor).length() < 1e-5);
    }
    let b = torus.bounds().unwrap();
    assert!((b.max.x - 1.35).abs() < 1e-6 && (b.max.y - 0.35).abs() < 1e-6);
}

#[test]
fn airplane_points_its_nose_along_negative_z_and_its_fin_up() {
    let plane = primitives::airplane();
    let bounds = plane.bounds().unwrap();
    assert_eq!(bounds.min.z, -1.0);
    let nose: Vec<&Vec3> = plane.positions().iter().filter(|p| p.z == -1.0).collect();
    assert!(nose.iter().all(|p| p.x == 0.0 && p.y == 0.0), "the nose is a single point on the axis");
    assert_eq!((bounds.min.x, bounds.max.x), (-1.0, 1.0));
    let part_points = |name: &str| {
        let part = plane.parts().iter().find(|p| p.name == name).unwrap();
        let first = part.first_triangle as usize;
        let corners = &plane.indices()[3 * first..3 * (first + part.triangle_count as usize)];
        (corners.iter().map(|&i| plane.positions()[i as usize]).collect::<Vec<_>>(), part.material.unwrap())
    };
    let (port, red) = part_points("wing_port");
    let (starboard, green) = part_points("wing_starboard");
    let (fin, _) = part_points("fin");
    assert!(port.iter().all(|p| p.x < 0.0) && starboard.iter().all(|p| p.x > 0.0));
    assert!(plane.materials()[red].diffuse.x > 0.5 && plane.materials()[green].diffuse.y > 0.5);
    assert_eq!(fin.iter().map(|p| p.y).fold(f32::MIN, f32::max), bounds.max.y, "the fin is the top");
    assert!(bounds.max.y > -bounds.min.y, "up and down differ");
}

#[test]
fn letter_f_has_no_symmetry() {
    let f = primitives::letter_f();
    let welded: Vec<[u32; 3]> =
        f.positions().iter().map(|p| (*p + 0.0).to_array().map(f32::to_bits)).collect();
    let set: std::collections::HashSet<[u32; 3]> = welded.into_iter().collect();
    let maps_onto_itself = |m: fn(Vec3) -> Vec3| {
        f.positions().iter().all(|&p| set.contains(&(m(p) + Vec3::ZERO).to_array().map(f32::to_bits)))
    };
    assert!(maps_onto_itself(|p| p), "identity sanity check");
    assert!(!maps_onto_itself(|p| Vec3::new(-p.x, p.y, p.z)), "mirror in x");
    assert!(!maps_onto_itself(|p| Vec3::new(p.x, -p.y, p.z)), "mirror in y");
    assert!(!maps_onto_itself(|p| Vec3::new(-p.x, -p.y, p.z)), "half turn about z");
    // The front face is at z = +0.15 and faces +Z.
    let front = f.positions().iter().zip(f.normals()).filter(|(_, n)| **n == Vec3::Z);
    assert!(front.clone().count() > 0 && front.clone().all(|(p, _)| p.z == 0.15));
    let b = f.bounds().unwrap();
    assert!((b.size() - Vec3::new(0.9, 1.4, 0.3)).abs().max_element() < 1e-6);
}

#[test]
fn arrow_runs_from_the_origin_to_the_tip_on_positive_z() {
    let arrow = primitives::arrow();
    let b = arrow.bounds().unwrap();
    assert_eq!((b.min.z, b.max.z), (0.0, 1.0));
    assert!((b.max.x - 0.12).abs() < 1e-6 && (b.min.y + 0.12).abs() < 1e-6);
    assert!(arrow.positions().iter().filter(|p| p.z == 1.0).all(|p| p.x == 0.0 && p.y == 0.0));
}

#[test]
fn grid_and_fan_place_their_vertices_where_documented() {
    let grid = primitives::grid_quad(4).unwrap();
    assert_eq!(
        grid.bounds(),
        Some(Bounds { min: Vec3::new(-1.0, -1.0, 0.0), max: Vec3::new(1.0, 1.0, 0.0) })
    );
    assert!(grid.positions().contains(&Vec3::new(-0.5, 0.5, 0.0)));
    let fan = primitives::fan(64).unwrap();
    let centre_uses = fan.indices().iter().filter(|&&i| fan.positions()[i as usize] == Vec3::ZERO).count();
    assert_eq!(centre_uses, 64);
    assert!(fan.positions().contains(&Vec3::X));
}

#[test]
fn out_of_range_parameters_are_errors_naming_them() {
    let errors = [
        primitives::uv_sphere(2, 8).unwrap_err(),
        primitives::uv_sphere(8, 1).unwrap_err(),
        primitives::uv_sphere(3000, 8).unwrap_err(),
        primitives::icosphere(9).unwrap_err(),
        primitives::torus(1.0, 1.0, 8, 8).unwrap_err(),
        primitives::torus(f32::NAN, 0.1, 8, 8).unwrap_err(),
        primitives::torus(1.0, 0.2, 2, 8).unwrap_err(),
        primitives::grid_quad(0).unwrap_err(),
        primitives::fan(2).unwrap_err(),
        primitives::checker_plane(0).unwrap_err(),
    ];
    assert_eq!(errors[0].to_string(), "uv_sphere: segments is 2, expected 3..=2048");
    assert_eq!(errors[1].parameter, "rings");
    assert_eq!(
        errors[4].to_string(),
        "torus: radii (major, minor) is (1, 1), expected finite with 0 < minor < major"
    );
    assert_eq!(errors[6].parameter, "segments");
}

#[test]
fn fit_to_unit_box_centres_and_scales_the_longest_side_to_one() {
    for (name, mesh, _) in all_primitives() {
        let m = mesh.fit_to_unit_box();
        let moved: Vec<Vec3> = mesh.positions().iter().map(|&p| m.transform_point3(p)).collect();
        let b = Bounds::of_points(&moved).unwrap();
        assert!((b.largest_side() - 1.0).abs() < 1e-6, "{name}: {}", b.largest_side());
        assert!(b.center().abs().max_element() < 1e-6, "{name}: {}", b.center());
    }
    assert_eq!(Mesh::default().fit_to_unit_box(), glam::Mat4::IDENTITY);
    let point = Mesh::new(MeshData {
        positions: vec![Vec3::new(3.0, 4.0, 5.0)],
        normals: vec![Vec3::Z],
        ..MeshData::default()
    })
    .unwrap();
    assert_eq!(point.fit_to_unit_box().transform_point3(Vec3::new(3.0, 4.0, 5.0)), Vec3::ZERO);
}

#[test]
fn flat_shading_a_smooth_sphere_gives_face_normals() {
    let sphere = primitives::uv_sphere(12, 6).unwrap();
    let flat = sphere.to_flat_shaded();
    assert_eq!(flat.positions().len(), 3 * sphere.triangle_count());
    assert_eq!(flat.parts(), sphere.parts());
    Mesh::new(flat.clone().into_data()).unwrap();
    for t in 0..flat.triangle_count() {
        let [a, b, c] = flat.triangle_positions(t);
        let face = face_cross(a, b, c).normalize();
        assert!((0..3).all(|k| flat.normals()[3 * t + k] == face));
        assert_eq!([a, b, c], sphere.triangle_positions(t));
    }
}
