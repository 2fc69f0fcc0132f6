//! `gimbal render … -o fig.svg | fig.pdf`: the vector figure of a mesh or of one scene frame.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, bail};
use glam::Mat4;

use gimbal::atomic_write::write_atomically;
use gimbal::mesh::{LoadOptions, Mesh};
use gimbal::output_plan::OutputPlan;
use gimbal::scene::overlays::OverlayShape;
use gimbal::scene::parse_range;
use gimbal::vector::{self, Drawing, Figure};

use super::render::{RenderArgs, load_scene, mesh_figure, overlay_options, placed_bounds};
use gimbal::overlay::MeshGuides;

/// What `-o` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputFormat {
    /// A raster image (the z-buffer or painter's pixels).
    Png,
    /// An SVG document.
    Svg,
    /// A one-page PDF.
    Pdf,
}

/// `--format`'s parser.
pub fn output_format(text: &str) -> Result<OutputFormat, String> {
    match text {
        "png" => Ok(OutputFormat::Png),
        "svg" => Ok(OutputFormat::Svg),
        "pdf" => Ok(OutputFormat::Pdf),
        _ => Err(format!("expected png, svg or pdf, got `{text}`")),
    }
}

/// The vector format a path's extension names (`.svg`, `.pdf`), `None` for anything else.
pub fn format_of(path: &Path) -> Option<OutputFormat> {
    let extension = path.extension()?.to_str()?.to_ascii_lowercase();
    output_format(&extension).ok().filter(|f| *f != OutputFormat::Png)
}

/// `gimbal figure NAME -o fig.svg | fig.pdf`: the preset's first frame as a vector figure.
pub fn write_preset(
    preset: &gimbal::figure::Preset,
    options: &gimbal::figure::FigureOptions,
    format: OutputFormat,
    output: &Path,
) -> anyhow::Result<()> {
    let scene = gimbal::figure::figure_scene(preset, options)?;
    let figure = vector::draw_scene(&scene, 0, &gimbal::passes::Options::default())?;
    write(&figure, format, output, scene.input_files())
}

/// The vector format `-o` asks for (`--format`, else the extension), `None` for PNG.
pub fn vector_format(args: &RenderArgs) -> Option<OutputFormat> {
    let by_extension = || {
        let extension = args.output.as_deref()?.extension()?.to_str()?.to_ascii_lowercase();
        output_format(&extension).ok()
    };
    args.format.or_else(by_extension).filter(|f| *f != OutputFormat::Png)
}

/// Refuses the flags that only make sense for pixels.
fn check_flags(args: &RenderArgs) -> anyhow::Result<&Path> {
    let output = args.output.as_deref().context("no output: give -o FIG.svg or -o FIG.pdf")?;
    let pixel_only = [
        ("--depth-out", args.depth_out.is_some()),
        ("--frames", args.frames.is_some()),
        ("--gif", args.gif.is_some()),
        ("--apng", args.apng.is_some()),
        ("--sheet", args.sheet.is_some()),
        ("--raster painter", args.raster != gimbal::passes::Raster::ZBuffer),
    ];
    if let Some((flag, _)) = pixel_only.iter().find(|(_, given)| *given) {
        bail!(
            "{flag} makes pixels; {} is a vector figure (exact visibility): render it separately with -o OUT.png",
            output.display()
        );
    }
    Ok(output)
}

/// Writes the figure in `format` to `-o`, after checking it overwrites none of
/// `inputs` (the mesh or scene and every file it read), as the PNG path does.
fn write(figure: &Figure, format: OutputFormat, output: &Path, inputs: &[PathBuf]) -> anyhow::Result<()> {
    let mut plan = OutputPlan::default();
    for (i, input) in inputs.iter().enumerate() {
        plan.input(if i == 0 { "the input" } else { "an input file" }, input);
    }
    plan.output("-o", output);
    plan.check()?;
    let bytes = match format {
        OutputFormat::Svg => vector::svg::to_svg(figure).into_bytes(),
        OutputFormat::Pdf => vector::pdf::to_pdf(figure),
        OutputFormat::Png => bail!("{} is a PNG: the raster path writes it", output.display()),
    };
    write_atomically(output, &bytes)?;
    Ok(())
}

/// A mesh's figure, with `--wireframe`, `--axes` and `--grid` framed and drawn as for a PNG.
pub fn render_mesh(args: &RenderArgs, format: OutputFormat) -> anyhow::Result<ExitCode> {
    let output = check_flags(args)?;
    let (mesh, report) = Mesh::load_obj_with(&args.input, &LoadOptions::default())?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    let mut frame = args.view.frame(&mesh).with_context(|| args.input.display().to_string())?;
    let figure = mesh_figure(args, &frame);
    if let (Some(figure), Some(bounds)) = (&figure, placed_bounds(&frame)) {
        super::figure_flags::frame_guides(figure, &args.view, &mut frame, &bounds)?;
    }
    args.figure.apply_to_frame(&mut frame)?;
    let options = overlay_options(args, vec![0]);
    let mut overlays = Vec::new();
    if let Some(MeshGuides { axes, grid }) = figure {
        if let Some((grid, style)) = grid {
            overlays.push((Mat4::IDENTITY, OverlayShape::Grid { grid, style }));
        }
        if let Some(axes) = axes {
            overlays.push((Mat4::IDENTITY, OverlayShape::Axes(axes)));
        }
    }
    let drawing = Drawing {
        frame,
        surfaces: options.surfaces,
        wireframes: options.wireframe.into_iter().collect(),
        overlays,
    };
    let figure = args.view.thread_pool()?.install(|| vector::draw(&drawing))?;
    write(&figure, format, output, &report.files)?;
    Ok(ExitCode::SUCCESS)
}

/// One frame of a scene (the first of `--range`, else frame 0).
pub fn render_scene(
    args: &RenderArgs,
    given: &dyn Fn(&str) -> bool,
    format: OutputFormat,
) -> anyhow::Result<ExitCode> {
    let output = check_flags(args)?;
    let scene = load_scene(args, given)?;
    let index = match &args.range {
        Some(text) => parse_range(text)?.start,
        None => 0,
    };
    gimbal::scene::check_range(&(index..index + 1), scene.frame_count())?;
    let options = overlay_options(args, (0..scene.drawn_object_count()).collect());
    let figure = args.view.thread_pool()?.install(|| vector::draw_scene(&scene, index, &options))?;
    write(&figure, format, output, scene.input_files())?;
    Ok(ExitCode::SUCCESS)
}
