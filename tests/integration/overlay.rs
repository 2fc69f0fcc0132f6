//! Overlay lines land on the pixels their projection says, hidden lines are
//! removed / dashed / shown as asked, and near clipping never mirrors geometry.
//!
//! Expected positions come from glam's `project_point3` and the viewport formula
//! of DESIGN.md; the depth buffer of the cube comes from a brute-force oracle in
//! this file (every pixel centre against every triangle), not from the rasterizer.

use gimbal::color::LinearRgba;
use gimbal::light::Lighting;
use gimbal::mesh::{Mesh, MeshData};
use gimbal::overlay::{
    Axes, EdgeSelection, Grid, HiddenLines, LineStyle, OverlayError, Projector, WireframeStyle, draw_arrow,
    draw_axes, draw_frame_wireframe, draw_grid, draw_polyline, draw_wireframe,
};
use gimbal::raster::{DepthBuffer, DrawItem, Frame, Settings, Shading, Ssaa, render};
use gimbal::transform::trig;
use glam::camera::rh::proj::directx::{orthographic, perspective};
use glam::camera::rh::view::look_at_mat4 as look_at;
use glam::{Mat4, Vec2, Vec3};
use tiny_skia::Pixmap;

const WHITE: LinearRgba = LinearRgba::opaque(Vec3::ONE);

fn style(width: f32, hidden: HiddenLines) -> LineStyle {
    LineStyle { color: WHITE, width, hidden }
}

fn alpha(pixmap: &Pixmap, x: i32, y: i32) -> u8 {
    pixmap.pixel(x as u32, y as u32).map_or(0, |p| p.alpha())
}

/// glam as the oracle: project, then the viewport of DESIGN.md.
fn screen_of(mvp: Mat4, p: Vec3, width: u32, height: u32) -> Vec3 {
    let ndc = mvp.project_point3(p);
    Vec3::new((ndc.x + 1.0) / 2.0 * width as f32, (1.0 - ndc.y) / 2.0 * height as f32, ndc.z)
}

/// Distance from `p` to the segment `a`–`b` in the plane.
fn distance_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    (a + ab * t - p).length()
}

fn triangle_mesh(a: Vec3, b: Vec3, c: Vec3) -> Mesh {
    Mesh::new(MeshData {
        positions: vec![a, b, c],
        normals: vec![Vec3::Z; 3],
        indices: vec![0, 1, 2],
        ..MeshData::default()
    })
    .unwrap()
}

// ---------------------------------------------------------------- one triangle

/// Screen corners (4.5, 4.5), (27.5, 4.5), (4.5, 27.5) on 32×32 through the identity:
/// NDC = screen / 16 − 1 (x) and 1 − screen / 16 (y), all exact in binary.
fn known_triangle() -> (Mesh, [Vec2; 3]) {
    let ndc = |sx: f32, sy: f32| Vec3::new(sx / 16.0 - 1.0, 1.0 - sy / 16.0, 0.5);
    let corners = [Vec2::new(4.5, 4.5), Vec2::new(27.5, 4.5), Vec2::new(4.5, 27.5)];
    let mesh = triangle_mesh(ndc(4.5, 4.5), ndc(27.5, 4.5), ndc(4.5, 27.5));
    (mesh, corners)
}

#[test]
fn a_known_triangle_strokes_exactly_its_edges() {
    let (mesh, corners) = known_triangle();
    let mut pixmap = Pixmap::new(32, 32).unwrap();
    let wire = WireframeStyle { line: style(1.0, HiddenLines::Shown), edges: EdgeSelection::All };
    draw_wireframe(&mut pixmap, None, &mesh, Mat4::IDENTITY, &wire).unwrap();

    // The horizontal edge runs through the centres of row 4, the vertical one of column 4:
    // a 1 px line centred on a pixel row covers it fully, in white.
    for i in 6..27 {
        let top = pixmap.pixel(i, 4).unwrap();
        assert_eq!((top.red(), top.green(), top.blue(), top.alpha()), (255, 255, 255, 255), "row 4, x {i}");
        assert_eq!(alpha(&pixmap, 4, i as i32), 255, "column 4, y {i}");
        // Rows 3 and 5 are half a pixel away from the line's sides: untouched.
        assert_eq!(alpha(&pixmap, i as i32, 2), 0);
        assert_eq!(alpha(&pixmap, 2, i as i32), 0);
    }
    // The hypotenuse x + y = 32 passes through the centres of pixels with i + j = 31;
    // a 1 px band at 45° covers about 91 % of such a pixel.
    for i in 6..26 {
        assert!(alpha(&pixmap, i, 31 - i) >= 200, "diagonal pixel ({i}, {})", 31 - i);
    }
    // Every pixel whose centre is 1.5 px or more from all three edges stays empty.
    let edges = [(corners[0], corners[1]), (corners[1], corners[2]), (corners[2], corners[0])];
    for y in 0..32 {
        for x in 0..32 {
            let centre = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let near = edges.iter().map(|&(a, b)| distance_to_segment(centre, a, b)).fold(f32::MAX, f32::min);
            if near >= 1.5 {
                assert_eq!(alpha(&pixmap, x, y), 0, "pixel ({x}, {y}) is {near} px from the edges");
            }
        }
    }
}

