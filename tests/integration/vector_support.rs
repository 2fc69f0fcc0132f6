//! Rasterizing gimbal's vector figures with independent renderers (resvg for
//! SVG, poppler's pdftoppm for PDF) and comparing them with its z-buffer.

#![allow(dead_code)]

use std::path::Path;
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use gimbal::vector::{Figure, pdf::to_pdf, svg::to_svg};
use tiny_skia::Pixmap;

/// usvg's log messages at warning level or worse, recorded by [`WarningLog`].
static WARNINGS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// A `log` backend that keeps usvg's warnings so a test can fail on them.
struct WarningLog;

impl log::Log for WarningLog {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            WARNINGS.lock().unwrap().push(format!("{}: {}", record.target(), record.args()));
        }
    }

    fn flush(&self) {}
}

/// Installs the warning recorder once per test binary.
fn record_warnings() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        log::set_logger(&WarningLog).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Warn);
    });
}

/// Parses `svg` with usvg, panicking on an error or on any warning it logs
/// about this document (its text is part of the message).
pub fn parse_svg(svg: &str) -> resvg::usvg::Tree {
    record_warnings();
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default())
        .unwrap_or_else(|e| panic!("usvg refused the SVG: {e}"));
    let warnings: Vec<String> = std::mem::take(&mut *WARNINGS.lock().unwrap());
    assert!(warnings.is_empty(), "usvg warned: {warnings:?}");
    tree
}

/// The SVG rasterized by resvg at `scale` times its size.
pub fn rasterize_svg(svg: &str, scale: f32) -> Pixmap {
    let tree = parse_svg(svg);
    let size = tree.size();
    let width = (size.width() * scale).round() as u32;
    let height = (size.height() * scale).round() as u32;
    let mut pixmap = Pixmap::new(width, height).unwrap();
    resvg::render(&tree, tiny_skia::Transform::from_scale(scale, scale), &mut pixmap.as_mut());
    pixmap
}

/// Whether poppler's pdftoppm can run here. Under `CI=true` it must (the CI
/// installs it with `.ci/deps/poppler.sh`); elsewhere a missing one skips
/// the PDF checks with a message.
pub fn have_pdftoppm() -> bool {
    let found = Command::new("pdftoppm").arg("-v").output().is_ok();
    if !found {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "pdftoppm is missing on CI: .ci/deps/poppler.sh should have installed poppler-utils"
        );
        eprintln!("skipping the PDF checks: pdftoppm (poppler-utils) is not installed");
    }
    found
}

/// Poppler's Splash rasterizer raises a partly covered pixel's anti-aliasing
/// coverage to this power (`splashAAGamma`): a black edge covering ¾ of a
/// white pixel comes out 255 − 0.75^1.5·255 = 89, not 64.
const SPLASH_AA_GAMMA: f64 = 1.5;

/// A pdftoppm pixel of black drawn on white with Splash's coverage gamma undone.
fn linear_coverage(value: u8) -> u8 {
    let darkness = f64::from(255 - value) / 255.0;
    255 - (libm::pow(darkness, 1.0 / SPLASH_AA_GAMMA) * 255.0).round() as u8
}

/// The PDF rasterized by pdftoppm at `samples` times `width × height` pixels,
/// then averaged down to `width × height` (box filter). With `samples = 1`
/// this is pdftoppm's own image. `coverage`: the PDF is black on white, and
/// each pixel is taken back to its true coverage before averaging.
pub fn rasterize_pdf(
    pdf: &[u8],
    width: u32,
    height: u32,
    samples: u32,
    coverage: bool,
    dir: &Path,
) -> Pixmap {
    let input = dir.join("figure.pdf");
    std::fs::write(&input, pdf).unwrap();
    let prefix = dir.join("page");
    let (fine_w, fine_h) = (width * samples, height * samples);
    let status = Command::new("pdftoppm")
        .args(["-png", "-singlefile", "-scale-to-x", &fine_w.to_string(), "-scale-to-y", &fine_h.to_string()])
        .arg(&input)
        .arg(&prefix)
        .status()
        .expect("pdftoppm runs");
    assert!(status.success(), "pdftoppm failed on the PDF");
    let image = image::open(prefix.with_extension("png")).expect("pdftoppm wrote a PNG").to_rgba8();
    assert_eq!((image.width(), image.height()), (fine_w, fine_h), "pdftoppm's page size");
    let mut pixmap = Pixmap::new(width, height).unwrap();
    let n = u32::pow(samples, 2);
    for y in 0..height {
        for x in 0..width {
            let mut sum = [0u32; 3];
            for sy in 0..samples {
                for sx in 0..samples {
                    let rgba = image.get_pixel(x * samples + sx, y * samples + sy).0;
                    for c in 0..3 {
                        sum[c] += u32::from(if coverage { linear_coverage(rgba[c]) } else { rgba[c] });
                    }
                }
            }
            let [r, g, b] = sum.map(|s| ((s + n / 2) / n) as u8);
            pixmap.pixels_mut()[(y * width + x) as usize] =
                tiny_skia::ColorU8::from_rgba(r, g, b, 255).premultiply();
        }
    }
    pixmap
}

