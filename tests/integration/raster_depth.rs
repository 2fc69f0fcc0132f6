//! Depth testing and determinism.

use crate::raster_support::*;
use gimbal::light::Lighting;
use gimbal::mesh::{Mesh, MeshData};
use gimbal::raster::{DrawItem, Frame, Shading, Ssaa, render};
use glam::{Mat4, Vec3};

fn colored<'a>(
    meshes: &[(&'a gimbal::mesh::Mesh, Vec3)],
    view: Mat4,
    projection: Mat4,
    ssaa: Ssaa,
) -> Frame<'a> {
    Frame {
        items: meshes
            .iter()
            .map(|(m, c)| DrawItem {
                mesh: m,
                model: Mat4::IDENTITY,
                shading: Shading::Unlit,
                color: Some(*c),
            })
            .collect(),
        view,
        projection,
        lighting: Lighting::default(),
        settings: settings(90, 70, ssaa),
    }
}

const RED: Vec3 = Vec3::new(1.0, 0.0, 0.0);
const BLUE: Vec3 = Vec3::new(0.0, 0.0, 1.0);

fn camera() -> (Mat4, Mat4) {
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.7, 0.4, 3.0), Vec3::ZERO, Vec3::Y);
    (view, glam::camera::rh::proj::directx::perspective(0.9, 90.0 / 70.0, 0.5, 10.0))
}

#[test]
fn overlapping_quads_give_the_same_image_in_both_orders() {
    let (view, projection) = camera();
    let near = rect(-1.0, -1.0, 0.5, 0.5, 0.3);
    let far = rect(-0.5, -0.5, 1.0, 1.0, -0.3);
    for ssaa in [Ssaa::X1, Ssaa::X4] {
        let a = render(&colored(&[(&near, RED), (&far, BLUE)], view, projection, ssaa)).unwrap();
        let b = render(&colored(&[(&far, BLUE), (&near, RED)], view, projection, ssaa)).unwrap();
        assert_eq!(a.color.data(), b.color.data(), "{ssaa:?}");
        assert_eq!(a.depth, b.depth);
    }
    // In the overlap the nearer (red) quad wins: the image centre is in both.
    let a = render(&colored(&[(&far, BLUE), (&near, RED)], view, projection, Ssaa::X1)).unwrap();
    let p = a.color.pixel(45, 35).unwrap();
    assert_eq!((p.red(), p.green(), p.blue()), (255, 0, 0));
}

#[test]
fn intersecting_quads_give_the_same_image_in_both_orders() {
    let (view, projection) = camera();
    // A vertical quad in z = 0 and one tilted through it: they cross along a line.
    let upright = rect(-1.0, -1.0, 1.0, 1.0, 0.0);
    let tilted = Mesh::new(MeshData {
        positions: vec![
            Vec3::new(-1.1, -0.9, -0.73),
            Vec3::new(1.1, -0.9, -0.73),
            Vec3::new(1.1, 0.9, 0.61),
            Vec3::new(-1.1, 0.9, 0.61),
        ],
        ..upright.clone().into_data()
    })
    .unwrap();
    for ssaa in [Ssaa::X1, Ssaa::X16] {
        let a = render(&colored(&[(&upright, RED), (&tilted, BLUE)], view, projection, ssaa)).unwrap();
        let b = render(&colored(&[(&tilted, BLUE), (&upright, RED)], view, projection, ssaa)).unwrap();
        assert_eq!(a.color.data(), b.color.data(), "{ssaa:?}");
        let colors: std::collections::HashSet<_> =
            a.color.pixels().iter().map(|p| (p.red(), p.blue())).collect();
        assert!(colors.contains(&(255, 0)) && colors.contains(&(0, 255)), "both quads show");
    }
}

#[test]
fn depth_buffer_holds_ndc_depth_of_the_nearest_surface() {
    // Face-on quad at view z = −4 with near 1, far 9: NDC depth (glam's matrix as the oracle).
    let projection = glam::camera::rh::proj::directx::perspective(1.0, 1.0, 1.0, 9.0);
    let clip = projection * glam::Vec4::new(0.0, 0.0, -4.0, 1.0);
    let expected = clip.z / clip.w;
    let quad = rect(-1.0, -1.0, 1.0, 1.0, -4.0);
    let behind = rect(-2.0, -2.0, 2.0, 2.0, -6.0);
    let f = frame(&[&behind, &quad], Mat4::IDENTITY, projection, settings(40, 40, Ssaa::X4));
    let rendered = render(&f).unwrap();
    assert!((rendered.depth.depth[20 * 40 + 20] - expected).abs() < 2e-7);
    let png = gimbal::raster::depth_image::encode_png(&rendered.depth).unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(png)).read_info().unwrap();
    let mut bytes = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut bytes).unwrap();
    let centre = u16::from_be_bytes([bytes[2 * (20 * 40 + 20)], bytes[2 * (20 * 40 + 20) + 1]]);
    assert_eq!(centre, gimbal::raster::depth_image::depth_code(rendered.depth.depth[20 * 40 + 20]));
    // By hand: z_ndc = f/(f − n)·(1 − n/d) = 9/8 · 3/4 = 0.84375 → 1 + round(0.15625 · 65534) = 10241.
    assert!((i32::from(centre) - 10241).abs() <= 1, "{centre}");
    assert_eq!(u16::from_be_bytes([bytes[0], bytes[1]]), 0, "nothing drawn in the corner: black");
}

