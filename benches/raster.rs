//! Rasterizer benchmarks on the reference frames: 1920×1080, SSAA 1, no culling,
//! camera at (0, 1, 3) looking at the origin, vertical fov 45°, near 0.1, far 100
//! (the same frames as ../shared/reference/compare_perf.py).
//!
//! Meshes are deterministic: the library's UV sphere (3,968 triangles) and torus
//! (16,384), and a bumpy sphere of 1,000,000 generated here.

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
    let mut mesh = Mesh::new(MeshData { positions, indices, ..MeshData::default() }).unwrap();
    mesh.compute_smooth_normals();
    mesh
}

fn frame(mesh: &Mesh, shading: Shading) -> Frame<'_> {
    let (width, height) = (1920, 1080);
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
    let mut group = c.benchmark_group("frame_1920x1080");
    group.sample_size(10);
    let mut target = Rendered::new(1920, 1080).unwrap();
    for (name, mesh) in meshes() {
        for shading in [Shading::Unlit, Shading::Normals, Shading::Phong] {
            let frame = frame(&mesh, shading);
            group.bench_with_input(BenchmarkId::new(name, format!("{shading:?}")), &frame, |b, frame| {
                b.iter(|| render_into(black_box(frame), &mut target).unwrap())
            });
        }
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

criterion_group!(benches, whole_frames, setup_and_binning, fill);
criterion_main!(benches);