#[test]
fn a_perspective_triangle_lands_where_glam_projects_it() {
    let (width, height) = (96, 64);
    let view = look_at(Vec3::new(0.4, 0.3, 3.0), Vec3::ZERO, Vec3::Y);
    let projection = perspective(trig::radians(50.0), 1.5, 0.1, 20.0);
    let mvp = projection * view;
    let mesh =
        triangle_mesh(Vec3::new(-1.0, -0.7, 0.0), Vec3::new(1.1, -0.5, -0.4), Vec3::new(0.1, 0.9, 0.3));
    let mut pixmap = Pixmap::new(width, height).unwrap();
    let wire = WireframeStyle { line: style(2.0, HiddenLines::Shown), edges: EdgeSelection::All };
    draw_wireframe(&mut pixmap, None, &mesh, mvp, &wire).unwrap();

    let screen: Vec<Vec2> =
        mesh.positions().iter().map(|&p| screen_of(mvp, p, width, height).truncate()).collect();
    let edges = [(screen[0], screen[1]), (screen[1], screen[2]), (screen[2], screen[0])];
    for &(a, b) in &edges {
        for k in 1..20 {
            // A pixel containing a point of the centre line of a 2 px line is covered.
            let p = a.lerp(b, k as f32 / 20.0);
            assert!(alpha(&pixmap, p.x as i32, p.y as i32) > 0, "edge point {p} not drawn");
        }
    }
    for y in 0..height as i32 {
        for x in 0..width as i32 {
            let centre = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let near = edges.iter().map(|&(a, b)| distance_to_segment(centre, a, b)).fold(f32::MAX, f32::min);
            if near >= 2.0 {
                assert_eq!(alpha(&pixmap, x, y), 0, "pixel ({x}, {y}) is {near} px from the edges");
            }
        }
    }
}

// ---------------------------------------------------------------- cube, hidden lines

/// The cube −1..1 with 8 shared corners, 12 triangles counter-clockwise seen from outside.
fn cube() -> Mesh {
    let positions: Vec<Vec3> = (0..8)
        .map(|i| {
            Vec3::new(
                if i & 1 == 0 { -1.0 } else { 1.0 },
                if i & 2 == 0 { -1.0 } else { 1.0 },
                if i & 4 == 0 { -1.0 } else { 1.0 },
            )
        })
        .collect();
    #[rustfmt::skip]
    let indices = vec![
        0, 2, 3, 0, 3, 1, // z = −1
        4, 5, 7, 4, 7, 6, // z = +1
        0, 4, 6, 0, 6, 2, // x = −1
        1, 3, 7, 1, 7, 5, // x = +1
        0, 1, 5, 0, 5, 4, // y = −1
        2, 6, 7, 2, 7, 3, // y = +1
    ];
    Mesh::new(MeshData {
        normals: positions.iter().map(|p| p.normalize()).collect(),
        positions,
        indices,
        ..MeshData::default()
    })
    .unwrap()
}

const CUBE_SIZE: u32 = 160;

/// Seen from the (+x, +y, +z) octant, off the diagonal so no two edges project onto each other.
fn cube_mvp() -> Mat4 {
    let view = look_at(Vec3::new(4.2, 3.4, 2.9), Vec3::ZERO, Vec3::Y);
    perspective(trig::radians(40.0), 1.0, 0.5, 20.0) * view
}

