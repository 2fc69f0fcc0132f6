//! `gimbal render`: a mesh (OBJ) or a scene (TOML) to PNG, frames, GIF, APNG or a contact sheet.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, bail};
use clap::parser::ValueSource;
use tiny_skia::Pixmap;

use gimbal::atomic_write::write_atomically;
use gimbal::color::{LinearRgba, srgb8_to_linear};
use gimbal::encode;
use gimbal::mesh::Bounds;
use gimbal::mesh::{LoadOptions, Mesh};
use gimbal::overlay::{
    Axes, EdgeSelection, Grid, HiddenLines, LineStyle, MAX_GRID_CELLS, Projector, WireframeStyle, draw_axes,
    draw_grid,
};
use gimbal::pipeline::{self, Options, Raster, Surfaces, Wireframe};
use gimbal::raster::Frame;
use gimbal::raster::{Rendered, depth_image};
use gimbal::scene::{Scene, parse_range};
use glam::Vec3;

use super::view::ViewArgs;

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
    #[arg(long, value_name = "MODE", default_value = "removed", value_parser = hidden_lines)]
    pub hidden_lines: HiddenLines,

    /// Only the outline edges (boundaries, creases over 30°, silhouettes) instead of every triangle edge.
    #[arg(long)]
    pub feature_edges: bool,

    /// Surface algorithm: zbuffer, or painter (sorted anti-aliased paths, for low-poly figures).
    #[arg(long, value_name = "ALGORITHM", default_value = "zbuffer", value_parser = raster)]
    pub raster: Raster,

    /// Meshes: draw the world axes (X red, Y green, Z blue) from the origin, sized to the mesh, hidden parts dashed.
    #[arg(long)]
    pub axes: bool,

    /// Meshes: draw a ground grid under the mesh (the plane y = the mesh's lowest point).
    #[arg(long)]
    pub grid: bool,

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
}

fn hidden_lines(text: &str) -> Result<HiddenLines, String> {
    match text {
        "removed" => Ok(HiddenLines::Removed),
        "dashed" => Ok(HiddenLines::Dashed),
        "shown" => Ok(HiddenLines::Shown),
        _ => Err(format!("expected removed, dashed or shown, got `{text}`")),
    }
}

fn raster(text: &str) -> Result<Raster, String> {
    match text {
        "zbuffer" => Ok(Raster::ZBuffer),
        "painter" => Ok(Raster::Painter),
        _ => Err(format!("expected zbuffer or painter, got `{text}`")),
    }
}

/// Flags that describe a mesh's camera and look; a scene file says these itself.
const MESH_ONLY_FLAGS: &[&str] =
    &["eye", "target", "up", "orbit", "fov", "ortho", "near", "far", "fit", "shading", "color", "light"];

