//! Loading OBJ and MTL files: what is accepted, what each kind of bad file says, and
//! that no input panics.

use std::path::{Path, PathBuf};

use gimbal::mesh::{LineProblem, LoadOptions, Mesh, MeshError, NormalMode, primitives};
use glam::{Vec2, Vec3};
use proptest::prelude::*;

fn write(dir: &Path, name: &str, text: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).unwrap();
    }
    std::fs::write(&path, text).unwrap();
    path
}

fn load_text(text: &str) -> Result<(Mesh, gimbal::mesh::LoadReport), MeshError> {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "mesh.obj", text);
    Mesh::load_obj_with(&path, &LoadOptions::default())
}

/// Loads `text` as `bad.obj`, expecting an error on `line`; returns the problem after
/// checking the message names the file and line.
fn line_problem(text: &str, line: usize) -> LineProblem {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "bad.obj", text);
    match Mesh::load_obj(&path) {
        Err(error @ MeshError::Line { .. }) => {
            let message = error.to_string();
            assert!(message.starts_with(&format!("{}:{line}: ", path.display())), "{message}");
            let MeshError::Line { line: got, problem, .. } = error else { unreachable!() };
            assert_eq!(got, line, "{message}");
            problem
        }
        other => panic!("expected a line error for {text:?}, got {other:?}"),
    }
}

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#[test]
fn missing_and_unreadable_files_name_the_path() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nowhere.obj");
    let error = Mesh::load_obj(&missing).unwrap_err();
    assert!(matches!(&error, MeshError::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound));
    assert!(error.to_string().starts_with(&format!("cannot read {}: ", missing.display())));
    let folder = Mesh::load_obj(dir.path()).unwrap_err();
    assert!(matches!(folder, MeshError::Io { .. }), "{folder}");
}

#[test]
fn malformed_vertex_lines_name_their_line() {
    let wrong_count = |keyword: &str, found| LineProblem::WrongCount {
        keyword: keyword.into(),
        expected: match keyword {
            "v" => "3, 4 (with w) or 6 (with a color)",
            "vt" => "2 or 3",
            _ => "3",
        },
        found,
    };
    assert_eq!(line_problem("# two numbers\nv 1 2\n", 2), wrong_count("v", 2));
    assert_eq!(line_problem("v 1 2 3 4 5\n", 1), wrong_count("v", 5));
    assert_eq!(line_problem("vt 0.5\n", 1), wrong_count("vt", 1));
    assert_eq!(line_problem("vn 0 1\n", 1), wrong_count("vn", 2));
    assert_eq!(
        line_problem("v 0 0 0\nv 1 x 3\n", 2),
        LineProblem::NotANumber { keyword: "v".into(), text: "x".into() }
    );
    assert_eq!(line_problem("v 1 2 \\\n3\n", 1), LineProblem::LineContinuation);
}

#[test]
fn nan_and_infinite_values_are_rejected_with_their_line() {
    for (text, bad) in [("nan", "nan"), ("inf", "inf"), ("-infinity", "-infinity")] {
        let problem = line_problem(&format!("{TRIANGLE}v 0 {text} 0\nf 1 2 3\n"), 4);
        assert_eq!(problem, LineProblem::NotFinite { keyword: "v".into(), text: bad.into() });
    }
    // A finite decimal past f32 is out of range, not "not finite".
    let problem = line_problem(&format!("{TRIANGLE}v 0 1e39 0\nf 1 2 3\n"), 4);
    assert_eq!(problem, LineProblem::OutOfF32Range { keyword: "v".into(), text: "1e39".into() });
    assert!(matches!(line_problem("vt 0 NaN\n", 1), LineProblem::NotFinite { .. }));
    assert!(matches!(line_problem("vn 0 0 inf\n", 1), LineProblem::NotFinite { .. }));
    // Finite numbers whose quotient by w overflows.
    assert_eq!(
        line_problem("v 3e38 0 0 1e-10\n", 1),
        LineProblem::NotFinite { keyword: "v".into(), text: "3e38 / 1e-10".into() }
    );
    assert_eq!(line_problem("v 1 1 1 0\n", 1), LineProblem::ZeroW);
}