#[test]
fn one_thread_and_eight_threads_give_identical_bytes() {
    let ball = sphere(1.0, 256, 128); // ~65k triangles: 16 setup chunks
    let torus_like = grid(-3.0, -3.0, 3.0, 3.0, -1.5, 120);
    let view = glam::camera::rh::view::look_at_mat4(Vec3::new(0.5, 1.2, 2.6), Vec3::ZERO, Vec3::Y);
    let projection = glam::camera::rh::proj::directx::perspective(0.9, 4.0 / 3.0, 0.1, 20.0);
    let make = |shading| Frame {
        items: vec![
            DrawItem { mesh: &ball, model: Mat4::IDENTITY, shading, color: None },
            DrawItem {
                mesh: &torus_like,
                model: Mat4::from_rotation_x(-1.2),
                shading,
                color: Some(Vec3::new(0.2, 0.5, 0.3)),
            },
        ],
        view,
        projection,
        lighting: Lighting::default(),
        settings: gimbal::raster::Settings { width: 400, height: 300, ssaa: Ssaa::X4, ..Default::default() },
    };
    for shading in [Shading::Phong, Shading::Normals] {
        let frame = make(shading);
        let in_pool = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| render(&frame).unwrap())
        };
        let one = in_pool(1);
        let eight = in_pool(8);
        assert_eq!(one.color.data(), eight.color.data(), "{shading:?}");
        assert_eq!(one.depth, eight.depth);
        assert!(one.color.pixels().iter().filter(|p| p.alpha() == 255).count() > 30_000);
    }
}

#[test]
fn the_depth_only_pass_resolves_exactly_the_shaded_pass_depth_and_paints_only_the_background() {
    let (view, projection) = camera();
    let (ball, floor) = (sphere(0.8, 24, 12), grid(-1.5, -1.5, 1.5, 1.5, -0.3, 7));
    let grey = gimbal::color::LinearRgba::opaque(Vec3::splat(0.25));
    for ssaa in [Ssaa::X1, Ssaa::X4, Ssaa::X16] {
        for shading in [Shading::Unlit, Shading::Phong, Shading::Normals] {
            let mut frame = colored(&[(&ball, RED), (&floor, BLUE)], view, projection, ssaa);
            frame.settings.background = gimbal::raster::Background::Color(grey);
            frame.items.iter_mut().for_each(|item| item.shading = shading);
            let (depth_only, shaded) =
                (gimbal::raster::render_depth(&frame).unwrap(), render(&frame).unwrap());
            assert_eq!(depth_only.depth, shaded.depth, "{ssaa:?} {shading:?}");
            let background = depth_only.color.pixel(0, 0).unwrap();
            assert!(depth_only.color.pixels().iter().all(|p| *p == background), "{ssaa:?} {shading:?}");
            // The grey background, sRGB 137 (linear 0.25), opaque; and the scene is really there.
            assert_eq!((background.red(), background.alpha()), (137, 255));
            assert!(shaded.depth.depth.iter().filter(|d| d.is_finite()).count() > 2000);
        }
    }
}

/// A frame that keeps no depth image (`Renderer::render_color_into`) has the
/// colour bytes of one that does, in every shading mode, with and without
/// supersampling, on one thread and two; its depth is left empty, and the same
/// target then takes a full frame with its depth again. A mesh with lines keeps
/// its depth even so: its lines are depth-tested against it.
#[test]
fn frames_without_depth_have_the_same_colour_and_an_empty_depth() {
    use gimbal::raster::{Rendered, Renderer};
    let ball = sphere(0.8, 24, 12);
    let (view, projection) = camera();
    for shading in [Shading::Unlit, Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Normals] {
        for ssaa in [Ssaa::X1, Ssaa::X4] {
            let mut frame = colored(&[(&ball, RED)], view, projection, ssaa);
            frame.items[0].shading = shading;
            frame.items[0].color = None;
            let full = render(&frame).unwrap();
            for threads in [1, 2] {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
                let mut renderer = Renderer::new();
                let mut target = Rendered::new(1, 1).unwrap();
                pool.install(|| renderer.render_color_into(&frame, &mut target)).unwrap();
                let what = format!("{shading:?} {ssaa:?} {threads} threads");
                assert_eq!(target.color.data(), full.color.data(), "{what}");
                assert_eq!((target.depth.width, target.depth.height, target.depth.depth.len()), (0, 0, 0));
                pool.install(|| renderer.render_into(&frame, &mut target)).unwrap();
                assert_eq!(target.depth, full.depth, "{what}: the depth comes back");
                assert_eq!(target.color.data(), full.color.data(), "{what}");
            }
        }
    }
    let mut data = sphere(0.8, 24, 12).into_data();
    // A line across the front of the ball, from pole to pole.
    data.lines = vec![[0, data.positions.len() as u32 - 1]];
    let wired = Mesh::new(data).unwrap();
    let frame = colored(&[(&wired, RED)], view, projection, Ssaa::X1);
    let full = render(&frame).unwrap();
    let mut target = Rendered::new(1, 1).unwrap();
    Renderer::new().render_color_into(&frame, &mut target).unwrap();
    assert_eq!(target.color.data(), full.color.data());
    assert_eq!(target.depth, full.depth, "lines need the depth");
    assert!(target.depth.depth.iter().any(|d| d.is_finite()));
}
