//! `gimbal bench`: frame times of one mesh, no file I/O in the loop.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;

use gimbal::mesh::Mesh;
use gimbal::raster::{Rendered, Renderer};

use super::bench_memory as peak_memory;
use super::view::ViewArgs;

/// Arguments of `gimbal bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// The OBJ mesh to render.
    pub mesh: PathBuf,

    /// Frames to render (each is a clear and a full draw of the colour; no depth image is kept).
    #[arg(long, default_value_t = 21, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: u32,

    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,

    #[command(flatten)]
    pub view: ViewArgs,
}

/// Loads the mesh once, renders `--frames` frames and reports milliseconds per frame.
pub fn run(args: BenchArgs) -> anyhow::Result<ExitCode> {
    if args.mesh.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        anyhow::bail!(
            "gimbal bench takes a mesh (.obj); {} is a scene: time one of its meshes, or render it with gimbal render",
            args.mesh.display()
        );
    }
    let mesh = Mesh::load_obj(&args.mesh)?;
    let frame = args.view.frame(&mesh)?;
    let pool = args.view.thread_pool()?;
    let mut times_ms = Vec::with_capacity(args.frames as usize);
    // One renderer and one target for every frame, as an animation or a viewer
    // would reuse them: the timings measure clearing and drawing, not page faults
    // of fresh buffers.
    // The memory mark starts before the target exists, so its peak includes the
    // frame's own buffers.
    let memory = peak_memory::start_frames();
    let mut renderer = Renderer::new();
    let mut target = Rendered::new(frame.settings.width, frame.settings.height)?;
    pool.install(|| -> anyhow::Result<()> {
        for _ in 0..args.frames {
            let start = Instant::now();
            // The picture only: nothing here reads a depth image, so none is kept.
            renderer.render_color_into(&frame, &mut target).context("rendering")?;
            times_ms.push(start.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(&target);
        }
        Ok(())
    })?;
    let peak = memory.peak();
    times_ms.sort_by(f64::total_cmp);
    let median_ms = times_ms[times_ms.len() / 2];
    let (min_ms, max_ms) = (times_ms[0], times_ms[times_ms.len() - 1]);
    let triangles = mesh.triangle_count();
    let threads = pool.current_num_threads();
    if args.json {
        let report = serde_json::json!({
            "median_ms": median_ms, "min_ms": min_ms, "max_ms": max_ms,
            "triangles": triangles, "threads": threads, "frames": args.frames,
            "width": args.view.size.0, "height": args.view.size.1,
            "peak_resident_kib": peak_memory::json(peak.map(|p| p.kib)),
            "peak_resident_scope": peak.map_or("unavailable", |p| p.scope.name()),
            "resident_after_load_kib": peak_memory::json(memory.after_load_kib),
        });
        println!("{report}");
    } else {
        println!(
            "{}: {triangles} triangles, {}x{}, {threads} threads, {} frames",
            args.mesh.display(),
            args.view.size.0,
            args.view.size.1,
            args.frames
        );
        println!("median {median_ms:.2} ms   min {min_ms:.2} ms   max {max_ms:.2} ms");
        println!("{}", peak_memory::describe(peak, memory.after_load_kib));
    }
    Ok(ExitCode::SUCCESS)
}
