//! A PDF figure's labels are real text in an embedded subset of the PNG's own
//! faces: checked with poppler's own tools (pdffonts, pdftotext, pdftoppm).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::vector_support::{have_pdftoppm, rasterize_pdf};
use gimbal::passes::Options;
use gimbal::raster::Settings;
use gimbal::scene::Scene;
use gimbal::vector::{Contour, Figure, Paint, Segment, Shape, draw_scene, pdf::to_pdf};
use glam::DVec2;

/// `gimbal figure NAME -o DIR/NAME.pdf` on `threads` rayon threads: the file's bytes.
fn figure_pdf_on(name: &str, dir: &Path, threads: usize) -> Vec<u8> {
    let path = dir.join(format!("{name}.pdf"));
    let out = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["figure", name, "-o", path.to_str().unwrap()])
        .env("RAYON_NUM_THREADS", threads.to_string())
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read(&path).unwrap()
}

/// `gimbal figure NAME -o DIR/NAME.pdf`: the file's bytes.
fn figure_pdf(name: &str, dir: &Path) -> Vec<u8> {
    figure_pdf_on(name, dir, 2)
}

/// A poppler tool's standard output for the file at `path` (`after`: arguments that follow it).
fn poppler(tool: &str, after: &[&str], path: &Path) -> String {
    let out =
        Command::new(tool).arg(path).args(after).output().unwrap_or_else(|e| panic!("{tool} runs: {e}"));
    assert!(out.status.success(), "{tool}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn rotation_2d(dir: &Path) -> PathBuf {
    figure_pdf("rotation_2d", dir);
    dir.join("rotation_2d.pdf")
}

#[test]
fn pdffonts_lists_both_faces_as_embedded_subsets_with_unicode_maps() {
    if !have_pdftoppm() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let listing = poppler("pdffonts", &[], &rotation_2d(dir.path()));
    // name, type (three words), encoding, emb, sub, uni, object number, generation.
    let mut faces: Vec<String> = Vec::new();
    for line in listing.lines().skip(2) {
        let columns: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(columns.len(), 10, "{listing}");
        assert_eq!(columns[1..8], ["CID", "Type", "0C", "Identity-H", "yes", "yes", "yes"], "{listing}");
        let (tag, face) = columns[0].split_once('+').unwrap_or_else(|| panic!("a subset tag: {listing}"));
        assert!(tag.len() == 6 && tag.bytes().all(|b| b.is_ascii_uppercase()), "{listing}");
        faces.push(face.to_string());
    }
    faces.sort();
    // The formulas' math face and the caption's text face, each once.
    assert_eq!(faces, ["NewCM10-Regular", "NewCMMath-Regular"], "{listing}");
}

#[test]
fn pdftotext_gives_every_labels_source_text() {
    if !have_pdftoppm() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let text = poppler("pdftotext", &["-"], &rotation_2d(dir.path()));
    // Each label and the caption of assets/scenes/figures/rotation_2d.toml, as written there.
    for source in [
        r"$\theta$",
        r"$\varphi$",
        r"$\mathbf{p}'$",
        r"$\mathbf{p} = (p_x, p_y)$",
        r"$r = |\mathbf{p}| = |\mathbf{p}'|$",
        "$x$",
        "$y$",
        r"$p'_x = p_x \cos\varphi - p_y \sin\varphi$,  $p'_y = p_y \cos\varphi + p_x \sin\varphi$",
    ] {
        assert!(text.lines().any(|l| l == source), "{source:?} in {text:?}");
    }
}

/// Each embedded font program's length (`/Subtype /CIDFontType0C` streams).
fn program_lengths(pdf: &[u8]) -> Vec<usize> {
    let text = String::from_utf8_lossy(pdf);
    let mut lengths = Vec::new();
    for (at, _) in text.match_indices("/Subtype /CIDFontType0C") {
        // The stream dictionary: from its `<<` to the program's `stream`.
        let start = text[..at].rfind("<<").unwrap();
        let dict = &text[start..at + text[at..].find("stream").unwrap()];
        let length = dict.split("/Length ").nth(1).unwrap().split_whitespace().next().unwrap();
        lengths.push(length.parse().unwrap());
    }
    lengths
}

/// The length of the CFF table of the bundled face named `name`.
fn full_cff_length(name: &str) -> usize {
    for bytes in typst_assets::fonts() {
        let Ok(face) = ttf_parser::Face::parse(bytes, 0) else { continue };
        let mut names =
            face.names().into_iter().filter(|n| n.name_id == ttf_parser::name_id::POST_SCRIPT_NAME);
        if names.find_map(|n| n.to_string()).as_deref() == Some(name) {
            return face.raw_face().table(ttf_parser::Tag::from_bytes(b"CFF ")).unwrap().len();
        }
    }
    panic!("{name} is bundled");
}

#[test]
fn the_embedded_fonts_are_real_subsets_and_the_file_shrinks() {
    let dir = tempfile::tempdir().unwrap();
    let pdf = figure_pdf("rotation_2d", dir.path());
    let lengths = program_lengths(&pdf);
    assert_eq!(lengths.len(), 2, "two faces embedded");
    let smallest_full = full_cff_length("NewCM10-Regular").min(full_cff_length("NewCMMath-Regular"));
    for length in &lengths {
        // About 30 glyphs of faces with thousands: a few KB of a few hundred.
        assert!(*length > 0 && *length * 20 < smallest_full, "{length} bytes of a {smallest_full}-byte face");
    }
    // The outlines were 55 KB of path operators; the text with both subsets is far smaller.
    assert!(pdf.len() < 30_000, "{} bytes", pdf.len());
}

#[test]
fn the_unicode_map_sends_math_letters_back_to_their_characters() {
    let dir = tempfile::tempdir().unwrap();
    let pdf = String::from_utf8_lossy(&figure_pdf("rotation_2d", dir.path())).into_owned();
    // Mathematical italic small theta U+1D703 and x U+1D465, as UTF-16 surrogate pairs.
    for utf16 in ["<D835DF03>", "<D835DC65>"] {
        assert!(pdf.contains(utf16), "{utf16} in the ToUnicode CMap");
    }
}

#[test]
fn the_same_figure_gives_the_same_bytes_in_any_process_with_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let (one, two) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let first = figure_pdf_on("seven_steps", dir.path(), 1);
    assert_eq!(first, figure_pdf_on("seven_steps", one.path(), 4));
    assert_eq!(first, figure_pdf_on("seven_steps", two.path(), 1));
    assert!(String::from_utf8_lossy(&first).contains("/CIDFontType0C"));
}