#[test]
fn bad_face_indices_name_their_line_and_element() {
    let out_of_range = |element, index, defined| LineProblem::IndexOutOfRange { element, index, defined };
    assert_eq!(line_problem(&format!("{TRIANGLE}f 1 2 4\n"), 4), out_of_range("vertex", 4, 3));
    assert_eq!(line_problem(&format!("{TRIANGLE}f -1 -2 -4\n"), 4), out_of_range("vertex", -4, 3));
    assert_eq!(
        line_problem(&format!("{TRIANGLE}f 0 1 2\n"), 4),
        LineProblem::ZeroIndex { element: "vertex" }
    );
    // tobj would silently read a vt index of 0 as "no texture coordinate".
    assert_eq!(
        line_problem(&format!("{TRIANGLE}vt 0 0\nf 1/0 2/1 3/1\n"), 5),
        LineProblem::ZeroIndex { element: "texture coordinate" }
    );
    assert_eq!(
        line_problem(&format!("{TRIANGLE}f 1/1 2/1 3/1\n"), 4),
        out_of_range("texture coordinate", 1, 0)
    );
    assert_eq!(
        line_problem(&format!("{TRIANGLE}vn 0 0 1\nf 1//1 2//9 3//1\n"), 5),
        out_of_range("normal", 9, 1)
    );
    // A reference to a vertex defined later is out of range where it stands.
    assert_eq!(line_problem("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n", 2), out_of_range("vertex", 2, 1));
    // Huge indices must not overflow anything (tobj would multiply them).
    assert_eq!(
        line_problem(&format!("{TRIANGLE}vt 0 0\nf 1/9223372036854775807 2/1 3/1\n"), 5),
        LineProblem::IndexTooLarge { element: "texture coordinate", text: "9223372036854775807".into() }
    );
}

#[test]
fn malformed_faces_name_their_line() {
    let bad = |text: &str| LineProblem::BadFaceVertex { text: text.into() };
    assert_eq!(line_problem(&format!("{TRIANGLE}f 1 2\n"), 4), LineProblem::TooFewFaceVertices { found: 2 });
    assert_eq!(line_problem(&format!("{TRIANGLE}f 1/a 2 3\n"), 4), bad("1/a"));
    assert_eq!(line_problem(&format!("{TRIANGLE}f 1/1/1/1 2 3\n"), 4), bad("1/1/1/1"));
    assert_eq!(line_problem(&format!("{TRIANGLE}f /1 2 3\n"), 4), bad("/1"));
    assert_eq!(
        line_problem(&format!("{TRIANGLE}f 1 2 99999999999999999999\n"), 4),
        LineProblem::IndexTooLarge { element: "vertex", text: "99999999999999999999".into() }
    );
    assert_eq!(
        line_problem(&format!("{TRIANGLE}vt 0 0\nf 1/1 2/1 3/1\nf 1 2 3\n"), 6),
        LineProblem::MixedAttributes { element: "texture coordinate", first_line: 5 }
    );
    assert_eq!(
        line_problem(&format!("{TRIANGLE}vn 0 0 1\nf 1//1 2//1 3\n"), 5),
        LineProblem::MixedAttributes { element: "normal", first_line: 5 }
    );
}

#[test]
fn a_non_utf8_byte_in_a_number_names_its_line() {
    // Names and comments may be Latin-1 (tests/obj_real_world.rs); numbers stay strict.
    let mut bytes = TRIANGLE.as_bytes().to_vec();
    bytes.extend_from_slice(b"v 1 2 3\xe9\nf 1 2 3\n");
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "latin1.obj", &bytes);
    let error = Mesh::load_obj(&path).unwrap_err();
    assert!(
        matches!(error, MeshError::Line { line: 4, problem: LineProblem::NotANumber { .. }, .. }),
        "{error}"
    );
}

#[test]
fn files_without_triangles_are_empty_errors() {
    for text in ["", "# nothing\n", TRIANGLE] {
        let dir = tempfile::tempdir().unwrap();
        let path = write(dir.path(), "empty.obj", text);
        let error = Mesh::load_obj(&path).unwrap_err();
        assert!(matches!(error, MeshError::Empty { .. }), "{text:?}: {error}");
        assert!(error.to_string().contains("empty.obj: the mesh is empty"));
    }
}

