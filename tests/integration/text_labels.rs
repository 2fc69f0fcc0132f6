//! Text in scenes: labels land at their projected points, hidden ones vanish or
//! dim, every notation of the docs renders, unsupported ones are errors with
//! their place, and the bytes do not depend on the thread count.

use gimbal::scene::Scene;
use gimbal::text::{FaceId, Node, TextError, parse, set};
use tiny_skia::Pixmap;

/// A 200×200 orthographic view of the square −1..1 seen down −Z: 100 pixels per unit,
/// world (x, y) at pixel (100 + 100x, 100 − 100y). One point is 200/540 pixels.
const ORTHO_HEADER: &str = r##"
[output]
size = [200, 200]
background = "#ffffff"
ssaa = 1
[camera]
eye = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
ortho = 2.0
"##;

fn scene(body: &str) -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/text_test.toml");
    Scene::parse(&path, &format!("{ORTHO_HEADER}{body}")).unwrap_or_else(|e| panic!("{e}"))
}

fn render(scene: &Scene, frame: u32) -> Pixmap {
    scene.render(frame).unwrap_or_else(|e| panic!("{e}")).color
}

/// The bounding box `(left, top, right, bottom)` of pixels darker than the white background.
fn ink_box(image: &Pixmap) -> Option<(u32, u32, u32, u32)> {
    let mut found: Option<(u32, u32, u32, u32)> = None;
    for y in 0..image.height() {
        for x in 0..image.width() {
            let p = image.pixel(x, y).unwrap();
            if p.red() < 250 {
                let b = found.get_or_insert((x, y, x, y));
                *b = (b.0.min(x), b.1.min(y), b.2.max(x), b.3.max(y));
            }
        }
    }
    found
}

#[test]
fn a_centred_label_covers_its_hand_projected_point() {
    // (0.5, 0.5, 0) projects to pixel (150, 50).
    let image =
        render(&scene("[[label]]\ntext = \"$x$\"\nat = [0.5, 0.5, 0.0]\nside = \"center\"\nsize = 54\n"), 0);
    let (left, top, right, bottom) = ink_box(&image).expect("the label drew nothing");
    let centre = ((left + right) as f32 / 2.0 + 0.5, (top + bottom) as f32 / 2.0 + 0.5);
    assert!((centre.0 - 150.0).abs() <= 2.0 && (centre.1 - 50.0).abs() <= 2.0, "ink centred at {centre:?}");
    // A 20-pixel-per-em x is some 10 pixels wide and 9 high, not a speck and not a line.
    assert!(
        (6..=16).contains(&(right - left)) && (5..=14).contains(&(bottom - top)),
        "{left} {top} {right} {bottom}"
    );
}

#[test]
fn a_label_right_of_its_point_starts_one_gap_right_of_it() {
    // Gap 4 points = 1.48 pixels: ink starts at x ≥ 150 + 1.48 (less a pixel of side bearing and anti-aliasing).
    let image =
        render(&scene("[[label]]\ntext = \"$x$\"\nat = [0.5, 0.5, 0.0]\nside = \"right\"\nsize = 54\n"), 0);
    let (left, top, _, bottom) = ink_box(&image).unwrap();
    assert!((150..=154).contains(&left), "ink starts at x = {left}");
    assert!(top < 50 && bottom > 50, "rows {top}..{bottom} straddle the anchor's row 50");
}

#[test]
fn a_label_in_an_objects_frame_moves_with_the_object() {
    // The group sits at x = −1, so its local (0.5, 0.5) is the world's (−0.5, 0.5): pixel (50, 50).
    let body = "[[object]]\nname = \"group\"\ntransform = [\"translate -1 0 0\"]\n\
                [[label]]\ntext = \"$x$\"\nat = [0.5, 0.5, 0.0]\nobject = \"group\"\nside = \"center\"\nsize = 54\n";
    let (left, top, right, bottom) = ink_box(&render(&scene(body), 0)).unwrap();
    let centre = ((left + right) as f32 / 2.0 + 0.5, (top + bottom) as f32 / 2.0 + 0.5);
    assert!((centre.0 - 50.0).abs() <= 2.0 && (centre.1 - 50.0).abs() <= 2.0, "ink centred at {centre:?}");
}