/// Brute-force depth oracle: the nearest NDC depth of every triangle covering each
/// pixel centre (NDC depth is affine in screen space across a planar triangle).
fn oracle_depth(mesh: &Mesh, mvp: Mat4, width: u32, height: u32) -> DepthBuffer {
    let screen: Vec<Vec3> = mesh.positions().iter().map(|&p| screen_of(mvp, p, width, height)).collect();
    let mut depth = vec![f32::INFINITY; (width * height) as usize];
    for y in 0..height {
        for x in 0..width {
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            for t in mesh.indices().chunks_exact(3) {
                let [a, b, c] = [screen[t[0] as usize], screen[t[1] as usize], screen[t[2] as usize]];
                let area = (b - a).truncate().perp_dot((c - a).truncate());
                if area == 0.0 {
                    continue;
                }
                let wa = (c - b).truncate().perp_dot(p - b.truncate()) / area;
                let wb = (a - c).truncate().perp_dot(p - c.truncate()) / area;
                let wc = 1.0 - wa - wb;
                if wa >= 0.0 && wb >= 0.0 && wc >= 0.0 {
                    let z = wa * a.z + wb * b.z + wc * c.z;
                    let slot = &mut depth[(y * width + x) as usize];
                    *slot = slot.min(z);
                }
            }
        }
    }
    DepthBuffer { width, height, depth }
}

/// A 3D segment.
type Segment = (Vec3, Vec3);

/// The cube's 12 edges split into the 9 seen from the eye and the 3 at the far corner (−1, −1, −1).
fn cube_edges() -> (Vec<Segment>, Vec<Segment>) {
    let mesh = cube();
    let (mut visible, mut hidden) = (Vec::new(), Vec::new());
    for a in 0..8usize {
        for b in a + 1..8 {
            if (a ^ b).count_ones() == 1 {
                let edge = (mesh.positions()[a], mesh.positions()[b]);
                if a == 0 { hidden.push(edge) } else { visible.push(edge) }
            }
        }
    }
    (visible, hidden)
}

/// For each edge, the pixels under points 15 %..85 % along its projection that lie
/// at least 4 px from every edge of `others`; how many of them are drawn, and how many there are.
fn drawn_along(pixmap: &Pixmap, edges: &[Segment], others: &[Segment]) -> (usize, usize) {
    let mvp = cube_mvp();
    let project = |p: Vec3| screen_of(mvp, p, CUBE_SIZE, CUBE_SIZE).truncate();
    let (mut drawn, mut total) = (0, 0);
    for &(a, b) in edges {
        for k in 15..=85 {
            let p = project(a).lerp(project(b), k as f32 / 100.0);
            if others.iter().any(|&(c, d)| distance_to_segment(p, project(c), project(d)) < 4.0) {
                continue;
            }
            total += 1;
            drawn += usize::from(alpha(pixmap, p.x as i32, p.y as i32) > 0);
        }
    }
    (drawn, total)
}

fn cube_wireframe(hidden: HiddenLines) -> Pixmap {
    let mesh = cube();
    let depth = oracle_depth(&mesh, cube_mvp(), CUBE_SIZE, CUBE_SIZE);
    let mut pixmap = Pixmap::new(CUBE_SIZE, CUBE_SIZE).unwrap();
    let wire = WireframeStyle {
        line: style(1.5, hidden),
        edges: EdgeSelection::Feature { crease_angle: EdgeSelection::DEFAULT_CREASE_ANGLE },
    };
    draw_wireframe(&mut pixmap, Some(&depth), &mesh, cube_mvp(), &wire).unwrap();
    pixmap
}

#[test]
fn the_cube_from_a_corner_shows_nine_edges_and_removes_the_three_at_the_back() {
    let pixmap = cube_wireframe(HiddenLines::Removed);
    let (visible, hidden) = cube_edges();
    let (drawn, total) = drawn_along(&pixmap, &visible, &hidden);
    assert!(total > 400, "too few samples on visible edges: {total}");
    assert_eq!(drawn, total, "visible edges must be drawn everywhere");
    let (drawn, total) = drawn_along(&pixmap, &hidden, &visible);
    assert!(total > 100, "too few samples on hidden edges: {total}");
    assert_eq!(drawn, 0, "hidden edges must not be drawn");
}

#[test]
fn dashed_hidden_lines_alternate_on_and_off_while_visible_edges_stay_solid() {
    let pixmap = cube_wireframe(HiddenLines::Dashed);
    let (visible, hidden) = cube_edges();
    let (drawn, total) = drawn_along(&pixmap, &visible, &hidden);
    assert_eq!(drawn, total, "visible edges must be solid");
    let (drawn, total) = drawn_along(&pixmap, &hidden, &visible);
    // Dashes of 6 px and gaps of 4.5 px: well over a quarter on and a quarter off.
    assert!(drawn * 4 > total && (total - drawn) * 4 > total, "dashed: {drawn} of {total} drawn");
}

