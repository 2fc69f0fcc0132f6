//! Allocation per frame in the steady state: a counting global allocator (which
//! applies to this whole binary, hence its own) counts every allocation made while
//! the same frame is rendered again and again by one `Renderer` into the same
//! target, after a warm-up.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use gimbal::light::{Light, Lighting};
use gimbal::mesh::{Mesh, primitives};
use gimbal::raster::{
    Background, Cull, DrawItem, Frame, Rendered, Renderer, Settings, Shading, Ssaa, render_into,
};
use glam::{Mat4, Vec3};

/// The system allocator, counting allocations and reallocations while `COUNTING` is set.
struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every method forwards its arguments unchanged to `System`, which upholds
// `GlobalAlloc`'s contract; the counter has no effect on memory. (The library forbids
// unsafe; this test binary needs it only because `GlobalAlloc` is an unsafe trait.)
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Allocations made by `f`, on any thread.
fn allocations_in(f: impl FnOnce()) -> usize {
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.store(true, Ordering::SeqCst);
    f();
    COUNTING.store(false, Ordering::SeqCst);
    ALLOCATIONS.load(Ordering::SeqCst)
}

/// Allocations per frame of `frame` rendered again and again by one renderer into
/// one target on `threads` threads, after a warm-up, checking that every frame gives
/// the same bytes as a one-off render.
fn steady_allocations_per_frame(frame: &Frame, threads: usize) -> usize {
    let mut renderer = Renderer::new();
    steady_allocations_per_frame_of(frame, threads, |frame, target| {
        renderer.render_into(frame, target).unwrap()
    })
}

/// [`steady_allocations_per_frame`] of frames that keep no depth image
/// (`Renderer::render_color_into`).
fn steady_color_only_allocations_per_frame(frame: &Frame, threads: usize) -> usize {
    let mut renderer = Renderer::new();
    steady_allocations_per_frame_of(frame, threads, |frame, target| {
        renderer.render_color_into(frame, target).unwrap()
    })
}

/// [`steady_allocations_per_frame`] of the one-shot `render_into`, which keeps a
/// renderer per thread.
fn steady_one_shot_allocations_per_frame(frame: &Frame, threads: usize) -> usize {
    steady_allocations_per_frame_of(frame, threads, |frame, target| render_into(frame, target).unwrap())
}

fn steady_allocations_per_frame_of(
    frame: &Frame,
    threads: usize,
    mut render: impl FnMut(&Frame, &mut Rendered) + Send,
) -> usize {
    const FRAMES: usize = 5;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let mut target = Rendered::new(1, 1).unwrap();
    pool.install(|| {
        for _ in 0..3 {
            render(frame, &mut target);
        }
    });
    // Every worker renders a frame of its own once: a worker always runs part of
    // the parallel work it starts, so each one grows its tile scratch (a one-time,
    // per-thread allocation) before counting starts, whichever rows rayon hands it.
    pool.broadcast(|_| render_into(frame, &mut Rendered::new(1, 1).unwrap()).unwrap());
    let warm = target.color.data().to_vec();
    assert!(warm.chunks(4).any(|p| p[3] == 255), "the frame shows something");
    let mut one_off = Rendered::new(1, 1).unwrap();
    pool.install(|| render_into(frame, &mut one_off).unwrap());
    assert_eq!(one_off.color.data(), &warm[..], "a renderer draws what a one-off render does");
    let count = allocations_in(|| {
        pool.install(|| {
            for _ in 0..FRAMES {
                render(frame, &mut target);
            }
        })
    });
    assert_eq!(target.color.data(), &warm[..], "the same frame gives the same bytes");
    assert_eq!(count % FRAMES, 0, "every frame allocates alike: {count} in {FRAMES}");
    count / FRAMES
}

fn frame<'a>(items: Vec<DrawItem<'a>>) -> Frame<'a> {
    let lighting = Lighting {
        ambient: Vec3::splat(0.1),
        lights: vec![Light::Directional { direction: Vec3::new(-1.0, -1.0, -1.0), color: Vec3::ONE }],
    };
    Frame {
        items,
        view: Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0)),
        projection: glam::camera::rh::proj::directx::perspective(0.8, 1.5, 0.1, 20.0),
        lighting,
        settings: Settings {
            width: 300,
            height: 200,
            ssaa: Ssaa::X4,
            background: Background::Transparent,
            cull: Cull::Back,
        },
    }
}

fn phong(mesh: &Mesh) -> DrawItem<'_> {
    DrawItem { mesh, model: Mat4::IDENTITY, shading: Shading::Phong, color: None }
}

/// In the steady state a frame allocates nothing: every large buffer (vertices,
/// set-up triangles, bins, tile samples) comes back from the pools and the
/// per-thread scratch, and the small per-item lists (prepared items, materials,
/// lights) from the renderer. Before the renderer kept them, a frame made
/// `2 + items` allocations (the items list, the lights list, one materials list per item).
#[test]
fn a_steady_frame_allocates_nothing_with_one_or_many_items_on_one_or_two_threads() {
    let small = primitives::uv_sphere(96, 48).unwrap(); // 3 draw chunks
    let large = primitives::uv_sphere(256, 128).unwrap(); // 16 draw chunks
    let cube = primitives::textured_cube();
    let plain_cube = primitives::cube();
    // The cube crosses the near plane, so clipping runs too.
    let clipped = DrawItem {
        model: Mat4::from_translation(Vec3::new(0.8, 0.0, 3.0)),
        shading: Shading::Gouraud,
        ..phong(&cube)
    };
    // Many items of different meshes, materials and shadings, side by side.
    let meshes = [&small, &cube, &plain_cube];
    let shadings = [Shading::Phong, Shading::Flat, Shading::Gouraud, Shading::Unlit, Shading::Normals];
    let many: Vec<DrawItem> = (0..12)
        .map(|i| DrawItem {
            mesh: meshes[i % meshes.len()],
            model: Mat4::from_translation(Vec3::new(i as f32 * 0.5 - 2.75, (i % 3) as f32 - 1.0, -1.0))
                * Mat4::from_scale(Vec3::splat(0.3)),
            shading: shadings[i % shadings.len()],
            color: (i % 4 == 0).then_some(Vec3::new(0.9, 0.4, 0.1)),
        })
        .collect();
    for threads in [1, 2] {
        assert_eq!(steady_allocations_per_frame(&frame(vec![phong(&small)]), threads), 0);
        assert_eq!(steady_allocations_per_frame(&frame(vec![phong(&large)]), threads), 0);
        let two = frame(vec![phong(&large), clipped.clone()]);
        assert_eq!(steady_allocations_per_frame(&two, threads), 0);
        assert_eq!(steady_allocations_per_frame(&frame(many.clone()), threads), 0);
        assert_eq!(steady_color_only_allocations_per_frame(&frame(many.clone()), threads), 0);
        // The one-shot function reuses its thread's renderer alike.
        assert_eq!(steady_one_shot_allocations_per_frame(&frame(many.clone()), threads), 0);
    }
}
