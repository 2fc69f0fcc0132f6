//! `gimbal render`: a mesh (OBJ) or a scene (TOML) to PNG, frames, GIF, APNG or a contact sheet.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, bail};
use clap::parser::ValueSource;

use gimbal::color::LinearRgba;
use gimbal::mesh::{LoadOptions, Mesh};
use gimbal::overlay::{EdgeSelection, HiddenLines, LineStyle, MeshGuides, WireframeStyle};
use gimbal::passes::{self, Options, Raster, Surfaces, Wireframe};
use gimbal::raster::Frame;
use gimbal::scene::{Scene, parse_range};

use super::figure_flags::{FigureArgs, MeshGuideArgs, frame_guides};
use super::render_outputs::{self, Outputs};
use super::view::{MeshLookArgs, ViewArgs};

/// Arguments of `gimbal render`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  gimbal render assets/meshes/letter_f.obj -o f.png
  gimbal render bunny.obj -o bunny.png --orbit 30,20,0.4 --shading flat --wireframe
  gimbal render assets/meshes/airplane.obj -o plane.png --axes --grid
  gimbal render assets/scenes/demo.toml -o demo.png
  gimbal render assets/scenes/slerp_vs_lerp.toml --gif slerp.gif --sheet sheet.png")]
pub struct RenderArgs {
    /// A mesh (.obj) or a scene file (.toml).
    pub input: PathBuf,

    /// The PNG to write (for an animated scene: its first frame in --range).
    #[arg(short, long, value_name = "OUT.png")]
    pub output: Option<PathBuf>,

    /// Output format: png, svg or pdf (default: the -o extension's, else png).
    #[arg(long, value_name = "FORMAT", value_parser = super::vector_out::output_format)]
    pub format: Option<super::vector_out::OutputFormat>,

    /// Draw the mesh's edges over the shaded surface.
    #[arg(long)]
    pub wireframe: bool,

    /// Draw only the edges (a line drawing), hidden lines still removed.
    #[arg(long)]
    pub wireframe_only: bool,

    /// Edges behind the surface: removed, dashed or shown.
    #[arg(long, value_name = "MODE", default_value = "removed")]
    pub hidden_lines: HiddenLines,

    /// Only the outline edges (boundaries, creases over 30°, silhouettes) instead of every triangle edge.
    #[arg(long)]
    pub feature_edges: bool,

    /// Surface algorithm: zbuffer, or painter (sorted anti-aliased paths, for low-poly figures).
    #[arg(long, value_name = "ALGORITHM", default_value = "zbuffer")]
    pub raster: Raster,

    #[command(flatten)]
    pub guides: MeshGuideArgs,

    /// Also write the depth buffer as a 16-bit grayscale PNG (near is white).
    #[arg(long, value_name = "DEPTH.png")]
    pub depth_out: Option<PathBuf>,

    /// Scenes: write every frame as DIR/frame_NNNN.png.
    #[arg(long, value_name = "DIR")]
    pub frames: Option<PathBuf>,

    /// Scenes: write an animated GIF.
    #[arg(long, value_name = "OUT.gif")]
    pub gif: Option<PathBuf>,

    /// Scenes: write an animated PNG.
    #[arg(long, value_name = "OUT.png")]
    pub apng: Option<PathBuf>,

    /// Scenes: write a contact sheet, every frame in a numbered grid.
    #[arg(long, value_name = "OUT.png")]
    pub sheet: Option<PathBuf>,

    /// Scenes: render only frames START..END (END excluded), numbered as in the whole animation.
    #[arg(long, value_name = "START..END")]
    pub range: Option<String>,

    #[command(flatten)]
    pub view: ViewArgs,

    #[command(flatten)]
    pub figure: FigureArgs,
}

/// Renders a mesh or a scene; `matches` tells which flags the user typed.
pub fn run(args: RenderArgs, matches: &clap::ArgMatches) -> anyhow::Result<ExitCode> {
    let given = |id: &str| matches!(matches.value_source(id), Some(ValueSource::CommandLine));
    let is_scene = args.input.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml"));
    if is_scene {
        if let Some(id) = MeshGuideArgs::ids().iter().find(|id| given(id)) {
            let flag = id.replace('_', "-");
            bail!(
                "--{flag} applies to a mesh; in a scene such as {} add a `[[axes]]` or `[grid]` table",
                args.input.display()
            );
        }
        if let Some(id) = MeshLookArgs::ids().iter().find(|id| given(id)) {
            let flag = id.replace('_', "-");
            bail!(
                "--{flag} applies to a mesh; {} is a scene, whose camera, lights and materials are in the file",
                args.input.display()
            );
        }
        if let Some(format) = super::vector_out::vector_format(&args) {
            return super::vector_out::render_scene(&args, &given, format);
        }
        render_scene(&args, &given)
    } else {
        if let Some(flag) = ["frames", "gif", "apng", "sheet", "range"].iter().find(|id| given(id)) {
            bail!("--{flag} needs an animated scene (.toml); {} is a mesh", args.input.display());
        }
        if let Some(format) = super::vector_out::vector_format(&args) {
            return super::vector_out::render_mesh(&args, format);
        }
        render_mesh(&args)
    }
}

fn output_path(args: &RenderArgs) -> anyhow::Result<&Path> {
    args.output.as_deref().context("no output: give -o OUT.png")
}

