//! Rasterizing gimbal's vector figures with independent renderers (resvg for
//! SVG, poppler's pdftoppm for PDF) and comparing them with its z-buffer.

#![allow(dead_code)]

use std::path::Path;
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use gimbal::raster::{Background, Frame, Settings, Ssaa, render};
use gimbal::vector::{Figure, Paint, Shape, pdf::to_pdf, svg::to_svg};
use glam::DVec2;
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

/// pdftoppm's Splash rasterizer anti-aliases with this many samples per pixel side.
pub const SPLASH_AA_SAMPLES: u32 = 4;

/// Poppler's Splash rasterizer raises a partly covered pixel's anti-aliasing
/// coverage to this power (`splashAAGamma`): a black fill covering 12 of a
/// white pixel's 16 sub-cells comes out 255 − 0.75^1.5·255 = 89, not 64.
const SPLASH_AA_GAMMA: f64 = 1.5;

/// The gray pdftoppm writes for a black fill covering `count` of a white
/// pixel's 16 sub-cells.
fn splash_gray(count: u32) -> u8 {
    let fraction = f64::from(count) / f64::from(SPLASH_AA_SAMPLES * SPLASH_AA_SAMPLES);
    255 - (libm::pow(fraction, SPLASH_AA_GAMMA) * 255.0).round() as u8
}

/// How many of its 16 sub-cells a pdftoppm pixel of one black fill on white
/// covers. Every such pixel is one of Splash's 17 levels; any other gray
/// means the page was not what this reading assumes, and panics.
pub fn splash_count(gray: u8) -> u32 {
    static COUNTS: OnceLock<[Option<u8>; 256]> = OnceLock::new();
    let counts = COUNTS.get_or_init(|| {
        let mut counts = [None; 256];
        for count in 0..=SPLASH_AA_SAMPLES * SPLASH_AA_SAMPLES {
            counts[usize::from(splash_gray(count))] = Some(count as u8);
        }
        counts
    });
    let count = counts[usize::from(gray)];
    u32::from(count.unwrap_or_else(|| panic!("gray {gray} is none of Splash's 17 anti-aliasing levels")))
}

