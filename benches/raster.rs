//! Rasterizer benchmarks on the reference frames: SSAA 1, no culling, camera at
//! (0, 1, 3) looking at the origin, vertical fov 45°, near 0.1, far 100 (the frames
//! of ../shared/reference/compare_perf.py at 1920×1080).
//!
//! Meshes are deterministic: the library's UV sphere (3,968 triangles) and torus
//! (16,384), and a bumpy sphere of 1,000,000 generated here.
//!
//! The groups separate what a frame costs per triangle from what it costs per pixel:
//! - `vertex_stage`: the vertex transform alone (the meshes' vertices, no triangles);
//! - `setup_bin_1920x1080`: everything before the tiles (vertex stage, clip, setup, binning);
//! - `fill_1920x1080`: four screen-sized triangles, against a plain clear of the buffers;
//! - `frame`: whole frames at 640×360, 1920×1080 and 3840×2160, so per-pixel cost
//!   shows as growth along the sizes and per-triangle cost as growth along the meshes.
//!
//! Sample sizes are small so `cargo bench --bench raster` runs in a few minutes;
//! filter with e.g. `cargo bench --bench raster -- vertex_stage`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gimbal::light::Lighting;
use gimbal::mesh::{Mesh, MeshData, primitives};
use gimbal::raster::{Background, Cull, DrawItem, Frame, Rendered, Settings, Shading, Ssaa, render_into};
use gimbal::transform::trig;
use glam::{Mat4, Vec3};

/// A closed surface over (longitude, latitude) with poles, like the reference
/// generator's bumpy sphere (the library's primitives have no radius function).
fn lat_long(segments: u32, rings: u32, radius: impl Fn(f32, f32) -> f32) -> Mesh {
    let point = |lon: f32, lat: f32| {
        let r = radius(lon, lat);
        Vec3::new(
            r * trig::sin(lat) * trig::cos(lon),
            r * trig::cos(lat),
            -r * trig::sin(lat) * trig::sin(lon),
        )
    };
    let mut positions = vec![point(0.0, 0.0)];
    for ring in 1..rings {
        let lat = std::f32::consts::PI * ring as f32 / rings as f32;
        for s in 0..segments {
            positions.push(point(2.0 * std::f32::consts::PI * s as f32 / segments as f32, lat));
        }
    }
    positions.push(point(0.0, std::f32::consts::PI));
    let south = positions.len() as u32 - 1;
    let at = |ring: u32, s: u32| 1 + (ring - 1) * segments + s % segments;
    let mut indices = Vec::new();
    for s in 0..segments {
        indices.extend([0, at(1, s), at(1, s + 1)]);
    }
    for ring in 1..rings - 1 {
        for s in 0..segments {
            indices.extend([
                at(ring, s),
                at(ring + 1, s),
                at(ring + 1, s + 1),
                at(ring, s),
                at(ring + 1, s + 1),
                at(ring, s + 1),
            ]);
        }
    }
    for s in 0..segments {
        indices.extend([at(rings - 1, s), south, at(rings - 1, s + 1)]);
    }
    // Placeholder normals (the mesh needs one per vertex), replaced by the smooth ones.
    let normals = vec![Vec3::Y; positions.len()];
    let mut mesh = Mesh::new(MeshData { positions, normals, indices, ..MeshData::default() }).unwrap();
    mesh.compute_smooth_normals();
    mesh
}

/// The three frame sizes of the `frame` group: 0.23, 2.07 and 8.29 megapixels.
const SIZES: [(u32, u32); 3] = [(640, 360), (1920, 1080), (3840, 2160)];

fn frame(mesh: &Mesh, shading: Shading) -> Frame<'_> {
    sized_frame(mesh, shading, (1920, 1080))
}

fn sized_frame(mesh: &Mesh, shading: Shading, (width, height): (u32, u32)) -> Frame<'_> {
    Frame {
        items: vec![DrawItem { mesh, model: Mat4::IDENTITY, shading, color: None }],
        view: glam::camera::rh::view::look_at_mat4(Vec3::new(0.0, 1.0, 3.0), Vec3::ZERO, Vec3::Y),
        projection: glam::camera::rh::proj::directx::perspective(
            trig::radians(45.0),
            width as f32 / height as f32,
            0.1,
            100.0,
        ),
        lighting: Lighting::default(),
        settings: Settings {
            width,
            height,
            ssaa: Ssaa::X1,
            background: Background::Transparent,
            cull: Cull::None,
        },
    }
}