pub(super) fn overlay_options(args: &RenderArgs, items: Vec<usize>) -> Options {
    let draw_lines = args.wireframe || args.wireframe_only;
    let edges = if args.feature_edges {
        EdgeSelection::Feature { crease_angle: EdgeSelection::DEFAULT_CREASE_ANGLE }
    } else {
        EdgeSelection::All
    };
    // Lines over a shaded surface read best dark; a line drawing on its own gets
    // a darker grey than the usual black so dashed hidden lines stay legible.
    let ink = args.figure.ink(glam::Vec3::splat(if args.wireframe_only { 0.02 } else { 0.0 }));
    let line =
        LineStyle { color: LinearRgba::opaque(ink), width: args.figure.scale(), hidden: args.hidden_lines };
    Options {
        raster: args.raster,
        surfaces: if args.wireframe_only { Surfaces::Hidden } else { Surfaces::Shown },
        wireframe: draw_lines.then_some(Wireframe { items, style: WireframeStyle { line, edges } }),
    }
}

fn render_mesh(args: &RenderArgs) -> anyhow::Result<ExitCode> {
    output_path(args)?;
    let (mesh, report) = Mesh::load_obj_with(&args.input, &LoadOptions::default())?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    let mut outputs = Outputs::open(args, &render_outputs::plan(args, &report.files))?;
    let mut frame = args.view.frame(&mesh).with_context(|| args.input.display().to_string())?;
    let figure = mesh_figure(args, &frame);
    if let (Some(guides), Some(bounds)) = (&figure, placed_bounds(&frame)) {
        frame_guides(guides, &args.view, &mut frame, &bounds)?;
    }
    args.figure.apply_to_frame(&mut frame)?;
    warn_if_camera_inside(&mesh, &frame);
    let options = overlay_options(args, vec![0]);
    let mut rendered = args.view.thread_pool()?.install(|| passes::render_frame(&frame, &options))?;
    if let Some(guides) = &figure {
        guides.draw(&mut rendered.color, &rendered.depth, frame.projection * frame.view)?;
    }
    outputs.write_still(&rendered)?;
    outputs.commit()?;
    Ok(ExitCode::SUCCESS)
}

/// The placed mesh's bounds (its first item, world space).
pub(super) fn placed_bounds(frame: &Frame) -> Option<gimbal::mesh::Bounds> {
    let item = frame.items.first()?;
    Some(item.mesh.bounds()?.transformed(&item.model))
}

/// `--axes` and `--grid`, sized to the placed mesh; `None` when neither is asked.
pub(super) fn mesh_figure(args: &RenderArgs, frame: &Frame) -> Option<MeshGuides> {
    args.guides.guides(&placed_bounds(frame)?, &args.figure)
}

/// Near-plane clipping makes a camera inside the mesh render correctly, but the
/// picture is rarely what was meant, so say so.
fn warn_if_camera_inside(mesh: &Mesh, frame: &gimbal::raster::Frame) {
    let (Some(bounds), Some(item)) = (mesh.bounds(), frame.items.first()) else { return };
    let bounds = bounds.transformed(&item.model);
    let eye = frame.view.inverse().w_axis.truncate();
    if eye.cmpge(bounds.min).all() && eye.cmple(bounds.max).all() {
        eprintln!(
            "warning: the camera at {eye} is inside the mesh's bounds {}..{}; the near plane cuts the mesh open",
            bounds.min, bounds.max
        );
    }
}

/// Loads the scene with the output flags the user typed (size, samples, background, culling) applied.
pub(super) fn load_scene(args: &RenderArgs, given: &dyn Fn(&str) -> bool) -> anyhow::Result<Scene> {
    let mut scene = Scene::load(&args.input)?;
    if given("raster") && scene.raster().is_some() {
        bail!("--raster: {} names its own `raster` in [output]; edit that instead", args.input.display());
    }
    let fit = given("fit");
    let mut settings = *scene.settings();
    if given("size") {
        (settings.width, settings.height) = args.view.size;
    }
    if given("ssaa") {
        settings.ssaa = args.view.ssaa;
    }
    if given("background") {
        settings.background = args.view.background;
    }
    if given("cull") {
        settings.cull = args.view.cull;
    }
    scene.set_settings(settings);
    args.figure.apply_to_scene(&mut scene, fit)?;
    Ok(scene)
}

fn render_scene(args: &RenderArgs, given: &dyn Fn(&str) -> bool) -> anyhow::Result<ExitCode> {
    let scene = load_scene(args, given)?;
    let range = match &args.range {
        Some(text) => parse_range(text)?,
        None => 0..scene.frame_count(),
    };
    let animated = Outputs::wants_every_frame(args);
    if !animated && args.output.is_none() {
        bail!("no output: give -o OUT.png, or --frames DIR, --gif, --apng or --sheet for an animation");
    }
    // A bad range is refused before any output is opened.
    gimbal::scene::check_range(&range, scene.frame_count())?;
    let pool = args.view.thread_pool()?;
    let mut outputs = Outputs::open(args, &render_outputs::plan(args, scene.input_files()))?;
    let options = overlay_options(args, (0..scene.drawn_object_count()).collect());
    // `-o` alone needs only the first frame of the range.
    let range = if animated { range } else { range.start..range.start.saturating_add(1) };
    let progress = progress_bar(range.len() as u64);
    pool.install(|| {
        let frames = scene.render_range(range, &options)?;
        outputs.write_animation(frames, scene.fps(), || progress.inc(1))
    })?;
    progress.finish_and_clear();
    if let Some((dir, count)) = outputs.commit()? {
        eprintln!("wrote {count} frames to {}", dir.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// A progress bar on a terminal for multi-frame renders; silent otherwise.
fn progress_bar(frames: u64) -> indicatif::ProgressBar {
    if frames < 2 || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let style = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {elapsed} (eta {eta})")
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    indicatif::ProgressBar::new(frames).with_style(style)
}