/// An unlit black cube (−0.5..0.5, in the view's middle).
const BLACK_CUBE: &str = "[[object]]\nname = \"box\"\nprimitive = \"cube\"\nshading = \"unlit\"\n\
                          color = \"#000000\"\ntransform = [\"scale 0.5\"]\n";

/// The black cube and one red label at `at` with `hidden`.
fn covered(at: &str, hidden: &str) -> String {
    format!(
        "{BLACK_CUBE}[[label]]\ntext = \"$p$\"\nat = {at}\nside = \"center\"\nsize = 54\ncolor = \"#ff0000\"\nhidden = \"{hidden}\"\n"
    )
}

/// The strongest red over the black cube (pixels without green: not the white background).
fn max_red(image: &Pixmap) -> u8 {
    image.pixels().iter().filter(|p| p.green() == 0).map(|p| p.red()).max().unwrap_or(0)
}

#[test]
fn a_label_behind_a_surface_is_removed_dimmed_or_shown_as_asked() {
    let bare = render(&scene(BLACK_CUBE), 0);
    let removed = render(&scene(&covered("[0.0, 0.0, -0.5]", "removed")), 0);
    let dimmed = render(&scene(&covered("[0.0, 0.0, -0.5]", "dimmed")), 0);
    let shown = render(&scene(&covered("[0.0, 0.0, -0.5]", "shown")), 0);
    assert_eq!(removed.data(), bare.data(), "a removed label behind the cube left pixels");
    assert_eq!(max_red(&shown), 255, "a shown label is drawn at full strength");
    // Dimmed: 30 % red over black, in linear light, is sRGB code 149.
    assert_eq!(max_red(&dimmed), gimbal::color::linear_to_srgb8(0.3));
    // On the front face (z = 0.5, in front of nothing) the label is drawn.
    let front = render(&scene(&covered("[0.0, 0.0, 0.5]", "removed")), 0);
    assert_eq!(max_red(&front), 255);
}

#[test]
fn a_label_at_the_border_is_moved_inside() {
    // x = 1 is the right border: the text would start there; it moves left so every pixel stays in.
    let image = render(
        &scene("[[label]]\ntext = \"right edge\"\nat = [1.0, 0.0, 0.0]\nside = \"right\"\nsize = 40\n"),
        0,
    );
    let (_, _, right, _) = ink_box(&image).expect("the label was dropped instead of moved");
    // Margin 6 points = 2.2 pixels: nothing in the last two columns.
    assert!(right <= 197, "ink reaches column {right}");
}

/// The glyph id of `ch` in the bundled face named `postscript`.
fn glyph_of(postscript: &str, ch: char) -> Option<u16> {
    typst_assets::fonts().find_map(|bytes| {
        let face = ttf_parser::Face::parse(bytes, 0).ok()?;
        let name = face
            .names()
            .into_iter()
            .filter(|n| n.name_id == ttf_parser::name_id::POST_SCRIPT_NAME)
            .find_map(|n| n.to_string())?;
        (name == postscript).then(|| face.glyph_index(ch).map(|g| g.0)).flatten()
    })
}