#[test]
fn crlf_comments_polygons_and_every_face_form_load() {
    let text = "# a comment\r\n\u{20}\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0 # trailing\r\nv 0 1 0\r\nv 0.5 1.5 0\r\n\
                vt 0 0\r\nvt 1 0\r\nvt 1 1\r\nvn 0 0 1\r\n\
                f 1 2 3 5 4\r\n";
    let (mesh, _) = load_text(text).unwrap();
    // A pentagon fans from its first vertex into three triangles.
    assert_eq!(mesh.triangle_count(), 3);
    assert_eq!(mesh.positions()[4], Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(mesh.indices(), [0, 1, 2, 0, 2, 3, 0, 3, 4]);
    assert!(mesh.uvs().is_empty());

    let (with_uvs, _) =
        load_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n").unwrap();
    assert_eq!(with_uvs.uvs(), [Vec2::ZERO, Vec2::X, Vec2::Y]);
    let (with_normals, _) = load_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n").unwrap();
    assert_eq!(with_normals.normals(), [Vec3::Z; 3], "file normals are normalized");
    let (negative, _) =
        load_text("v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf -3/-1/-1 -2/-1/-1 -1/1/1\n")
            .unwrap();
    assert_eq!(negative.positions(), [Vec3::ZERO, Vec3::X, Vec3::Y]);
}

#[test]
fn odd_but_valid_statements_are_handled() {
    // Byte-order mark, vertex colors on only some vertices (ignored, with a warning),
    // w (divided), a polyline and a point (kept as lines and points, not faces).
    let text = "\u{feff}v 0 0 0 1 0 0\nv 2 0 0 2\nv 0 1 0 0 0 1\nl 1 2 3\np 1\ns off\nf 1 2 3\n";
    let (mesh, report) = load_text(text).unwrap();
    assert_eq!(mesh.positions()[..3], [Vec3::ZERO, Vec3::X, Vec3::Y]);
    assert_eq!(mesh.triangle_count(), 1, "the 3-point polyline is not a triangle");
    assert_eq!((mesh.lines().len(), mesh.points().len(), mesh.colors().len()), (2, 1, 0));
    assert_eq!(report.warnings.len(), 1, "{:?}", report.warnings);
    assert!(report.warnings[0].contains("only 2 of 3 vertices have a color"));
}

#[test]
fn objects_and_groups_become_parts_in_order() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n\
                o first\nf 1 2 3\nf 2 4 3\n\
                g second\nf 1 2 4\n\
                o third\nf 1 2 3 4\n";
    let (mesh, _) = load_text(text).unwrap();
    let parts: Vec<(&str, u32, u32)> =
        mesh.parts().iter().map(|p| (p.name.as_str(), p.first_triangle, p.triangle_count)).collect();
    assert_eq!(parts, [("first", 0, 2), ("second", 2, 1), ("third", 3, 2)]);
    // Parts have their own vertices: 4 + 3 + 4.
    assert_eq!(mesh.positions().len(), 11);
    Mesh::new(mesh.clone().into_data()).unwrap();
    assert_eq!(mesh.triangle_positions(2), [Vec3::ZERO, Vec3::X, Vec3::ONE.with_z(0.0)]);
}

#[test]
fn mtl_values_and_map_kd_load_relative_to_the_mtl() {
    let dir = tempfile::tempdir().unwrap();
    // A 2×1 texture: sRGB (255, 0, 0) opaque and (0, 0, 255) at alpha 128.
    let image = image::RgbaImage::from_raw(2, 1, vec![255, 0, 0, 255, 0, 0, 255, 128]).unwrap();
    std::fs::create_dir_all(dir.path().join("lib/tex")).unwrap();
    gimbal::golden::write_png(&dir.path().join("lib/tex/two.png"), &image).unwrap();
    write(
        dir.path(),
        "lib/paint.mtl",
        "newmtl red\nKd 0.5 0.25 0.125\nKa 0.1 0.2 0.3\nKs 1 1 1\nNs 64\nd 0.5\nmap_Kd tex/two.png\n\nnewmtl plain # a comment\nKd 0 1 0 # green\n",
    );
    let obj =
        format!("mtllib lib/paint.mtl\n{TRIANGLE}v 1 1 0\nusemtl red\nf 1 2 3\nusemtl plain\nf 2 4 3\n");
    let path = write(dir.path(), "painted.obj", obj);
    let (mesh, report) = Mesh::load_obj_with(&path, &LoadOptions::default()).unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    assert_eq!(mesh.materials().len(), 2);
    let red = &mesh.materials()[mesh.parts()[0].material.unwrap()];
    assert_eq!(red.name, "red");
    assert_eq!(
        (red.diffuse, red.ambient, red.specular, red.shininess, red.opacity),
        (Vec3::new(0.5, 0.25, 0.125), Vec3::new(0.1, 0.2, 0.3), Vec3::ONE, 64.0, 0.5)
    );
    let texture = red.diffuse_texture.as_ref().unwrap();
    assert_eq!((texture.width, texture.height), (2, 1));
    assert_eq!(texture.texels[0], glam::Vec4::new(1.0, 0.0, 0.0, 1.0));
    assert_eq!(texture.texels[1], glam::Vec4::new(0.0, 0.0, 1.0, 128.0 / 255.0));
    let plain = &mesh.materials()[mesh.parts()[1].material.unwrap()];
    assert_eq!((plain.diffuse, plain.shininess, plain.diffuse_texture.is_none()), (Vec3::Y, 32.0, true));
}