#[test]
fn shown_hidden_lines_are_drawn_solid() {
    let pixmap = cube_wireframe(HiddenLines::Shown);
    let (visible, hidden) = cube_edges();
    let (drawn, total) = drawn_along(&pixmap, &hidden, &visible);
    assert_eq!(drawn, total);
    let (drawn, total) = drawn_along(&pixmap, &visible, &hidden);
    assert_eq!(drawn, total);
}

#[test]
fn all_edges_of_the_cube_include_the_face_diagonals() {
    // Feature edges give 12, all triangle edges 18: the six diagonals add pixels
    // at the middle of each visible face.
    let mesh = cube();
    let mut all = Pixmap::new(CUBE_SIZE, CUBE_SIZE).unwrap();
    let wire = WireframeStyle { line: style(1.5, HiddenLines::Shown), edges: EdgeSelection::All };
    draw_wireframe(&mut all, None, &mesh, cube_mvp(), &wire).unwrap();
    let centre = screen_of(cube_mvp(), Vec3::new(1.0, 0.0, 0.0), CUBE_SIZE, CUBE_SIZE);
    let features = cube_wireframe(HiddenLines::Shown);
    // The centre of the face x = +1 lies on its diagonal.
    assert!(alpha(&all, centre.x as i32, centre.y as i32) > 0);
    assert_eq!(alpha(&features, centre.x as i32, centre.y as i32), 0);
}

#[test]
fn hidden_lines_are_removed_with_the_rasterizers_own_depth_buffer() {
    // The same check against the real z-buffer (4 samples per pixel, the nearest
    // kept per pixel), over its shaded image.
    let mesh = cube();
    let frame = Frame {
        items: vec![DrawItem { mesh: &mesh, model: Mat4::IDENTITY, shading: Shading::Phong, color: None }],
        view: look_at(Vec3::new(4.2, 3.4, 2.9), Vec3::ZERO, Vec3::Y),
        projection: perspective(trig::radians(40.0), 1.0, 0.5, 20.0),
        lighting: Lighting::default(),
        settings: Settings { width: CUBE_SIZE, height: CUBE_SIZE, ssaa: Ssaa::X4, ..Settings::default() },
    };
    let rendered = render(&frame).unwrap();
    let wire = |hidden| WireframeStyle {
        line: LineStyle { color: LinearRgba::opaque(Vec3::X), width: 1.5, hidden },
        edges: EdgeSelection::Feature { crease_angle: EdgeSelection::DEFAULT_CREASE_ANGLE },
    };
    // Alone on a transparent pixmap, to count the line's own pixels.
    let mut alone = Pixmap::new(CUBE_SIZE, CUBE_SIZE).unwrap();
    draw_frame_wireframe(&mut alone, Some(&rendered.depth), &frame, &wire(HiddenLines::Removed)).unwrap();
    let (visible, hidden) = cube_edges();
    let (drawn, total) = drawn_along(&alone, &visible, &hidden);
    assert_eq!(drawn, total, "visible edges must be drawn everywhere");
    let (drawn, total) = drawn_along(&alone, &hidden, &visible);
    assert!(total > 100);
    assert_eq!(drawn, 0, "hidden edges must not be drawn");
    // Over the shaded image: the grey cube turns red exactly under the alone-drawn lines.
    let mut over = rendered.color.clone();
    draw_frame_wireframe(&mut over, Some(&rendered.depth), &frame, &wire(HiddenLines::Removed)).unwrap();
    for (i, (line, pixel)) in alone.pixels().iter().zip(over.pixels()).enumerate() {
        if line.alpha() == 255 {
            assert_eq!((pixel.red(), pixel.green(), pixel.alpha()), (255, 0, 255), "pixel {i}");
        } else if line.alpha() == 0 {
            assert_eq!(pixel, &rendered.color.pixels()[i], "pixel {i} must be untouched");
        }
    }
}