/// The figure's texts alone, black and opaque on a white page, without halos;
/// with `as_outlines` every text's glyphs dropped, so the PDF draws their outlines.
fn texts_only(figure: &Figure, as_outlines: bool) -> Figure {
    let black = Paint { rgb: [0; 3], alpha: 255 };
    let shapes = figure
        .shapes
        .iter()
        .filter_map(|shape| match shape.clone() {
            Shape::Text { source, outlines, glyphs, rules, .. } => {
                let glyphs = if as_outlines { Vec::new() } else { glyphs };
                Some(Shape::Text { source, paint: black, halo: None, outlines, glyphs, rules })
            }
            _ => None,
        })
        .collect();
    Figure { shapes, background: Some(Paint { rgb: [255; 3], alpha: 255 }), ..figure.clone() }
}

/// A text's outline box in pixels, `margin` wider on every side: (left, top, right, bottom).
fn text_box(outlines: &[Contour], margin: f64) -> [f64; 4] {
    let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for contour in outlines {
        let mut points = vec![contour.start];
        for s in &contour.segments {
            match *s {
                Segment::Line(p) => points.push(p),
                Segment::Quad(c, p) => points.extend([c, p]),
                Segment::Cubic(c1, c2, p) => points.extend([c1, c2, p]),
            }
        }
        for p in points {
            b = [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)];
        }
    }
    [b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin]
}

/// The ink (darkness summed) inside `b` and its centroid.
fn ink_and_centroid(image: &tiny_skia::Pixmap, b: [f64; 4]) -> (f64, DVec2) {
    let (mut ink, mut moment) = (0.0, DVec2::ZERO);
    for y in (b[1].max(0.0) as u32)..(b[3].ceil() as u32).min(image.height()) {
        for x in (b[0].max(0.0) as u32)..(b[2].ceil() as u32).min(image.width()) {
            let darkness = f64::from(255 - image.pixel(x, y).unwrap().red());
            ink += darkness;
            moment += DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5) * darkness;
        }
    }
    (ink, moment / ink)
}

/// The font text lands where the glyph outlines do: poppler draws each text
/// of a preset both ways, and each text's ink centroid and amount agree.
/// Wrong widths or pen positions would shift a text's later glyphs, and its
/// centroid with them. Splash puts a glyph's bitmap on its own pixel grid (a
/// whole pixel of the fine image, so up to 1/16 of a figure pixel per axis at
/// 16 samples), and its paths cover one sample past right and bottom edges:
/// the bound is what those two leave.
#[test]
fn font_text_draws_where_the_outlines_are() {
    if !have_pdftoppm() {
        return;
    }
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/figures/rotation_2d.toml");
    let mut scene = Scene::load(path).unwrap();
    scene.set_settings(Settings { width: 320, height: 180, ..*scene.settings() });
    let figure = draw_scene(&scene, 0, &Options::default()).unwrap();
    let (font, outline) = (to_pdf(&texts_only(&figure, false)), to_pdf(&texts_only(&figure, true)));
    assert!(font.len() * 2 < outline.len(), "{} vs {} bytes", font.len(), outline.len());
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (figure.width, figure.height);
    let a = rasterize_pdf(&font, w, h, 16, false, dir.path());
    let b = rasterize_pdf(&outline, w, h, 16, false, dir.path());
    let mut texts = 0;
    for shape in &figure.shapes {
        let Shape::Text { source, outlines, .. } = shape else { continue };
        let bounds = text_box(outlines, 2.0);
        let ((ink_a, at_a), (ink_b, at_b)) = (ink_and_centroid(&a, bounds), ink_and_centroid(&b, bounds));
        let shift = at_a.distance(at_b);
        eprintln!(
            "{source}: centroid {shift:.4} px apart ({:.4}), ink {:.4} of the outlines'",
            at_a - at_b,
            ink_a / ink_b
        );
        assert!(shift < 0.1, "{source}: font text {at_a} vs outlines {at_b}");
        assert!((ink_a / ink_b - 1.0).abs() < 0.1, "{source}: ink {ink_a} vs {ink_b}");
        texts += 1;
    }
    assert_eq!(texts, 8, "the preset's seven labels and its caption");
}