#[test]
fn missing_side_files_are_warnings_naming_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "broken_tex.mtl", "newmtl t\nKd 1 1 1\nmap_Kd gone.png\n");
    let obj = format!("mtllib gone.mtl\nmtllib broken_tex.mtl\n{TRIANGLE}usemtl t\nusemtl nobody\nf 1 2 3\n");
    let path = write(dir.path(), "m.obj", obj);
    let (mesh, report) = Mesh::load_obj_with(&path, &LoadOptions::default()).unwrap();
    assert_eq!(report.warnings.len(), 3, "{:?}", report.warnings);
    assert!(report.warnings[0].starts_with(&format!("{}:1: material library ", path.display())));
    assert!(report.warnings[0].contains("gone.mtl"));
    assert!(report.warnings[1].contains("broken_tex.mtl: material `t` is drawn without its map_Kd"));
    assert!(report.warnings[2].starts_with(&format!("{}:7: usemtl `nobody`", path.display())));
    assert_eq!(mesh.parts()[0].material, None, "the unknown material leaves the default");
}

#[test]
fn malformed_mtl_lines_are_errors_naming_the_mtl() {
    let cases = [
        ("Kd 1 0.5", 2, LineProblem::WrongCount { keyword: "Kd".into(), expected: "3", found: 2 }),
        ("Ks nan 0 0", 2, LineProblem::NotFinite { keyword: "Ks".into(), text: "nan".into() }),
        ("Ns -1", 2, LineProblem::OutOfRange { keyword: "Ns".into(), value: -1.0, allowed: "at least 0" }),
        ("d 2", 2, LineProblem::OutOfRange { keyword: "d".into(), value: 2.0, allowed: "0..=1" }),
        ("map_Kd", 2, LineProblem::MissingName { keyword: "map_Kd".into() }),
    ];
    for (statement, line, expected) in cases {
        let dir = tempfile::tempdir().unwrap();
        let mtl = write(dir.path(), "bad.mtl", format!("newmtl m\n{statement}\n"));
        let obj = write(dir.path(), "m.obj", format!("mtllib bad.mtl\n{TRIANGLE}f 1 2 3\n"));
        let error = Mesh::load_obj(&obj).unwrap_err();
        assert!(error.to_string().starts_with(&format!("{}:{line}: ", mtl.display())), "{error}");
        assert!(matches!(&error, MeshError::Line { problem, .. } if *problem == expected), "{error}");
    }
}

#[test]
fn only_some_vertices_with_colors_still_load() {
    // tobj alone fails on this (FaceColorOutOfBounds); colors are not used anyway.
    let (mesh, _) = load_text("v 0 0 0\nv 1 0 0 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_eq!(mesh.positions(), [Vec3::ZERO, Vec3::X, Vec3::Y]);
}

#[test]
fn usemtl_within_an_object_splits_it_into_parts() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "two.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 0 1\n");
    // Tabs and indentation around names, as some exporters write them.
    let obj =
        format!("mtllib\ttwo.mtl\n{TRIANGLE}o\tthing \n  usemtl a\nf 1 2 3\nusemtl\tb\nf 1 2 3\nf 3 2 1\n");
    let (mesh, report) =
        Mesh::load_obj_with(&write(dir.path(), "m.obj", obj), &LoadOptions::default()).unwrap();
    assert!(report.warnings.is_empty());
    let parts: Vec<(&str, u32, Option<usize>)> =
        mesh.parts().iter().map(|p| (p.name.as_str(), p.triangle_count, p.material)).collect();
    assert_eq!(parts, [("thing", 1, Some(0)), ("thing", 2, Some(1))]);
}