/// pdftoppm's Splash rasterizer anti-aliases with this many samples per pixel side.
pub const SPLASH_AA_SAMPLES: u32 = 4;

/// Renders `pdf` with pdftoppm at `width × height` pixels: its RGB bytes, row by row.
fn pdftoppm_rgb(pdf: &[u8], width: u32, height: u32, dir: &Path) -> Vec<[u8; 3]> {
    let input = dir.join("figure.pdf");
    std::fs::write(&input, pdf).unwrap();
    let prefix = dir.join("page");
    let status = Command::new("pdftoppm")
        .args(["-png", "-singlefile", "-scale-to-x", &width.to_string(), "-scale-to-y", &height.to_string()])
        .arg(&input)
        .arg(&prefix)
        .status()
        .expect("pdftoppm runs");
    assert!(status.success(), "pdftoppm failed on the PDF");
    let image = image::open(prefix.with_extension("png")).expect("pdftoppm wrote a PNG").to_rgba8();
    assert_eq!((image.width(), image.height()), (width, height), "pdftoppm's page size");
    image.pixels().map(|p| [p.0[0], p.0[1], p.0[2]]).collect()
}

/// The coverage (as alpha) of a black-on-white PDF at `samples` times
/// `width × height`, averaged down, with Splash's edge bias undone.
///
/// Splash covers one anti-aliasing sample too many past every right and bottom
/// edge (its spans include their last sample: see
/// `vector_output::pdftoppm_covers_one_sample_past_right_and_bottom_edges`),
/// so it draws the shape grown by a quarter of its pixel to the right and
/// down. `shifted` is the same page moved up and left by that quarter pixel,
/// whose left and top edges are grown instead; per fine pixel the smaller
/// coverage of the two is the shape's own, at every edge.
pub fn pdf_coverage(pdf: &[u8], shifted: &[u8], width: u32, height: u32, samples: u32, dir: &Path) -> Pixmap {
    let (fine_w, fine_h) = (width * samples, height * samples);
    let (a, b) = (pdftoppm_rgb(pdf, fine_w, fine_h, dir), pdftoppm_rgb(shifted, fine_w, fine_h, dir));
    let mut pixmap = Pixmap::new(width, height).unwrap();
    let n = u32::pow(samples, 2);
    for y in 0..height {
        for x in 0..width {
            let mut sum = 0u32;
            for sy in 0..samples {
                for sx in 0..samples {
                    let i = ((y * samples + sy) * fine_w + x * samples + sx) as usize;
                    // Darkness is coverage: the lighter of the two is the smaller coverage.
                    sum += u32::from(255 - linear_coverage(a[i][0].max(b[i][0])));
                }
            }
            let alpha = ((sum + n / 2) / n) as u8;
            pixmap.pixels_mut()[(y * width + x) as usize] =
                tiny_skia::ColorU8::from_rgba(0, 0, 0, alpha).premultiply();
        }
    }
    pixmap
}

/// How a rasterized figure agrees with the z-buffer's image.
#[derive(Debug, Clone, Copy)]
pub struct Agreement {
    /// Intersection over union of the silhouettes, weighted by coverage (alpha
    /// over a transparent background): Σ min(a, b) / Σ max(a, b). On
    /// anti-aliased images this counts a half-covered edge pixel as half, so
    /// two renderers' ±1/16 coverage rounding does not flip whole pixels in
    /// and out as a threshold at ½ would.
    pub iou: f64,
    /// Mean absolute channel difference (RGB, 0..255) outside the edge band.
    pub mean_delta: f64,
    /// Pixels compared (outside the band).
    pub compared: usize,
}

impl Agreement {
    /// The bar: IoU ≥ 0.995 and mean channel delta ≤ 2.
    pub fn passes(&self) -> bool {
        self.iou >= 0.995 && self.mean_delta <= 2.0
    }
}

/// Color jump between neighbours (any channel) that marks an edge pixel.
const EDGE_JUMP: u8 = 16;