#[test]
fn every_supported_notation_renders_and_never_shows_a_backslash() {
    let mut sources: Vec<String> = [
        "$p'$",
        "$p''$",
        "$q^{-1}$",
        "$s_{x1}$",
        "$p_{uv}$",
        "$x_1^2$",
        "$\\vec{u}$",
        "$\\vec{AB}$",
        "$\\mathbf{u}$",
        "$\\mathbf{M}^{-1}$",
        "$\\sqrt{5}$",
        "$\\sqrt{\\frac{1}{2}}$",
        "$\\frac{3}{5}$",
        "$\\bar{x}$",
        "$\\mathrm{d}x$",
        "$\\text{if } x$",
        "$a\\,b\\;c\\quad d\\!e$",
        "$\\{x\\}$",
        "price \\$5",
        "Step 3: rotate about $y$ onto $z$",
        "$u = (\\frac{3}{5}, \\frac{4}{5})$",
        "$p_P = (2/5, 11/5)$",
        "$-1 + 2 = 1$",
        "$[a, b]$",
        "$|u|$",
        "$αβ$",
    ]
    .map(String::from)
    .to_vec();
    sources.extend(gimbal::text::symbols::GREEK_COMMANDS.iter().map(|g| format!("$\\{g}$")));
    sources.extend(gimbal::text::symbols::SYMBOL_COMMANDS.iter().map(|c| format!("$a \\{c} b$")));
    sources.extend(gimbal::text::symbols::FUNCTION_NAMES.iter().map(|f| format!("$\\{f} \\theta$")));
    let backslash = [
        (FaceId::Math, glyph_of("NewCMMath-Regular", '\\').unwrap()),
        (FaceId::Text, glyph_of("NewCM10-Regular", '\\').unwrap()),
    ];
    for source in &sources {
        let layout = set(source, 30.0).unwrap_or_else(|e| panic!("{source}: {e}"));
        assert!(!layout.glyphs.is_empty(), "{source} set no glyph");
        for glyph in &layout.glyphs {
            assert!(!backslash.contains(&(glyph.face, glyph.glyph)), "{source} drew a backslash");
        }
        let mut pixmap = Pixmap::new(400, 80).unwrap();
        let black = gimbal::color::LinearRgba::opaque(glam::Vec3::ZERO);
        gimbal::text::draw_layout(&mut pixmap, &layout, glam::Vec2::new(10.0, 50.0), black, 1.0).unwrap();
        assert!(pixmap.pixels().iter().any(|p| p.alpha() == 255), "{source} drew no solid pixel");
    }
}

#[test]
fn notation_is_set_as_tex_sets_it() {
    let math = |ch: char| glyph_of("NewCMMath-Regular", ch).unwrap();
    // A variable is math italic, a digit upright, \mathbf bold upright.
    assert_eq!(set("$x$", 20.0).unwrap().glyphs[0].glyph, math('\u{1D465}'));
    assert_eq!(set("$2$", 20.0).unwrap().glyphs[0].glyph, math('2'));
    assert_eq!(set("$\\mathbf{u}$", 20.0).unwrap().glyphs[0].glyph, math('\u{1D42E}'));
    assert_eq!(set("$\\phi$", 20.0).unwrap().glyphs[0].glyph, math('\u{1D719}'));
    // q^{-1}: the script is smaller and raised; s_{x1}: smaller and lowered.
    let sup = set("$q^{-1}$", 20.0).unwrap();
    assert!(sup.glyphs[1..].iter().all(|g| g.size < 20.0 && g.size > 10.0 && g.y > 3.0), "{:?}", sup.glyphs);
    let sub = set("$s_{x1}$", 20.0).unwrap();
    assert!(sub.glyphs[1..].iter().all(|g| g.size < 20.0 && g.y < -1.0), "{:?}", sub.glyphs);
    // 3/5: the numerator's baseline above the bar, the denominator's below it, the bar on the math axis.
    let fraction = set("$\\frac{3}{5}$", 20.0).unwrap();
    let bar = fraction.rules[0];
    assert!(bar.y > 3.0 && bar.y < 7.0, "bar at {}", bar.y);
    assert!(fraction.glyphs[0].y > bar.y + bar.height && fraction.glyphs[1].y + 5.0 < bar.y);
    // √5: a rule over the digit, starting after the sign.
    let root = set("$\\sqrt{5}$", 20.0).unwrap();
    assert_eq!(root.rules.len(), 1);
    assert!(root.rules[0].y > 12.0 && root.rules[0].x > 5.0);
    // Spacing: a relation gets thick spaces, so "a=b" is wider than "ab".
    assert!(set("$a=b$", 20.0).unwrap().width > set("$ab$", 20.0).unwrap().width + 2.0 * 20.0 * 5.0 / 18.0);
}