fn meshes() -> Vec<(&'static str, Mesh)> {
    vec![
        ("sphere", primitives::uv_sphere(64, 32).expect("valid sphere parameters")),
        ("torus", primitives::torus(1.0, 0.35, 128, 64).expect("valid torus parameters")),
        (
            "bumpy_1m",
            lat_long(1000, 501, |lon, lat| 1.0 + 0.08 * trig::sin(12.0 * lon) * trig::sin(12.0 * lat)),
        ),
    ]
}

fn whole_frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame");
    group.sample_size(10);
    group.warm_up_time(std::time::Duration::from_millis(500));
    group.measurement_time(std::time::Duration::from_secs(2));
    let mut target = Rendered::new(1, 1).unwrap();
    for (name, mesh) in meshes() {
        for shading in [Shading::Unlit, Shading::Phong] {
            for size in SIZES {
                let frame = sized_frame(&mesh, shading, size);
                let id = BenchmarkId::new(format!("{name}/{shading:?}"), format!("{}x{}", size.0, size.1));
                group.bench_with_input(id, &frame, |b, frame| {
                    b.iter(|| render_into(black_box(frame), &mut target).unwrap())
                });
            }
        }
    }
    group.finish();
}

fn vertex_stage(c: &mut Criterion) {
    // The meshes' vertices without their triangles: setup and binning then have
    // nothing to do, so what remains is the vertex transform (and a frame's constant).
    let mut group = c.benchmark_group("vertex_stage");
    group.sample_size(10);
    for (name, mesh) in meshes() {
        let data = mesh.into_data();
        let vertices = data.positions.len();
        let points =
            Mesh::new(MeshData { positions: data.positions, normals: data.normals, ..MeshData::default() })
                .expect("positions and normals of a valid mesh");
        let frame = frame(&points, Shading::Unlit);
        group.bench_with_input(BenchmarkId::new(name, vertices), &frame, |b, frame| {
            b.iter(|| gimbal::raster::stats::setup_stats(black_box(frame)).unwrap())
        });
    }
    group.finish();
}

fn setup_and_binning(c: &mut Criterion) {
    let mut group = c.benchmark_group("setup_bin_1920x1080");
    group.sample_size(10);
    for (name, mesh) in meshes() {
        let frame = frame(&mesh, Shading::Unlit);
        group.bench_with_input(BenchmarkId::from_parameter(name), &frame, |b, frame| {
            b.iter(|| gimbal::raster::stats::setup_stats(black_box(frame)).unwrap())
        });
    }
    group.finish();
}

fn fill(c: &mut Criterion) {
    // Four screen-sized overlapping triangles (two full-screen quads at two depths),
    // against the trivial baseline of clearing the same buffers.
    let mut group = c.benchmark_group("fill_1920x1080");
    group.sample_size(20);
    let quad = |z: f32| {
        let positions = vec![
            Vec3::new(-9.0, -9.0, z),
            Vec3::new(9.0, -9.0, z),
            Vec3::new(9.0, 9.0, z),
            Vec3::new(-9.0, 9.0, z),
        ];
        Mesh::new(MeshData {
            normals: vec![Vec3::Z; 4],
            positions,
            indices: vec![0, 1, 2, 0, 2, 3],
            ..MeshData::default()
        })
        .unwrap()
    };
    let (back, front) = (quad(-2.0), quad(-1.0));
    let mut target = Rendered::new(1920, 1080).unwrap();
    for shading in [Shading::Unlit, Shading::Phong] {
        let mut f = frame(&back, shading);
        f.items.push(DrawItem { mesh: &front, model: Mat4::IDENTITY, shading, color: None });
        group.bench_with_input(
            BenchmarkId::new("two_fullscreen_quads", format!("{shading:?}")),
            &f,
            |b, f| b.iter(|| render_into(black_box(f), &mut target).unwrap()),
        );
    }
    group.bench_function("baseline_clear_color_and_depth", |b| {
        b.iter(|| {
            target.color.fill(tiny_skia::Color::TRANSPARENT);
            target.depth.depth.fill(f32::INFINITY);
            black_box(&target);
        })
    });
    group.finish();
}

criterion_group!(benches, vertex_stage, setup_and_binning, fill, whole_frames);
criterion_main!(benches);