#[test]
fn one_mtllib_line_can_name_several_libraries() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "a.mtl", "newmtl a\nKd 1 0 0\n");
    write(dir.path(), "b.mtl", "newmtl b\nKd 0 0 1\n");
    let obj = format!("mtllib a.mtl b.mtl\n{TRIANGLE}usemtl b\nf 1 2 3\nusemtl a\nf 1 2 3\n");
    let (mesh, report) =
        Mesh::load_obj_with(&write(dir.path(), "m.obj", obj), &LoadOptions::default()).unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
    let diffuse: Vec<Vec3> =
        mesh.parts().iter().map(|p| mesh.materials()[p.material.unwrap()].diffuse).collect();
    assert_eq!(diffuse, [Vec3::Z, Vec3::X]);
}

#[test]
fn degenerate_triangles_are_kept_and_counted() {
    let (mesh, report) = load_text(&format!("{TRIANGLE}v 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 2\n")).unwrap();
    assert_eq!((mesh.triangle_count(), report.degenerate_triangles), (3, 2));
    Mesh::new(mesh.clone().into_data()).unwrap();
}

#[test]
fn flat_normals_of_a_cube_are_its_face_axes() {
    let dir = tempfile::tempdir().unwrap();
    // Eight shared corners, quads counter-clockwise from outside, no normals in the file.
    let text = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
                f 5 6 7 8\nf 2 1 4 3\nf 6 2 3 7\nf 1 5 8 4\nf 8 7 3 4\nf 1 2 6 5\n";
    let path = write(dir.path(), "cube8.obj", text);
    let options = LoadOptions { normals: NormalMode::Flat };
    let (flat, _) = Mesh::load_obj_with(&path, &options).unwrap();
    assert_eq!(flat.positions().len(), 36);
    let expected = [Vec3::Z, Vec3::NEG_Z, Vec3::X, Vec3::NEG_X, Vec3::Y, Vec3::NEG_Y];
    for (t, chunk) in flat.normals().chunks_exact(3).enumerate() {
        assert_eq!(chunk, [expected[t / 2]; 3], "triangle {t}");
    }
    // Smooth normals at a corner shared by three faces point out of the cube's corners.
    let (smooth, _) = Mesh::load_obj_with(&path, &LoadOptions { normals: NormalMode::Smooth }).unwrap();
    for (p, n) in smooth.positions().iter().zip(smooth.normals()) {
        assert!(n.dot(*p) > 0.0 && (n.length() - 1.0).abs() < 1e-6);
        assert!(n.signum() == p.signum(), "{n} points into the corner's octant");
    }
}

