//! `gimbal figure`: the slide-figure presets (list, one figure, or the whole gallery).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, bail};

use gimbal::figure::{
    DEFAULT_FIGURES_DIR, FigureKind, FigureOptions, GALLERY_INDEX, find_preset, load_presets, write_figure,
    write_gallery,
};

use gimbal::scene::figure::Theme;

use super::values;

/// Arguments of `gimbal figure`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  gimbal figure list
  gimbal figure shear -o shear.png --size 1280x720
  gimbal figure rotation_2d -o rotation_2d.svg      # or .pdf: vector, exact hidden surfaces
  gimbal figure shear -o shear@2x.png --scale 2 --theme dark
  gimbal figure seven_steps --sheet steps.png --gif steps.gif
  gimbal figure all -o gallery/        # every figure, and gallery/index.html
The presets are the scene files in assets/scenes/figures/: copy one and edit it, then
`gimbal render my_figure.toml -o my_figure.png`.")]
pub struct FigureArgs {
    /// `list`, `all`, or a figure's name (as `gimbal figure list` prints it).
    #[arg(value_name = "NAME|list|all")]
    pub name: String,

    /// The PNG, SVG or PDF to write (by its extension; an animation: its first frame); with `all`, the gallery folder.
    #[arg(short, long, value_name = "OUT.png|OUT.svg|OUT.pdf|DIR")]
    pub output: Option<PathBuf>,

    /// Image size in pixels, instead of the preset's slide size.
    #[arg(long, value_name = "WxH", value_parser = values::size)]
    pub size: Option<(u32, u32)>,

    /// Write an animated GIF of the figure.
    #[arg(long, value_name = "OUT.gif")]
    pub gif: Option<PathBuf>,

    /// Write an animated PNG of the figure.
    #[arg(long, value_name = "OUT.png")]
    pub apng: Option<PathBuf>,

    /// Write a contact sheet: every frame of the figure in a numbered grid.
    #[arg(long, value_name = "OUT.png")]
    pub sheet: Option<PathBuf>,

    /// Multiply the image size and every line width, dot size and font size by S (2 for a retina slide).
    #[arg(long, value_name = "S", value_parser = values::positive)]
    pub scale: Option<f32>,

    /// Colours for a light or a dark slide: light or dark.
    #[arg(long, value_name = "THEME", value_parser = theme)]
    pub theme: Option<Theme>,

    /// A transparent background, whatever the theme or the preset says.
    #[arg(long)]
    pub transparent: bool,

    /// The folder of presets.
    #[arg(long, value_name = "DIR", default_value = DEFAULT_FIGURES_DIR)]
    pub figures: PathBuf,
}

fn theme(text: &str) -> Result<Theme, String> {
    text.parse::<Theme>().map_err(|e| e.to_string())
}

impl FigureArgs {
    fn options(&self) -> FigureOptions {
        FigureOptions { size: self.size, scale: self.scale, theme: self.theme, transparent: self.transparent }
    }

    /// Every requested file with its kind.
    fn outputs(&self) -> Vec<(FigureKind, &Path)> {
        [
            (FigureKind::Still, &self.output),
            (FigureKind::Sheet, &self.sheet),
            (FigureKind::Gif, &self.gif),
            (FigureKind::Apng, &self.apng),
        ]
        .into_iter()
        .filter_map(|(kind, path)| Some((kind, path.as_deref()?)))
        .collect()
    }
}

/// Runs `gimbal figure`.
pub fn run(args: FigureArgs) -> anyhow::Result<ExitCode> {
    match args.name.as_str() {
        "list" => list(&args),
        "all" => all(&args),
        _ => one(&args),
    }
}

fn list(args: &FigureArgs) -> anyhow::Result<ExitCode> {
    if !args.outputs().is_empty() || args.options() != FigureOptions::default() {
        bail!("`gimbal figure list` only prints the names; give a figure's name to render it");
    }
    let presets = load_presets(&args.figures)?;
    let width = presets.iter().map(|p| p.name().len()).max().unwrap_or(0);
    for preset in &presets {
        println!("{:width$}  {}", preset.name(), preset.description());
    }
    Ok(ExitCode::SUCCESS)
}

fn all(args: &FigureArgs) -> anyhow::Result<ExitCode> {
    if args.gif.is_some() || args.apng.is_some() || args.sheet.is_some() {
        bail!(
            "`gimbal figure all` writes a gallery folder: give -o DIR (animations appear as contact sheets)"
        );
    }
    let dir = args.output.as_deref().context("no gallery folder: give -o DIR")?;
    let presets = load_presets(&args.figures)?;
    let entries = write_gallery(dir, &presets, &args.options())?;
    eprintln!("wrote {} figures and {}", entries.len(), dir.join(GALLERY_INDEX).display());
    Ok(ExitCode::SUCCESS)
}

fn one(args: &FigureArgs) -> anyhow::Result<ExitCode> {
    let outputs = args.outputs();
    if outputs.is_empty() {
        bail!("no output: give -o OUT.png, or --sheet, --gif or --apng");
    }
    let preset = find_preset(&args.figures, &args.name)?;
    for (kind, path) in outputs {
        match (kind, super::vector_out::format_of(path)) {
            (FigureKind::Still, Some(format)) => {
                super::vector_out::write_preset(&preset, &args.options(), format, path)?
            }
            _ => write_figure(&preset, &args.options(), kind, path)?,
        }
    }
    Ok(ExitCode::SUCCESS)
}