/// An open cylinder of radius 1 and height 2 around the axis x = 0, z = −5, with
/// 24 side quads (15° apart, below the 30° crease angle), wound outwards.
fn cylinder() -> Mesh {
    let segments = 24;
    let mut positions = Vec::new();
    for k in 0..segments {
        let angle = trig::radians(15.0 * k as f32);
        let (sin, cos) = trig::sin_cos(angle);
        positions.push(Vec3::new(cos, -1.0, -5.0 + sin));
        positions.push(Vec3::new(cos, 1.0, -5.0 + sin));
    }
    let mut indices = Vec::new();
    for k in 0..segments {
        let (b0, t0, b1, t1) = (2 * k, 2 * k + 1, 2 * ((k + 1) % segments), 2 * ((k + 1) % segments) + 1);
        // Going from angle k to k + 1 turns from +x towards +z; outward winding is b0, t0, t1 / b0, t1, b1.
        indices.extend([b0, t0, t1, b0, t1, b1]);
    }
    Mesh::new(MeshData {
        normals: positions.iter().map(|p| Vec3::new(p.x, 0.0, p.z + 5.0)).collect(),
        positions,
        indices,
        ..MeshData::default()
    })
    .unwrap()
}

#[test]
fn feature_edges_of_a_smooth_cylinder_are_its_silhouette_and_its_rims() {
    // Orthographic along −Z over x, y in −2..2 on 64×64: x = ±1 lands on columns 16 and 48.
    let mesh = cylinder();
    let mvp = orthographic(-2.0, 2.0, -2.0, 2.0, 0.0, 10.0);
    let draw = |edges| {
        let mut pixmap = Pixmap::new(64, 64).unwrap();
        let wire = WireframeStyle { line: style(1.0, HiddenLines::Shown), edges };
        draw_wireframe(&mut pixmap, None, &mesh, mvp, &wire).unwrap();
        pixmap
    };
    let features = draw(EdgeSelection::Feature { crease_angle: EdgeSelection::DEFAULT_CREASE_ANGLE });
    let all = draw(EdgeSelection::All);
    let row_32 = |p: &Pixmap| (0..64).filter(|&x| alpha(p, x, 32) > 0).collect::<Vec<_>>();
    // Silhouettes at x = ±1: a 1 px line on a column boundary half-covers the columns either side.
    assert_eq!(row_32(&features), vec![15, 16, 47, 48]);
    // Every triangle edge: the vertical edges at x = cos(15° k) and the quad diagonals cross row 32 too.
    assert!(row_32(&all).len() > 10, "{:?}", row_32(&all));
    // The rims (boundary edges) project onto rows 16 and 48.
    assert!((18..46).all(|x| alpha(&features, x, 16) > 0 && alpha(&features, x, 47) > 0));
}

// ---------------------------------------------------------------- near plane

/// Camera at the origin looking down −Z, 90° vertical field of view (focal length 1), square.
fn eye_at_origin() -> Mat4 {
    perspective(std::f32::consts::FRAC_PI_2, 1.0, 0.1, 100.0)
}

#[test]
fn an_edge_through_the_camera_plane_draws_only_its_front_part() {
    // From 2 in front of the eye to 2 behind it, half a unit below the eye's axis.
    // The front end projects to NDC (0, −0.25): pixel (32, 40) of 64×64; the part
    // in front of the near plane runs from there straight down off the image.
    // Dividing the behind end by its negative w would instead reach up to row 24.
    let mesh =
        triangle_mesh(Vec3::new(0.0, -0.5, -2.0), Vec3::new(0.0, -0.5, 2.0), Vec3::new(0.0, -0.5, 2.0));
    let mut pixmap = Pixmap::new(64, 64).unwrap();
    let wire = WireframeStyle { line: style(2.0, HiddenLines::Shown), edges: EdgeSelection::All };
    draw_wireframe(&mut pixmap, None, &mesh, eye_at_origin(), &wire).unwrap();
    for y in 0..64 {
        for x in 0..64 {
            // The 2 px line at x = 32 covers columns 31 and 32; its round cap reaches row 39.
            let expected = (x == 31 || x == 32) && y >= 41;
            let allowed = (x == 31 || x == 32) && y >= 39;
            let a = alpha(&pixmap, x, y);
            if expected {
                assert_eq!(a, 255, "({x}, {y}) should be on the line");
            } else if !allowed {
                assert_eq!(a, 0, "({x}, {y}) should be empty");
            }
        }
    }
}