#[test]
fn an_unsupported_construct_is_an_error_naming_it_and_its_byte() {
    let cases: [(&str, &str, usize); 5] = [
        ("$a \\iint b$", "\\iint", 3),
        ("see $\\begin{matrix}$", "\\begin", 5),
        ("$a & b$", "&", 3),
        ("a \\alpha outside", "\\alpha", 2),
        ("$x \\\\ y$", "\\\\", 3),
    ];
    for (source, construct, position) in cases {
        match parse(source) {
            Err(TextError::Unsupported { construct: c, position: p }) => {
                assert_eq!((c.as_str(), p), (construct, position), "{source}")
            }
            other => panic!("{source}: {other:?}"),
        }
    }
    assert!(matches!(parse("$x"), Err(TextError::Malformed { position: 0, .. })));
    assert!(matches!(parse("$x^$"), Err(TextError::Malformed { position: 2, .. })));
}

#[test]
fn a_scene_with_bad_notation_names_the_file_line_and_byte() {
    let path = std::path::Path::new("figure.toml");
    let error =
        Scene::parse(path, "[[label]]\nat = [0, 0, 0]\ntext = \"$\\\\iint$\"\n").unwrap_err().to_string();
    assert!(error.starts_with("figure.toml:3:8:"), "{error}");
    assert!(error.contains("unsupported `\\iint` at byte 1"), "{error}");
    for (body, expected) in [
        ("[[label]]\nat = [0, 0, 0]\ntext = \"a\"\nside = \"up\"\n", "unknown side `up`"),
        ("[[axes]]\nlabels = [\"a\", \"b\", \"c\", \"d\"]\n", "needs 2 or 3 names"),
        ("[[caption]]\ntext = \"t\"\nposition = \"middle\"\n", "unknown position `middle`"),
        (
            "[legend]\nposition = \"top\"\n[[legend.entry]]\ncolor = \"#000000\"\ntext = \"a\"\n",
            "goes in a corner",
        ),
        ("[[label]]\nat = [0, 0, 0]\ntext = \"a\"\nsize = 0\n", "text size"),
        (
            "[animation]\nframes = 2\n[[animation.caption]]\nframe = 1\ntext = \"a\"\n[[animation.caption]]\nframe = 1\ntext = \"b\"\n",
            "must increase",
        ),
        ("[animation]\nframes = 2\n[[animation.caption]]\nframe = 2\ntext = \"a\"\n", "past the last frame"),
    ] {
        let error = Scene::parse(path, body).unwrap_err().to_string();
        assert!(error.starts_with("figure.toml:") && error.contains(expected), "{body}: {error}");
    }
}

#[test]
fn a_step_caption_shows_from_its_frame_until_the_next() {
    let body = "[[object]]\nname = \"box\"\nprimitive = \"cube\"\ntransform = [\"scale 0.3\"]\n\
                [animation]\nframes = 3\n\
                [[animation.caption]]\nframe = 0\ntext = \"Start\"\nsize = 30\n\
                [[animation.caption]]\nframe = 2\ntext = \"Step 1: rotate about $y$\"\nsize = 30\n";
    let scene = scene(body);
    let frames: Vec<Pixmap> = (0..3).map(|i| render(&scene, i)).collect();
    assert_eq!(frames[0].data(), frames[1].data(), "frame 1 still shows the caption of frame 0");
    assert_ne!(frames[1].data(), frames[2].data(), "frame 2 shows its own caption");
    // The caption sits at the bottom: the top half of the frames is the same.
    let half = frames[0].data().len() / 2;
    assert_eq!(frames[1].data()[..half], frames[2].data()[..half]);
    assert!(ink_box(&frames[2]).is_some_and(|(_, _, _, bottom)| bottom > 180));
}