/// Renders a mesh or a scene; `matches` tells which flags the user typed.
pub fn run(args: RenderArgs, matches: &clap::ArgMatches) -> anyhow::Result<ExitCode> {
    let given = |id: &str| matches!(matches.value_source(id), Some(ValueSource::CommandLine));
    let is_scene = args.input.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml"));
    if is_scene {
        if let Some(flag) = ["axes", "grid"].iter().find(|id| given(id)) {
            bail!(
                "--{flag} applies to a mesh; in a scene such as {} add a `[[axes]]` or `[grid]` table",
                args.input.display()
            );
        }
        if let Some(flag) = MESH_ONLY_FLAGS.iter().find(|id| given(id)) {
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
    let color = LinearRgba::opaque(glam::Vec3::splat(if args.wireframe_only { 0.02 } else { 0.0 }));
    let line = LineStyle { color, width: 1.0, hidden: args.hidden_lines };
    Options {
        raster: args.raster,
        surfaces: if args.wireframe_only { Surfaces::Hidden } else { Surfaces::Shown },
        wireframe: draw_lines.then_some(Wireframe { items, style: WireframeStyle { line, edges } }),
    }
}

fn render_mesh(args: &RenderArgs) -> anyhow::Result<ExitCode> {
    let output = output_path(args)?;
    let (mesh, report) = Mesh::load_obj_with(&args.input, &LoadOptions::default())?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    let frame = args.view.frame(&mesh)?;
    warn_if_camera_inside(&mesh, &frame);
    let options = overlay_options(args, vec![0]);
    let mut rendered = args.view.thread_pool()?.install(|| pipeline::render_frame(&frame, &options))?;
    draw_mesh_figure(args, &frame, &mut rendered)?;
    write_outputs(args, output, &rendered)?;
    Ok(ExitCode::SUCCESS)
}

/// `--axes` and `--grid`: world axes from the origin that reach past the mesh,
/// and a ground grid under it, both sized to the placed mesh's bounds.
fn draw_mesh_figure(args: &RenderArgs, frame: &Frame, rendered: &mut Rendered) -> anyhow::Result<()> {
    let (Some(bounds), Some(item)) = (frame.items.first().and_then(|i| i.mesh.bounds()), frame.items.first())
    else {
        return Ok(());
    };
    let bounds = bounds.transformed(&item.model);
    let projector = Projector::for_pixmap(frame.projection * frame.view, &rendered.color)?;
    let Rendered { color, depth } = rendered;
    if args.grid {
        let (grid, style) = ground_grid(&bounds);
        draw_grid(color, Some(depth), &projector, &grid, &style)?;
    }
    if args.axes {
        draw_axes(color, Some(depth), &projector, &Axes { length: axes_length(&bounds), ..Axes::default() })?;
    }
    Ok(())
}

/// `--axes` length: far enough out that each arrow's head clears the mesh around the origin.
pub(super) fn axes_length(bounds: &Bounds) -> f32 {
    let reach = bounds.min.abs().max(bounds.max.abs()).max_element() * 1.25;
    if reach > 0.0 && reach.is_finite() { reach } else { 1.0 }
}

/// A grid on the plane of the mesh's lowest point, with a power-of-ten
/// spacing that gives 2 to 20 cells across the mesh's largest side, in the
/// scene `[grid]`'s default grey `#b4b4b4`.
pub(super) fn ground_grid(bounds: &Bounds) -> (Grid, LineStyle) {
    let side = bounds.largest_side();
    let mut spacing = 1.0_f32;
    // Bounded loops: a finite positive side reaches the range within ~80 steps each way.
    while side.is_finite() && side > 0.0 && side / spacing >= 20.0 && spacing < 1e30 {
        spacing *= 10.0;
    }
    while side.is_finite() && side > 0.0 && side / spacing < 2.0 && spacing > 1e-30 {
        spacing /= 10.0;
    }
    let reach = Vec3::new(bounds.min.x, 0.0, bounds.min.z)
        .abs()
        .max(Vec3::new(bounds.max.x, 0.0, bounds.max.z).abs());
    let half_cells =
        ((reach.max_element() / spacing).ceil() as u32).saturating_add(1).min(MAX_GRID_CELLS / 2);
    let mut grid = Grid::ground(half_cells, spacing);
    grid.corner.y = bounds.min.y;
    let style = LineStyle {
        color: LinearRgba::opaque(Vec3::splat(srgb8_to_linear(0xb4))),
        width: 1.0,
        hidden: HiddenLines::Removed,
    };
    (grid, style)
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

fn write_outputs(args: &RenderArgs, output: &Path, rendered: &Rendered) -> anyhow::Result<()> {
    encode::write_png(output, &rendered.color)?;
    if let Some(depth_path) = &args.depth_out {
        let bytes = depth_image::encode_png(&rendered.depth).context("encoding the depth image")?;
        write_atomically(depth_path, &bytes)?;
    }
    Ok(())
}

/// Loads the scene with the output flags the user typed (size, samples, background, culling) applied.
pub(super) fn load_scene(args: &RenderArgs, given: &dyn Fn(&str) -> bool) -> anyhow::Result<Scene> {
    let mut scene = Scene::load(&args.input)?;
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
    Ok(scene)
}

fn render_scene(args: &RenderArgs, given: &dyn Fn(&str) -> bool) -> anyhow::Result<ExitCode> {
    let scene = load_scene(args, given)?;
    let range = match &args.range {
        Some(text) => parse_range(text)?,
        None => 0..scene.frame_count(),
    };
    let animated = args.frames.is_some() || args.gif.is_some() || args.apng.is_some() || args.sheet.is_some();
    if !animated && args.output.is_none() {
        bail!("no output: give -o OUT.png, or --frames DIR, --gif, --apng or --sheet for an animation");
    }
    let options = overlay_options(args, (0..scene.drawn_object_count()).collect());
    let pool = args.view.thread_pool()?;
    let frames = pool.install(|| render_scene_frames(&scene, range.clone(), &options))?;

    if let Some(output) = &args.output {
        write_outputs(args, output, &frames.first_rendered)?;
    }
    let fps = scene.fps();
    if let Some(dir) = &args.frames {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let paths = encode::write_frames(dir, range.start, &frames.images)?;
        eprintln!("wrote {} frames to {}", paths.len(), dir.display());
    }
    if let Some(path) = &args.gif {
        encode::write_gif(path, &frames.images, fps)?;
    }
    if let Some(path) = &args.apng {
        encode::write_apng(path, &frames.images, fps)?;
    }
    if let Some(path) = &args.sheet {
        let labels: Vec<u32> = range.clone().collect();
        let columns = (frames.images.len() as f64).sqrt().ceil() as u32;
        encode::write_png(path, &encode::contact_sheet(&frames.images, &labels, columns.max(1))?)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The rendered frames of a range: every color image, and the first frame whole
/// (color and depth) for `-o` and `--depth-out`.
struct SceneFrames {
    images: Vec<Pixmap>,
    first_rendered: Rendered,
}

fn render_scene_frames(
    scene: &Scene,
    range: std::ops::Range<u32>,
    options: &Options,
) -> anyhow::Result<SceneFrames> {
    gimbal::scene::check_range(&range, scene.frame_count())?;
    let progress = progress_bar(range.len() as u64);
    let mut images = Vec::with_capacity(range.len());
    let mut first_rendered = None;
    for index in range {
        let rendered = scene.render_with(index, options)?;
        images.push(rendered.color.clone());
        first_rendered.get_or_insert(rendered);
        progress.inc(1);
    }
    progress.finish_and_clear();
    let first_rendered = first_rendered.context("the frame range is empty")?;
    Ok(SceneFrames { images, first_rendered })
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