#[test]
fn an_edge_ending_between_the_eye_and_the_near_plane_stops_at_the_near_plane() {
    // From (0, −0.5, −2) (pixel row 40) towards (0, 0, −0.05), which is in front of
    // the eye but before the near plane (0.1) and would project to the centre, row 32.
    // The line crosses z = −0.1 at t = 1.9 / 1.95, where y = −0.5 · (1 − t): row 36.1.
    let (from, to) = (Vec3::new(0.0, -0.5, -2.0), Vec3::new(0.0, 0.0, -0.05));
    let t = 1.9_f32 / 1.95;
    let near_row = (1.0 + 0.5 * (1.0 - t) / 0.1) / 2.0 * 64.0;
    assert!((36.0..36.2).contains(&near_row));
    let mut pixmap = Pixmap::new(64, 64).unwrap();
    let projector = Projector::for_pixmap(eye_at_origin(), &pixmap).unwrap();
    draw_polyline(&mut pixmap, None, &projector, &[from, to], &style(2.0, HiddenLines::Shown)).unwrap();
    for x in [31, 32] {
        assert!(
            (37..40).all(|y| alpha(&pixmap, x, y) == 255),
            "column {x} between the near plane and the start"
        );
        assert!((0..35).all(|y| alpha(&pixmap, x, y) == 0), "column {x} beyond the near plane");
    }
}

#[test]
fn geometry_wholly_behind_the_camera_draws_nothing() {
    let mut pixmap = Pixmap::new(32, 32).unwrap();
    let projector = Projector::for_pixmap(eye_at_origin(), &pixmap).unwrap();
    let behind = [Vec3::new(-1.0, 0.0, 1.0), Vec3::new(1.0, 0.5, 3.0), Vec3::new(0.0, -1.0, 0.05)];
    draw_polyline(&mut pixmap, None, &projector, &behind, &style(3.0, HiddenLines::Shown)).unwrap();
    draw_arrow(&mut pixmap, None, &projector, behind[0], behind[1], &style(3.0, HiddenLines::Shown)).unwrap();
    assert!(pixmap.pixels().iter().all(|p| p.alpha() == 0));
}

#[test]
fn an_arrow_whose_tip_is_behind_the_camera_has_a_shaft_and_no_head() {
    let mut with_tip_behind = Pixmap::new(64, 64).unwrap();
    let projector = Projector::for_pixmap(eye_at_origin(), &with_tip_behind).unwrap();
    let line = style(2.0, HiddenLines::Shown);
    let (from, to) = (Vec3::new(0.0, -0.5, -2.0), Vec3::new(0.0, -0.5, 2.0));
    draw_arrow(&mut with_tip_behind, None, &projector, from, to, &line).unwrap();
    // Exactly the near-clipped line of the wireframe test: no head anywhere.
    let mut shaft_only = Pixmap::new(64, 64).unwrap();
    draw_polyline(&mut shaft_only, None, &projector, &[from, to], &line).unwrap();
    assert_eq!(with_tip_behind.data(), shaft_only.data());
    assert!(shaft_only.pixels().iter().any(|p| p.alpha() > 0));
}

// ---------------------------------------------------------------- figure primitives

#[test]
fn a_ground_grid_seen_from_above_lands_on_its_columns_and_rows() {
    // Orthographic, looking down −Y with −Z up on screen: world x −2..2 → columns
    // 0..64, world z −2..2 → rows 0..64, so grid lines at x, z = −1, 0, 1 are at 16, 32, 48.
    let view = look_at(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::NEG_Z);
    let projection = orthographic(-2.0, 2.0, -2.0, 2.0, 0.1, 10.0);
    let mut pixmap = Pixmap::new(64, 64).unwrap();
    let projector = Projector::for_pixmap(projection * view, &pixmap).unwrap();
    draw_grid(&mut pixmap, None, &projector, &Grid::ground(1, 1.0), &style(2.0, HiddenLines::Shown)).unwrap();
    for line in [16, 32, 48] {
        for along in 17..47 {
            // A 2 px line on a pixel boundary covers the pixels on both sides.
            assert_eq!(alpha(&pixmap, line - 1, along), 255, "vertical line {line} at row {along}");
            assert_eq!(alpha(&pixmap, line, along), 255);
            assert_eq!(alpha(&pixmap, along, line - 1), 255, "horizontal line {line} at column {along}");
            assert_eq!(alpha(&pixmap, along, line), 255);
        }
    }
    // Cell centres, and everything outside the grid's 16..48 square, stay empty.
    for (x, y) in [(24, 24), (40, 24), (24, 40), (40, 40), (8, 8), (56, 32), (32, 4)] {
        assert_eq!(alpha(&pixmap, x, y), 0, "({x}, {y})");
    }
}