#[test]
fn the_frames_the_cli_writes_carry_the_step_captions() {
    let dir = tempfile::tempdir().unwrap();
    let scene_path = dir.path().join("steps.toml");
    let body = "[animation]\nframes = 2\n[[animation.caption]]\nframe = 1\ntext = \"Step 1: $p' = p + t$\"\nsize = 30\n";
    std::fs::write(&scene_path, format!("{ORTHO_HEADER}{body}")).unwrap();
    let frames_dir = dir.path().join("frames");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["render", scene_path.to_str().unwrap(), "--frames", frames_dir.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(status.success());
    let written = Pixmap::load_png(frames_dir.join("frame_0001.png")).unwrap();
    let expected = render(&Scene::load(&scene_path).unwrap(), 1);
    assert_eq!(written.data(), expected.data());
    assert!(ink_box(&written).is_some(), "the caption is in the written frame");
    assert!(ink_box(&Pixmap::load_png(frames_dir.join("frame_0000.png")).unwrap()).is_none());
}

#[test]
fn text_is_byte_identical_whatever_the_thread_count() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/golden/text_labels.toml");
    let scene = Scene::load(&path).unwrap();
    let with_threads = |n: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
        pool.install(|| render(&scene, 0))
    };
    let one = with_threads(1);
    assert_eq!(one.data(), with_threads(3).data());
    assert_eq!(one.data(), with_threads(8).data());
}

#[test]
fn nested_formulas_parse_into_nested_nodes() {
    let nodes = parse("$\\frac{p_0}{2}$").unwrap();
    let [Node::Group(formula)] = nodes.as_slice() else { panic!("{nodes:?}") };
    assert!(
        matches!(&formula[0], Node::Fraction { numerator, .. } if matches!(numerator[0], Node::Scripts { .. }))
    );
}

#[test]
fn text_without_a_colour_is_white_on_a_dark_background() {
    let dark = ORTHO_HEADER.replace("#ffffff", "#202020");
    let path = std::path::Path::new("dark.toml");
    let body = "[[caption]]\ntext = \"Title $x$\"\nsize = 60\n";
    let image = Scene::parse(path, &format!("{dark}{body}")).unwrap().render(0).unwrap().color;
    let brightest = image.pixels().iter().map(|p| p.red()).max().unwrap();
    assert_eq!(brightest, 255, "the title is drawn white");
    let light = Scene::parse(path, &format!("{ORTHO_HEADER}{body}")).unwrap().render(0).unwrap().color;
    assert_eq!(light.pixels().iter().map(|p| p.red()).min().unwrap(), 0, "and black on white");
}

#[test]
fn a_halo_rims_the_label_in_the_background_colour() {
    // Over the black cube's front face, a red label; with a halo, white (the background) rims it.
    let white_inside_cube = |image: &Pixmap| {
        (60..140)
            .flat_map(|y| (60..140).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let p = image.pixel(x, y).unwrap();
                p.green() > 200 && p.blue() > 200
            })
            .count()
    };
    let plain = render(&scene(&covered("[0.0, 0.0, 0.5]", "removed")), 0);
    let haloed = render(&scene(&format!("{}halo = true\n", covered("[0.0, 0.0, 0.5]", "removed"))), 0);
    assert_eq!(white_inside_cube(&plain), 0);
    assert!(white_inside_cube(&haloed) > 20, "{} white pixels", white_inside_cube(&haloed));
    // The glyphs themselves stay red on top of the halo.
    assert_eq!(max_red(&haloed), max_red(&plain));
}