/// Pixels that differ from one of their eight neighbours by more than
/// [`EDGE_JUMP`] in some channel: the pixels on either side of every edge.
fn edges(image: &Pixmap) -> Vec<bool> {
    let (w, h) = (image.width() as i64, image.height() as i64);
    let pixels = image.pixels();
    let at = |x: i64, y: i64| pixels[(y * w + x) as usize];
    let mut out = vec![false; pixels.len()];
    for y in 0..h {
        for x in 0..w {
            let p = at(x, y);
            'around: for dy in -1..=1 {
                for dx in -1..=1 {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx < 0 || ny < 0 || nx >= w || ny >= h {
                        continue;
                    }
                    let q = at(nx, ny);
                    let jump = [
                        p.red().abs_diff(q.red()),
                        p.green().abs_diff(q.green()),
                        p.blue().abs_diff(q.blue()),
                    ];
                    if jump.iter().any(|&d| d > EDGE_JUMP) {
                        out[(y * w + x) as usize] = true;
                        break 'around;
                    }
                }
            }
        }
    }
    out
}

/// Compares a candidate with the reference: `*_clear` are renders over a
/// transparent background (for the silhouettes), the others over the figure's
/// own opaque background (for colors).
pub fn agreement(
    reference: &Pixmap,
    candidate: &Pixmap,
    reference_clear: &Pixmap,
    candidate_clear: &Pixmap,
) -> Agreement {
    assert_eq!((reference.width(), reference.height()), (candidate.width(), candidate.height()));
    let (mut both, mut either) = (0u64, 0u64);
    for (r, c) in reference_clear.pixels().iter().zip(candidate_clear.pixels()) {
        both += u64::from(r.alpha().min(c.alpha()));
        either += u64::from(r.alpha().max(c.alpha()));
    }
    let iou = if either == 0 { 1.0 } else { both as f64 / either as f64 };
    let band: Vec<bool> = edges(reference).into_iter().zip(edges(candidate)).map(|(a, b)| a || b).collect();
    let (mut sum, mut compared) = (0u64, 0usize);
    for ((r, c), in_band) in reference.pixels().iter().zip(candidate.pixels()).zip(band) {
        if in_band {
            continue;
        }
        sum += u64::from(r.red().abs_diff(c.red()))
            + u64::from(r.green().abs_diff(c.green()))
            + u64::from(r.blue().abs_diff(c.blue()));
        compared += 1;
    }
    let mean_delta = if compared == 0 { 0.0 } else { sum as f64 / (3 * compared) as f64 };
    Agreement { iou, mean_delta, compared }
}

/// Both writers' bytes for a figure.
pub fn both_formats(figure: &Figure) -> (String, Vec<u8>) {
    (to_svg(figure), to_pdf(figure))
}

/// Writes `images` side by side into `$GIMBAL_VECTOR_DUMP/name.png` when that
/// variable is set (for looking at a comparison; tests never need it).
pub fn dump(name: &str, images: &[&Pixmap]) {
    let Ok(dir) = std::env::var("GIMBAL_VECTOR_DUMP") else { return };
    let width: u32 = images.iter().map(|p| p.width()).sum();
    let height = images.iter().map(|p| p.height()).max().unwrap_or(1);
    let mut sheet = Pixmap::new(width, height).unwrap();
    let mut x = 0;
    for image in images {
        sheet.draw_pixmap(x, 0, image.as_ref(), &Default::default(), tiny_skia::Transform::identity(), None);
        x += image.width() as i32;
    }
    std::fs::create_dir_all(&dir).unwrap();
    sheet.save_png(Path::new(&dir).join(format!("{name}.png"))).unwrap();
}

/// Where two silhouettes (alpha ≥ ½) differ: red only in `reference`, blue only in `candidate`, grey in both.
pub fn silhouette_diff(reference: &Pixmap, candidate: &Pixmap) -> Pixmap {
    let mut out = Pixmap::new(reference.width(), reference.height()).unwrap();
    for ((o, r), c) in out.pixels_mut().iter_mut().zip(reference.pixels()).zip(candidate.pixels()) {
        let rgb = match (r.alpha() >= 128, c.alpha() >= 128) {
            (true, false) => [255, 0, 0],
            (false, true) => [0, 0, 255],
            (true, true) => [200, 200, 200],
            (false, false) => [255, 255, 255],
        };
        *o = tiny_skia::ColorU8::from_rgba(rgb[0], rgb[1], rgb[2], 255).premultiply();
    }
    out
}