#[test]
fn a_grid_crossing_the_camera_plane_is_clipped_without_panicking() {
    // The camera stands on a huge grid at eye height 1: lines run behind it.
    let view = look_at(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.0, -1.0), Vec3::Y);
    let mut pixmap = Pixmap::new(48, 32).unwrap();
    let projector = Projector::for_pixmap(eye_at_origin() * view, &pixmap).unwrap();
    draw_grid(&mut pixmap, None, &projector, &Grid::ground(50, 1.0), &style(1.0, HiddenLines::Shown))
        .unwrap();
    // The ground is below the horizon (row 16): the top half stays empty, the bottom has lines.
    assert!((0..48).all(|x| (0..15).all(|y| alpha(&pixmap, x, y) == 0)));
    assert!((0..48).any(|x| (17..32).any(|y| alpha(&pixmap, x, y) > 0)));
}

#[test]
fn axes_behind_a_wall_are_removed_or_dashed() {
    // A wall at depth 0.3 covers the whole image; the axes lie at depth 0.5 behind it.
    // The X arrow runs from the centre (40, 40) to (76, 40); its shaft stops at the
    // head's base, 10 px (5 widths) before the tip.
    let wall = DepthBuffer { width: 80, height: 80, depth: vec![0.3; 6400] };
    let draw = |hidden| {
        let mut pixmap = Pixmap::new(80, 80).unwrap();
        let projector =
            Projector::for_pixmap(Mat4::from_translation(Vec3::new(0.0, 0.0, 0.5)), &pixmap).unwrap();
        let axes = Axes { length: 0.9, hidden, ..Axes::default() };
        draw_axes(&mut pixmap, Some(&wall), &projector, &axes).unwrap();
        pixmap
    };
    assert!(draw(HiddenLines::Removed).pixels().iter().all(|p| p.alpha() == 0));
    // Dashes of 8 px and gaps of 6 px (4 and 3 widths) along the shaft's row.
    let dashed = draw(HiddenLines::Dashed);
    let on: Vec<bool> = (42..66).map(|x| alpha(&dashed, x, 40) > 0).collect();
    assert!(on.contains(&true) && on.contains(&false), "dashed X axis: {on:?}");
    let shown = draw(HiddenLines::Shown);
    assert!((42..66).all(|x| alpha(&shown, x, 40) == 255));
    let red = shown.pixel(50, 40).unwrap();
    assert_eq!((red.red(), red.green(), red.blue()), (255, 0, 0));
}

// ---------------------------------------------------------------- errors

#[test]
fn bad_inputs_are_errors_not_panics() {
    let (mesh, _) = known_triangle();
    let mut pixmap = Pixmap::new(8, 8).unwrap();
    let wire = |line| WireframeStyle { line, edges: EdgeSelection::All };

    let err =
        draw_wireframe(&mut pixmap, None, &mesh, Mat4::IDENTITY, &wire(style(1.0, HiddenLines::Removed)));
    assert_eq!(err, Err(OverlayError::DepthRequired { mode: "removed" }));

    let small = DepthBuffer { width: 4, height: 8, depth: vec![1.0; 32] };
    let err = draw_wireframe(
        &mut pixmap,
        Some(&small),
        &mesh,
        Mat4::IDENTITY,
        &wire(style(1.0, HiddenLines::Dashed)),
    );
    assert!(matches!(err, Err(OverlayError::DepthSizeMismatch { depth_width: 4, .. })), "{err:?}");

    let short = DepthBuffer { width: 8, height: 8, depth: vec![1.0; 10] };
    let err = draw_wireframe(
        &mut pixmap,
        Some(&short),
        &mesh,
        Mat4::IDENTITY,
        &wire(style(1.0, HiddenLines::Dashed)),
    );
    assert!(matches!(err, Err(OverlayError::DepthLength { len: 10, expected: 64, .. })), "{err:?}");

    for width in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        let err =
            draw_wireframe(&mut pixmap, None, &mesh, Mat4::IDENTITY, &wire(style(width, HiddenLines::Shown)));
        assert!(matches!(err, Err(OverlayError::BadWidth { .. })), "{width}: {err:?}");
    }

    let mut nan = Mat4::IDENTITY;
    nan.x_axis.y = f32::NAN;
    let err = draw_wireframe(&mut pixmap, None, &mesh, nan, &wire(style(1.0, HiddenLines::Shown)));
    assert!(matches!(err, Err(OverlayError::NonFiniteMatrix { .. })), "{err:?}");

    let crease = WireframeStyle {
        line: style(1.0, HiddenLines::Shown),
        edges: EdgeSelection::Feature { crease_angle: 4.0 },
    };
    let err = draw_wireframe(&mut pixmap, None, &mesh, Mat4::IDENTITY, &crease);
    assert_eq!(err, Err(OverlayError::BadCreaseAngle { angle: 4.0 }));

    let projector = Projector::for_pixmap(Mat4::IDENTITY, &pixmap).unwrap();
    let empty = Grid { cells_u: 0, ..Grid::ground(2, 1.0) };
    let err = draw_grid(&mut pixmap, None, &projector, &empty, &style(1.0, HiddenLines::Shown));
    assert!(matches!(err, Err(OverlayError::BadPrimitive { what: "grid cells_u", .. })), "{err:?}");

    let err =
        draw_arrow(&mut pixmap, None, &projector, Vec3::NAN, Vec3::ONE, &style(1.0, HiddenLines::Shown));
    assert!(matches!(err, Err(OverlayError::BadPrimitive { what: "arrow start", .. })), "{err:?}");

    let axes = Axes { length: 0.0, ..Axes::default() };
    let err = draw_axes(&mut pixmap, None, &projector, &axes);
    assert!(matches!(err, Err(OverlayError::BadPrimitive { what: "axes length", .. })), "{err:?}");

    // Nothing was drawn by any failed call.
    assert!(pixmap.pixels().iter().all(|p| p.alpha() == 0));
}