/// Runs pdftoppm on `pdf` with `args` and returns the image it writes to
/// stdout (PPM or PGM, `channels` per pixel), checked to be `width × height`.
fn pdftoppm(pdf: &[u8], args: &[String], width: u32, height: u32, channels: usize, dir: &Path) -> Vec<u8> {
    let input = tempfile::Builder::new().suffix(".pdf").tempfile_in(dir).unwrap();
    std::fs::write(input.path(), pdf).unwrap();
    let out = Command::new("pdftoppm")
        .arg("-singlefile")
        .args(args)
        .arg(input.path())
        .output()
        .expect("pdftoppm runs");
    assert!(out.status.success(), "pdftoppm failed: {}", String::from_utf8_lossy(&out.stderr));
    let magic = if channels == 1 { "P5" } else { "P6" };
    let header = format!("{magic}\n{width} {height}\n255\n");
    assert!(out.stdout.starts_with(header.as_bytes()), "pdftoppm's image is not {width} × {height}");
    let body = out.stdout[header.len()..].to_vec();
    assert_eq!(body.len(), width as usize * height as usize * channels, "pdftoppm's image size");
    body
}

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
    let (fine_w, fine_h) = (width * samples, height * samples);
    let args = ["-scale-to-x".to_string(), fine_w.to_string(), "-scale-to-y".to_string(), fine_h.to_string()];
    let rgb = pdftoppm(pdf, &args, fine_w, fine_h, 3, dir);
    let mut pixmap = Pixmap::new(width, height).unwrap();
    let n = u32::pow(samples, 2);
    for y in 0..height {
        for x in 0..width {
            let mut sum = [0u32; 3];
            for sy in 0..samples {
                for sx in 0..samples {
                    let i = (((y * samples + sy) * fine_w + x * samples + sx) * 3) as usize;
                    for c in 0..3 {
                        sum[c] += u32::from(if coverage { linear_coverage(rgb[i + c]) } else { rgb[i + c] });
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

/// A rectangle of an image's pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Window {
    /// Left column.
    pub x: u32,
    /// Top row.
    pub y: u32,
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
}

/// The fine renders of a silhouette aim at this many pixels along the longer
/// side of its window (see [`Window::fine_factor`]; a window over 256 pixels
/// gets twice its size, one under 8 pixels 64 times).
pub const FINE_SIDE: u32 = 512;

impl Window {
    /// The whole `width × height` image.
    pub fn whole(width: u32, height: u32) -> Self {
        Self { x: 0, y: 0, width, height }
    }

    /// The pixels that `outline` (pixel coordinates) and the nonzero alpha of
    /// `reference` touch, grown by a pixel on every side and kept inside the
    /// image; `None` when both are empty.
    pub fn around(outline: &[Vec<DVec2>], reference: &Pixmap) -> Option<Self> {
        let (w, h) = (reference.width(), reference.height());
        let (mut x0, mut y0, mut x1, mut y1) = (i64::MAX, i64::MAX, i64::MIN, i64::MIN);
        let mut add = |x: i64, y: i64, right: i64, bottom: i64| {
            (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(right), y1.max(bottom));
        };
        for p in outline.iter().flatten() {
            add(p.x.floor() as i64, p.y.floor() as i64, p.x.ceil() as i64, p.y.ceil() as i64);
        }
        for (i, pixel) in reference.pixels().iter().enumerate() {
            if pixel.alpha() > 0 {
                let (x, y) = ((i as u32 % w) as i64, (i as u32 / w) as i64);
                add(x, y, x + 1, y + 1);
            }
        }
        if x0 > x1 {
            return None;
        }
        let (x0, y0) = ((x0 - 1).max(0) as u32, (y0 - 1).max(0) as u32);
        let (x1, y1) = ((x1 + 1).min(i64::from(w)) as u32, (y1 + 1).min(i64::from(h)) as u32);
        Some(Self { x: x0, y: y0, width: x1 - x0, height: y1 - y0 })
    }

    /// How many times the image's resolution the window's silhouette is
    /// rendered at: [`FINE_SIDE`] over its longer side, 2 to 64. A shape's
    /// sampling error is its perimeter times the sample spacing, its IoU's
    /// share of it that over its area, so a spacing in proportion to the
    /// shape's size gives a 2-pixel mark the same relative accuracy as a
    /// 500-pixel figure.
    pub fn fine_factor(&self) -> u32 {
        (FINE_SIDE / self.width.max(self.height)).clamp(2, 64)
    }

    /// Pixel `i` of the window (row by row) as `(x, y)` in the image.
    fn pixel(&self, i: usize) -> (u32, u32) {
        (self.x + i as u32 % self.width, self.y + i as u32 / self.width)
    }

    /// `fine` (the window at `factor` times the resolution, row by row) averaged down to the window's pixels.
    fn box_down(&self, fine: impl Fn(usize) -> f64, factor: u32) -> Vec<f64> {
        let fine_width = (self.width * factor) as usize;
        let n = f64::from(factor * factor);
        (0..(self.width * self.height) as usize)
            .map(|i| {
                let (x, y) =
                    ((i as u32 % self.width * factor) as usize, (i as u32 / self.width * factor) as usize);
                let mut sum = 0.0;
                for fy in y..y + factor as usize {
                    for fx in x..x + factor as usize {
                        sum += fine(fy * fine_width + fx);
                    }
                }
                sum / n
            })
            .collect()
    }
}

/// The coverage (0..1) of `frame`'s surfaces in each pixel of `window`, row
/// by row: the frame (its 16-sample z-buffer, over a transparent page)
/// rendered at `factor` times the resolution over the window, whose alpha
/// is averaged down. The window is cut out by the projection, so the fine
/// image is only as large as the window.
pub fn zbuffer_coverage(frame: &Frame, window: Window, factor: u32) -> Vec<f64> {
    let (w, h) = (frame.settings.width as f32, frame.settings.height as f32);
    // The window's NDC centre and half-size (y up in NDC, down in pixels).
    let (sx, sy) = (window.width as f32 / w, window.height as f32 / h);
    let cx = -1.0 + (2.0 * window.x as f32 + window.width as f32) / w;
    let cy = 1.0 - (2.0 * window.y as f32 + window.height as f32) / h;
    let to_window = glam::Mat4::from_cols(
        glam::Vec4::new(1.0 / sx, 0.0, 0.0, 0.0),
        glam::Vec4::new(0.0, 1.0 / sy, 0.0, 0.0),
        glam::Vec4::Z,
        glam::Vec4::new(-cx / sx, -cy / sy, 0.0, 1.0),
    );
    let fine = Frame {
        projection: to_window * frame.projection,
        settings: Settings {
            width: window.width * factor,
            height: window.height * factor,
            ssaa: Ssaa::X16,
            background: Background::Transparent,
            ..frame.settings
        },
        ..frame.clone()
    };
    let image = render(&fine).unwrap().color;
    let pixels = image.pixels();
    window.box_down(|i| f64::from(pixels[i].alpha()) / 255.0, factor)
}

/// pdftoppm's coverage (0..1) of the region `outline` (closed contours,
/// non-zero rule, on a `width × height` page) in each pixel of `window`,
/// row by row, at `factor` times the resolution averaged down.
///
/// Splash covers every sub-cell an edge touches (its spans run from the floor
/// of the edge's leftmost x in a sub-row to the floor of its rightmost, both
/// included), so a filled region comes out grown by up to a sub-cell along
/// every edge, and its complement (the page with the region cut out) grown
/// just as much, which is the region shrunk. A sub-cell the edge crosses is
/// covered in both renders, one wholly inside the region only in the first,
/// one wholly outside only in the second, so (region + 1 − complement) / 2
/// counts the crossed ones as half: within half a sub-cell of the edge's
/// true position along every edge, whichever way it faces (see
/// `pdf_coverage::the_correction_gives_exact_areas_within_half_a_sub_cell`).
/// An edge exactly on a sub-cell boundary is the exception: the sub-cell
/// right of or below it counts as touched too, which moves the edge half a
/// sub-cell right or down, within the same bound (`pdf_coverage::`'s square
/// on the grid; turning the pages half round and averaging would move it
/// back, but changed no scene's IoU in the fourth decimal). Each page is one
/// fill, so every pixel is one of Splash's 17 levels and read back exactly
/// ([`splash_count`]).
pub fn pdf_coverage(
    outline: &[Vec<DVec2>],
    width: u32,
    height: u32,
    window: Window,
    factor: u32,
    dir: &Path,
) -> Vec<f64> {
    let black = Paint { rgb: [0; 3], alpha: 255 };
    let page = |contours: Vec<Vec<DVec2>>| Figure {
        width,
        height,
        background: Some(Paint { rgb: [255; 3], alpha: 255 }),
        shapes: vec![Shape::Fill { paint: black, contours }],
    };
    let outline = without_stroke_adjustment(outline);
    let region = to_pdf(&page(outline.clone()));
    let complement = to_pdf(&page(complement_contours(&outline, width, height)));
    let (fine_w, fine_h) = (window.width * factor, window.height * factor);
    let args: Vec<String> = [
        "-gray",
        "-r",
        &(72 * factor).to_string(),
        "-x",
        &(window.x * factor).to_string(),
        "-y",
        &(window.y * factor).to_string(),
        "-W",
        &fine_w.to_string(),
        "-H",
        &fine_h.to_string(),
    ]
    .map(String::from)
    .to_vec();
    let (inside, outside) = rayon::join(
        || pdftoppm(&region, &args, fine_w, fine_h, 1, dir),
        || pdftoppm(&complement, &args, fine_w, fine_h, 1, dir),
    );
    let cells = f64::from(SPLASH_AA_SAMPLES * SPLASH_AA_SAMPLES);
    let fine: Vec<f64> = inside
        .iter()
        .zip(&outside)
        .enumerate()
        .map(|(i, (&a, &b))| {
            let (a, b) = (splash_count(a), splash_count(b));
            // Every sub-cell is touched by the region or by its complement.
            let (x, y) = (i as u32 % fine_w, i as u32 / fine_w);
            assert!(a + b >= 16, "fine pixel ({x}, {y}) of {fine_w} × {fine_h}: {a} + {b} sub-cells of 16");
            (f64::from(a) + cells - f64::from(b)) / (2.0 * cells)
        })
        .collect();
    window.box_down(|i| fine[i], factor)
}

/// `outline` with the midpoint of each contour's first side added: the same
/// region, but no longer a lone four-cornered path, which Splash would snap to
/// whole pixels (`Splash::fillWithPattern` gives such a fill stroke-adjustment
/// hints, as Acrobat does; see `pdf_coverage::pdftoppm_covers_every_sub_cell_an_edge_touches`).
pub fn without_stroke_adjustment(outline: &[Vec<DVec2>]) -> Vec<Vec<DVec2>> {
    outline
        .iter()
        .map(|contour| match contour.as_slice() {
            [first, second, ..] => {
                let mut out = vec![*first, (*first + *second) / 2.0];
                out.extend_from_slice(&contour[1..]);
                out
            }
            _ => contour.clone(),
        })
        .collect()
}

/// The page (grown by 2 pixels) with `outline` cut out: a rectangle wound
/// against the outline's own turn, then the outline, under the non-zero rule.
fn complement_contours(outline: &[Vec<DVec2>], width: u32, height: u32) -> Vec<Vec<DVec2>> {
    let signed_area = |c: &[DVec2]| -> f64 {
        c.iter().zip(c.iter().cycle().skip(1)).map(|(p, q)| p.perp_dot(*q)).sum::<f64>() / 2.0
    };
    let turn: f64 = outline.iter().map(|c| signed_area(c)).sum();
    let (w, h) = (f64::from(width) + 2.0, f64::from(height) + 2.0);
    let mut page = vec![DVec2::new(-2.0, -2.0), DVec2::new(w, -2.0), DVec2::new(w, h), DVec2::new(-2.0, h)];
    if (signed_area(&page) > 0.0) == (turn > 0.0) {
        page.reverse();
    }
    std::iter::once(page).chain(outline.iter().cloned()).collect()
}

/// Intersection over union of two coverages: Σ min / Σ max (1 when both are empty).
pub fn coverage_iou(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let (both, either) =
        a.iter().zip(b).fold((0.0, 0.0), |(both, either), (p, q)| (both + p.min(*q), either + p.max(*q)));
    if either == 0.0 { 1.0 } else { both / either }
}

/// A coverage over `window` as the alpha of an image the size of `like` (black).
pub fn coverage_image(coverage: &[f64], window: Window, like: &Pixmap) -> Pixmap {
    let mut image = Pixmap::new(like.width(), like.height()).unwrap();
    for (i, c) in coverage.iter().enumerate() {
        let (x, y) = window.pixel(i);
        let alpha = (c.clamp(0.0, 1.0) * 255.0).round() as u8;
        image.pixels_mut()[(y * like.width() + x) as usize] =
            tiny_skia::ColorU8::from_rgba(0, 0, 0, alpha).premultiply();
    }
    image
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
    /// The issue's bar: IoU ≥ 0.995 and mean channel delta ≤ 2.
    pub fn passes(&self) -> bool {
        self.iou >= 0.995 && self.mean_delta <= 2.0
    }
}

/// Color jump between neighbours (any channel) that marks an edge pixel.
const EDGE_JUMP: u8 = 16;

/// Pixels that differ from one of their eight neighbours by more than
/// [`EDGE_JUMP`] in some channel: the pixels on either side of every edge.
fn edges(image: &Pixmap) -> Vec<bool> {
    let (w, h) = (image.width() as usize, image.height() as usize);
    let rgb: Vec<[u8; 3]> = image.pixels().iter().map(|p| [p.red(), p.green(), p.blue()]).collect();
    let jump = |a: [u8; 3], b: [u8; 3]| (0..3).any(|c| a[c].abs_diff(b[c]) > EDGE_JUMP);
    let mut out = vec![false; w * h];
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            // Each pair of neighbours once: the right one and the three below.
            let right = (x + 1 < w).then_some(i + 1);
            let below = (y + 1 < h)
                .then(|| [(x > 0).then(|| i + w - 1), Some(i + w), (x + 1 < w).then(|| i + w + 1)]);
            for j in std::iter::once(right).chain(below.into_iter().flatten()).flatten() {
                if jump(rgb[i], rgb[j]) {
                    out[i] = true;
                    out[j] = true;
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
    let alpha =
        |image: &Pixmap| -> Vec<f64> { image.pixels().iter().map(|p| f64::from(p.alpha())).collect() };
    agreement_with_iou(reference, candidate, coverage_iou(&alpha(reference_clear), &alpha(candidate_clear)))
}

/// The colors of `candidate` against `reference` (mean channel difference
/// outside the edge band), with a silhouette IoU measured elsewhere.
pub fn agreement_with_iou(reference: &Pixmap, candidate: &Pixmap, iou: f64) -> Agreement {
    assert_eq!((reference.width(), reference.height()), (candidate.width(), candidate.height()));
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