#[test]
fn smooth_normals_of_a_sphere_approximate_its_positions() {
    let dir = tempfile::tempdir().unwrap();
    let sphere = primitives::uv_sphere(32, 16).unwrap();
    let mut text = String::new();
    for p in sphere.positions() {
        text += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    for t in sphere.indices().chunks_exact(3) {
        text += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    let path = write(dir.path(), "bare_sphere.obj", text);
    let (mesh, _) = Mesh::load_obj_with(&path, &LoadOptions::default()).unwrap();
    // Independent oracle in f64: sum the face crosses at each distinct position.
    let mut sums: std::collections::HashMap<[u32; 3], glam::DVec3> = Default::default();
    let key = |p: Vec3| p.to_array().map(|c| (c + 0.0).to_bits());
    for t in 0..mesh.triangle_count() {
        let [a, b, c] = mesh.triangle_positions(t).map(|p| p.as_dvec3());
        let cross = (b - a).cross(c - a);
        for k in 0..3 {
            *sums.entry(key(mesh.positions()[mesh.indices()[3 * t + k] as usize])).or_default() += cross;
        }
    }
    let mut first_normal_at: std::collections::HashMap<[u32; 3], Vec3> = Default::default();
    for (p, n) in mesh.positions().iter().zip(mesh.normals()) {
        // The meridian seam and the poles are welded: equal positions, equal normals.
        assert_eq!(*first_normal_at.entry(key(*p)).or_insert(*n), *n);
        let expected = sums[&key(*p)].normalize().as_vec3();
        assert!((*n - expected).length() < 1e-5, "{p}: {n} vs {expected}");
    }
    // Area weighting leans toward the larger (equatorward) band beside a vertex, most near
    // the poles; within a quarter of the ring step (π/16) of radial, measured 0.034 rad.
    let worst = mesh
        .positions()
        .iter()
        .zip(mesh.normals())
        .map(|(p, n)| n.angle_between(p.normalize()))
        .fold(0.0, f32::max);
    assert!(worst < std::f32::consts::PI / 16.0 / 4.0, "{worst}");
}

#[test]
fn zero_file_normals_fall_back_to_smooth_with_a_warning() {
    let (mesh, report) =
        load_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 1 0\nf 1//1 2//2 3//2\n").unwrap();
    assert_eq!(mesh.normals()[0], Vec3::Z);
    assert_eq!(mesh.normals()[1], Vec3::Y);
    assert!(report.warnings[0].contains("1 `vn` normals have zero length"));
}

/// Tokens that stress a parser: boundaries, signs, specials, separators.
const NASTY: [&str; 16] = [
    "0",
    "-1",
    "-99",
    "4294967296",
    "nan",
    "inf",
    "1e39",
    "/",
    "//",
    "\\",
    "\r",
    "\n",
    "f",
    "v",
    "#",
    "\u{0}",
];

fn check_never_panics(bytes: &[u8]) {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "fuzz.obj", bytes);
    if let Ok((mesh, _)) = Mesh::load_obj_with(&path, &LoadOptions::default()) {
        Mesh::new(mesh.clone().into_data()).unwrap();
        assert!(mesh.triangle_count() > 0);
    }
}

/// MTL statements, valid and not, for building random libraries.
const MTL_WORDS: [&str; 24] = [
    "newmtl", "Kd", "Ka", "Ks", "Ke", "Ns", "Ni", "d", "illum", "map_Kd", "map_Bump", "bump", "map_d", "Tr",
    "1", "0.5", "-1", "nan", "300", "m", "tex.png", "-o", "#", "\\",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_mtl_libraries_never_panic(
        lines in proptest::collection::vec(proptest::collection::vec(0..MTL_WORDS.len(), 0..5), 0..8),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let mtl: String = lines
            .iter()
            .map(|words| words.iter().map(|&w| MTL_WORDS[w]).collect::<Vec<_>>().join(" ") + "\n")
            .collect();
        write(dir.path(), "fuzz.mtl", &mtl);
        let path = write(dir.path(), "m.obj", format!("mtllib fuzz.mtl\n{TRIANGLE}usemtl m\nf 1 2 3\n"));
        match Mesh::load_obj_with(&path, &LoadOptions::default()) {
            Ok((mesh, _)) => {
                Mesh::new(mesh.into_data()).unwrap();
            }
            Err(error) => prop_assert!(matches!(error, MeshError::Line { .. }), "{error}"),
        }
    }

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check_never_panics(&bytes);
    }

    #[test]
    fn mutated_valid_obj_never_panics(
        edits in proptest::collection::vec((any::<proptest::sample::Index>(), 0..NASTY.len(), 0..3u8), 1..6),
        mode in 0..3u8,
    ) {
        let base = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/meshes/textured_cube.obj")).unwrap();
        let mut tokens: Vec<String> = base.split(' ').map(str::to_string).collect();
        for (at, nasty, kind) in edits {
            let i = at.index(tokens.len());
            match kind {
                0 => tokens[i] = NASTY[nasty].to_string(),
                1 => tokens.insert(i, NASTY[nasty].to_string()),
                _ => { tokens.remove(i); }
            }
        }
        check_never_panics(tokens.join(" ").as_bytes());
        let options = LoadOptions { normals: [NormalMode::FromFileOrSmooth, NormalMode::Smooth, NormalMode::Flat][mode as usize] };
        let dir = tempfile::tempdir().unwrap();
        let path = write(dir.path(), "fuzz.obj", tokens.join(" "));
        if let Ok((mesh, _)) = Mesh::load_obj_with(&path, &options) {
            Mesh::new(mesh.clone().into_data()).unwrap();
        }
    }
}