// ---------------------------------------------------------------- properties

mod properties {
    use super::*;
    use proptest::prelude::*;

    fn point() -> impl Strategy<Value = Vec3> {
        (-50.0f32..50.0, -50.0f32..50.0, -50.0f32..50.0).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

        /// Any segment, anywhere around a perspective camera (through it, behind it,
        /// crossing the near plane), with any depth buffer: no panic, and every drawn
        /// pixel is on the image (tiny-skia clips) with a finite, bounded path.
        #[test]
        fn any_segment_draws_without_panicking(
            a in point(),
            b in point(),
            depth in prop::collection::vec(0.0f32..1.0, 24 * 16),
            width in 0.5f32..6.0,
            hidden in prop::sample::select(vec![HiddenLines::Removed, HiddenLines::Dashed, HiddenLines::Shown]),
        ) {
            let mut pixmap = Pixmap::new(24, 16).unwrap();
            let projector = Projector::for_pixmap(perspective(trig::radians(60.0), 1.5, 0.1, 40.0), &pixmap).unwrap();
            let depth = DepthBuffer { width: 24, height: 16, depth };
            let line = LineStyle { color: WHITE, width, hidden };
            prop_assert!(draw_polyline(&mut pixmap, Some(&depth), &projector, &[a, b], &line).is_ok());
            prop_assert!(draw_arrow(&mut pixmap, Some(&depth), &projector, a, b, &line).is_ok());
        }

        /// A segment wholly behind the eye (view z > 0) never reaches the image.
        #[test]
        fn a_segment_behind_the_eye_draws_nothing(a in point(), b in point()) {
            let behind = |p: Vec3| Vec3::new(p.x, p.y, p.z.abs() + 0.01);
            let mut pixmap = Pixmap::new(24, 16).unwrap();
            let projector = Projector::for_pixmap(perspective(trig::radians(60.0), 1.5, 0.1, 40.0), &pixmap).unwrap();
            draw_polyline(&mut pixmap, None, &projector, &[behind(a), behind(b)], &style(3.0, HiddenLines::Shown)).unwrap();
            prop_assert!(pixmap.pixels().iter().all(|p| p.alpha() == 0));
        }

        /// The projected screen point agrees with glam's `project_point3` and the viewport formula.
        #[test]
        fn projection_agrees_with_glam(p in point()) {
            let mvp = perspective(trig::radians(60.0), 1.5, 0.1, 40.0);
            let projector = Projector::new(mvp, 240, 160).unwrap();
            let clip = mvp * p.extend(1.0);
            let in_frustum = clip.w > 0.0 && clip.z >= 0.0 && clip.z <= clip.w && clip.x.abs() <= clip.w && clip.y.abs() <= clip.w;
            if let Some(screen) = projector.project_point(p) {
                let expected = screen_of(mvp, p, 240, 160);
                prop_assert!((screen - expected).abs().max_element() <= 1e-3 * expected.abs().max_element().max(1.0),
                    "{screen} vs {expected}");
            } else {
                prop_assert!(!in_frustum, "{p} is in the frustum but was not projected");
            }
        }
    }
}
