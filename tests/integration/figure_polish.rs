//! Figure polish, measured: `label` on `[[arc]]` and `[[point]]` (placed, hidden
//! and kept inside like every label, and in the one text list), the one size
//! rule (points of a 540-pixel-high image, so `--scale 2` and a 2× `--size` double
//! line widths and text alike), legible caption and dark-theme label colours
//! (WCAG contrast ≥ 4.5), labels of change_of_basis clear of each other and of
//! the y axis, and the figure words parsed through the one `keywords!` vocabulary.

use std::path::{Path, PathBuf};

use gimbal::figure::{FigureOptions, Preset, figure_scene};
use gimbal::overlay::Projector;
use gimbal::scene::Scene;
use gimbal::scene::figure::Theme;
use gimbal::text::TextBox;
use glam::Vec3;
use tiny_skia::Pixmap;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn parse(source: &str) -> Scene {
    Scene::parse("polish.toml", source).unwrap_or_else(|e| panic!("{e}"))
}

/// A 2D figure 300×300 pixels showing 6 units (50 pixels per unit); one point is 300/540 px.
const FLAT: &str = r##"
[output]
size = [300, 300]
background = "#ffffff"
ssaa = 1
[camera]
ortho = 6
[figure]
mode = "2d"
"##;

/// Where world point `p` lands in frame 0 of `scene`, through the camera's own matrices.
fn project(scene: &Scene, p: Vec3) -> Vec3 {
    let frame = scene.frame(0).unwrap();
    let settings = scene.settings();
    let projector = Projector::new(frame.projection * frame.view, settings.width, settings.height).unwrap();
    projector.project_point(p).unwrap()
}

fn boxes(scene: &Scene) -> Vec<(String, TextBox)> {
    scene.label_boxes(0).unwrap_or_else(|e| panic!("{e}"))
}

fn find<'a>(boxes: &'a [(String, TextBox)], source: &str) -> &'a TextBox {
    &boxes.iter().find(|(s, _)| s == source).unwrap_or_else(|| panic!("no label {source}: {boxes:?}")).1
}

fn inside(b: &TextBox, p: Vec3) -> bool {
    p.x > b.left && p.x < b.right && p.y > b.top && p.y < b.bottom
}

#[test]
fn an_arc_label_sits_beyond_the_middle_of_the_arc_outside_it() {
    let scene = parse(&format!(
        "{FLAT}[[arc]]\nfrom = [1, 0, 0]\nto = [0, 1, 0]\nradius = 2\nlabel = '$\\varphi$'\n"
    ));
    // The same text list every writer reads.
    let labels = &scene.texts().labels;
    assert_eq!(labels.len(), 1);
    assert_eq!(labels[0].text.source, "$\\varphi$");
    let middle = Vec3::new(2.0, 2.0, 0.0) / 2f32.sqrt(); // 45°, 2 out
    assert!((labels[0].at - middle).length() < 1e-5, "{}", labels[0].at);
    let boxes = boxes(&scene);
    let label = find(&boxes, "$\\varphi$");
    let (tip, centre) = (project(&scene, middle), project(&scene, Vec3::ZERO));
    // Beyond the middle, away from the centre (100 px of radius), up and to the right on screen.
    let reach = (glam::Vec2::new(label.centre().x, label.centre().y) - centre.truncate()).length();
    assert!(reach > 100.0 && label.bottom > tip.y - 40.0, "{label:?} vs the middle at {tip}");
    let towards = (glam::Vec2::new(label.centre().x, label.centre().y) - centre.truncate()).normalize();
    assert!((towards.x - towards.y.abs()).abs() < 0.2 && towards.y < 0.0, "direction {towards}");
    // Outside the arc: no sample of it, one per degree, is inside the label's box.
    for degree in 0..=90 {
        let (sin, cos) = (degree as f32).to_radians().sin_cos();
        let on_arc = project(&scene, Vec3::new(2.0 * cos, 2.0 * sin, 0.0));
        assert!(!inside(label, on_arc), "the arc at {degree}° ({on_arc}) runs through {label:?}");
    }
}

#[test]
fn a_point_label_sits_beside_the_dot_clear_of_it() {
    let scene = parse(&format!(
        "{FLAT}[[point]]\nat = [1, -1, 0]\nsize = 12\nlabel = '$p_0$'\n\
         [[point]]\nat = [-1, -1, 0]\nsize = 12\nlabel = '$q$'\nlabel_side = \"left\"\n"
    ));
    let boxes = boxes(&scene);
    // 12 points across is 12 · 300/540 = 6.67 px: radius 3.33 px.
    let radius = 6.0 * 300.0 / 540.0;
    let dot = project(&scene, Vec3::new(1.0, -1.0, 0.0));
    let p0 = find(&boxes, "$p_0$");
    // Above right: its lower-left corner beyond the disc on both axes (radius/√2 each, plus the gap).
    let clear = radius / 2f32.sqrt();
    assert!(p0.left >= dot.x + clear && p0.bottom <= dot.y - clear, "{p0:?} vs the dot at {dot}");
    let dot = project(&scene, Vec3::new(-1.0, -1.0, 0.0));
    let q = find(&boxes, "$q$");
    assert!(q.right <= dot.x - radius && q.top < dot.y && q.bottom > dot.y, "{q:?} vs the dot at {dot}");
}

/// A cube in front of the point (1, 0, 0): the camera looks down −z from z = 5.
const COVERED: &str = r##"
[output]
size = [300, 300]
background = "#ffffff"
ssaa = 1
[camera]
eye = [0, 0, 5]
target = [0, 0, 0]
ortho = 6
[figure]
[[object]]
name = "wall"
primitive = "cube"
transform = ["scale 0.5", "translate 1 0 1"]
"##;

#[test]
fn covered_points_and_arcs_hide_or_dim_their_labels_like_their_lines() {
    let label_of = |body: &str| {
        let scene = parse(&format!("{COVERED}{body}"));
        (scene.texts().labels.first().map(|l| l.hidden), boxes(&scene).len())
    };
    use gimbal::scene::texts::LabelHidden;
    // Behind the wall: a removed dot's name is removed, a ringed dot's dimmed, a shown one's shown.
    assert_eq!(label_of("[[point]]\nat = [1, 0, 0]\nlabel = 'p'\n"), (Some(LabelHidden::Removed), 0));
    assert_eq!(
        label_of("[[point]]\nat = [1, 0, 0]\nhidden = \"dashed\"\nlabel = 'p'\n"),
        (Some(LabelHidden::Dimmed), 1)
    );
    assert_eq!(label_of("[[point]]\nat = [1, 0, 0]\nhidden = \"shown\"\nlabel = 'p'\n").1, 1);
    // An arc about the wall's point with its middle at (1, 0, 0), hidden parts removed.
    let arc = "[[arc]]\ncenter = [0, 0, 0]\nfrom = [1, -0.2, 0]\nto = [1, 0.2, 0]\nhidden = \"removed\"\nlabel = 'a'\n";
    assert_eq!(label_of(arc), (Some(LabelHidden::Removed), 0));
    // In the open the same point is named.
    assert_eq!(label_of("[[point]]\nat = [-1, 0, 0]\nlabel = 'p'\n").1, 1);
}

#[test]
fn a_point_label_at_the_border_is_moved_inside() {
    let scene = parse(&format!("{FLAT}[[point]]\nat = [2.95, 0, 0]\nlabel = 'a long name'\n"));
    let boxes = boxes(&scene);
    let (_, b) = &boxes[0];
    // 6 points of margin: 3.33 px.
    assert!(b.right <= 300.0 - 3.3 && b.left >= 0.0, "{b:?}");
}

#[test]
fn bad_arc_and_point_labels_name_their_place() {
    let bad = format!("{FLAT}[[point]]\nat = [0, 0, 0]\nlabel = '$\\begin{{x}}$'\n");
    let message = Scene::parse("bad.toml", &bad).unwrap_err().to_string();
    assert!(message.starts_with("bad.toml:12:") && message.contains("begin"), "{message}");
    let bad = format!("{FLAT}[[point]]\nat = [0, 0, 0]\nlabel = 'p'\nlabel_side = \"up\"\n");
    let message = Scene::parse("bad.toml", &bad).unwrap_err().to_string();
    assert!(message.starts_with("bad.toml:13:") && message.contains("unknown side `up`"), "{message}");
}

/// Ink (darkness) summed down column `x` of a white image: a horizontal line's width in pixels.
fn ink_down(image: &Pixmap, x: u32, rows: std::ops::Range<u32>) -> f64 {
    rows.map(|y| f64::from(255 - image.pixel(x, y).unwrap().red()) / 255.0).sum()
}

/// The most ink down any column over `rows`: the height of the caption's H stems in pixels.
fn stem_height(image: &Pixmap, rows: std::ops::Range<u32>) -> f64 {
    (0..image.width()).map(|x| ink_down(image, x, rows.clone())).fold(0.0, f64::max)
}

/// A figure 480×270 (half the reference height): a 6-point line across the
/// top half, an 80-point caption at the bottom (stems several pixels wide).
const SIZES: &str = r##"description = "sizes"
[output]
size = [480, 270]
background = "#ffffff"
ssaa = 4
[camera]
ortho = 6
[figure]
mode = "2d"
[[path]]
points = [[-4, 1.5, 0], [4, 1.5, 0]]
width = 6
[[caption]]
text = 'H'
position = "bottom"
size = 80
"##;

/// [`SIZES`]' line in a plain scene (no `[figure]`), the same view.
const PLAIN: &str = r##"
[output]
size = [480, 270]
background = "#ffffff"
ssaa = 4
[camera]
eye = [0, 0, 10]
target = [0, 0, 0]
ortho = 6
[[path]]
points = [[-4, 1.5, 0], [4, 1.5, 0]]
width = 6
"##;

fn preset(dir: &Path, source: &str) -> Preset {
    let path = dir.join("sizes.toml");
    std::fs::write(&path, source).unwrap();
    Preset::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn line_widths_and_text_scale_together_with_the_image() {
    let dir = tempfile::tempdir().unwrap();
    let preset = preset(dir.path(), SIZES);
    let render = |options: FigureOptions| {
        let scene = figure_scene(&preset, &options).unwrap();
        scene.render(0).unwrap().color
    };
    let single = render(FigureOptions::default());
    let scaled = render(FigureOptions { scale: Some(2.0), ..FigureOptions::default() });
    let sized = render(FigureOptions::sized(960, 540));
    assert_eq!((scaled.width(), scaled.height()), (960, 540));
    // 6 points at 270/540 px per point: 3 px; at 540 high, 6 px, both ways.
    let line = |image: &Pixmap| ink_down(image, image.width() / 2, 0..image.height() / 2);
    let (w1, w2, w3) = (line(&single), line(&scaled), line(&sized));
    assert!((w1 - 3.0).abs() < 0.1, "1×: {w1} px");
    assert!((w2 - 6.0).abs() < 0.1 && (w3 - 6.0).abs() < 0.1, "--scale 2: {w2} px, 960×540: {w3} px");
    // The caption's H, its cap height (0.683 em of 40 px), twice as tall.
    let text = |image: &Pixmap| stem_height(image, image.height() * 3 / 4..image.height());
    let (t1, t2, t3) = (text(&single), text(&scaled), text(&sized));
    assert!((t1 - 0.683 * 40.0).abs() < 1.0, "the H is {t1} px tall");
    assert!((t2 / t1 - 2.0).abs() < 0.03 && (t3 / t1 - 2.0).abs() < 0.03, "H {t1}, {t2}, {t3} px");
    // The same picture without [figure] is a plain scene: its line stays 6 px at any size.
    let mut scene = parse(PLAIN);
    let small = scene.render(0).unwrap().color;
    let settings = *scene.settings();
    scene.set_settings(gimbal::raster::Settings { width: 960, height: 540, ..settings });
    let large = scene.render(0).unwrap().color;
    assert!((line(&small) - 6.0).abs() < 0.1 && (line(&large) - 6.0).abs() < 0.1);
}

/// WCAG relative luminance of an sRGB pixel, written out (independent of gimbal's).
fn luminance([r, g, b]: [u8; 3]) -> f64 {
    let lin = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
}

fn contrast(a: [u8; 3], b: [u8; 3]) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// The highest contrast with `background` of any pixel in `region`: the text's own colour
/// where its glyphs cover whole pixels.
fn text_contrast(image: &Pixmap, region: (u32, u32, u32, u32), background: [u8; 3]) -> f64 {
    let (x0, y0, x1, y1) = region;
    let mut best: f64 = 1.0;
    for y in y0..y1.min(image.height()) {
        for x in x0..x1.min(image.width()) {
            let p = image.pixel(x, y).unwrap();
            best = best.max(contrast([p.red(), p.green(), p.blue()], background));
        }
    }
    best
}

const DARK_GREY: [u8; 3] = [0x20, 0x21, 0x24];

fn figure(name: &str, theme: Theme) -> Scene {
    let preset = Preset::load(&root().join(format!("assets/scenes/figures/{name}.toml"))).unwrap();
    figure_scene(&preset, &FigureOptions { theme: Some(theme), ..FigureOptions::default() }).unwrap()
}

#[test]
fn dark_captions_and_labels_keep_a_contrast_of_four_and_a_half() {
    // The foot captions of the dark gimbal lock and LERP figures, at slide size.
    for name in ["gimbal_lock", "lerp_vs_slerp"] {
        let image = figure(name, Theme::Dark).render(0).unwrap().color;
        let foot = (0, image.height() - 50, image.width(), image.height());
        let ratio = text_contrast(&image, foot, DARK_GREY);
        assert!(ratio >= 4.5, "{name}: caption contrast {ratio:.2}");
    }
    // The purple p_uv of change_of_basis (#7b3fa0, 2.3:1 on the dark grey) is lightened.
    let scene = figure("change_of_basis", Theme::Dark);
    let image = scene.render(0).unwrap().color;
    let boxes = boxes(&scene);
    let label = find(&boxes, "$p_{uv} = (-1, -1)$");
    let region = (label.left as u32, label.top as u32, label.right as u32, label.bottom as u32);
    let ratio = text_contrast(&image, region, DARK_GREY);
    assert!(ratio >= 4.5, "p_uv contrast {ratio:.2}");
}

#[test]
fn a_low_contrast_caption_colour_is_made_legible_in_either_theme() {
    let caption = |theme: &str, color: &str| {
        format!(
            "[output]\nsize = [320, 180]\nbackground = \"#ffffff\"\n[figure]\ntheme = \"{theme}\"\n\
             [[caption]]\ntext = 'HHHH'\nsize = 60\ncolor = \"{color}\"\n"
        )
    };
    let image = parse(&caption("dark", "#505050")).render(0).unwrap().color;
    let ratio = text_contrast(&image, (0, 0, 320, 90), DARK_GREY);
    assert!(ratio >= 4.5, "dark: {ratio:.2}");
    let image = parse(&caption("light", "#c0c0c0")).render(0).unwrap().color;
    let ratio = text_contrast(&image, (0, 0, 320, 90), [255, 255, 255]);
    assert!(ratio >= 4.5, "light: {ratio:.2}");
    // A legible colour is kept as given: #1f77b4 blue is 4.7:1 on white.
    let image = parse(&caption("light", "#1f77b4")).render(0).unwrap().color;
    let p = (0..320).flat_map(|x| (0..90).map(move |y| (x, y))).map(|(x, y)| image.pixel(x, y).unwrap());
    assert!(p.into_iter().any(|p| [p.red(), p.green(), p.blue()] == [0x1f, 0x77, 0xb4]));
}

fn overlap(a: &TextBox, b: &TextBox) -> bool {
    a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom
}

#[test]
fn change_of_basis_labels_clear_each_other_and_the_y_axis() {
    for theme in [Theme::Light, Theme::Dark] {
        let scene = figure("change_of_basis", theme);
        let boxes = boxes(&scene);
        assert!(boxes.len() >= 7, "{boxes:?}");
        for (i, (a, first)) in boxes.iter().enumerate() {
            for (b, second) in &boxes[i + 1..] {
                assert!(!overlap(first, second), "{theme:?}: `{a}` {first:?} overlaps `{b}` {second:?}");
            }
        }
        // The parent's y axis: the line x = 0 from y = 0 up to its name at 3.4.
        let (bottom, top) = (project(&scene, Vec3::ZERO), project(&scene, Vec3::new(0.0, 3.4, 0.0)));
        for (source, b) in boxes.iter().filter(|(s, _)| s != "$y$") {
            let crosses = b.left < bottom.x && b.right > bottom.x && b.bottom > top.y && b.top < bottom.y;
            assert!(!crosses, "{theme:?}: the y axis runs through `{source}` {b:?}");
        }
    }
}

#[test]
fn seven_steps_names_p0_clear_of_the_x_axis_name() {
    let scene = figure("seven_steps", Theme::Light);
    let boxes = boxes(&scene);
    let p0 = find(&boxes, "$\\mathbf{p}_0$");
    for (source, b) in boxes.iter().filter(|(s, _)| s != "$\\mathbf{p}_0$") {
        assert!(!overlap(p0, b), "p0 {p0:?} overlaps `{source}` {b:?}");
    }
}

#[test]
fn figure_words_come_from_the_one_vocabulary() {
    use gimbal::keyword::Keyword;
    use gimbal::overlay::{ArcHeads, LinePattern};
    use gimbal::scene::figure::{FigureMode, GhostStyle};
    assert_eq!(LinePattern::KEYWORDS.len(), 3);
    assert_eq!("2d".parse::<FigureMode>(), Ok(FigureMode::TwoD));
    assert_eq!(Theme::Dark.to_string(), "dark");
    assert_eq!("both".parse::<ArcHeads>(), Ok(ArcHeads::Both));
    assert_eq!("dashed".parse::<GhostStyle>(), Ok(GhostStyle::Dashed));
    // Each misspelling in a scene is an error at its place, with the nearest word.
    let cases = [
        (
            "[[arc]]\nfrom = [1, 0, 0]\nto = [0, 1, 0]\nheads = \"bth\"\n",
            4,
            "unknown arrow heads `bth`; did you mean `both`?",
        ),
        ("[figure]\nmode = \"2D\"\n", 2, "unknown figure mode `2D`; did you mean `2d`?"),
        ("[figure]\ntheme = \"drak\"\n", 2, "unknown theme `drak`; did you mean `dark`?"),
        (
            "[[path]]\npoints = [[0, 0, 0], [1, 0, 0]]\ndash = \"doted\"\n",
            3,
            "unknown dash pattern `doted`; did you mean `dotted`?",
        ),
        (
            "[[object]]\nname = \"f\"\nprimitive = \"cube\"\n[[ghost]]\nobject = \"f\"\nstyle = \"dashd\"\n",
            6,
            "unknown ghost style `dashd`; did you mean `dashed`?",
        ),
    ];
    for (source, line, expected) in cases {
        let message = Scene::parse("bad.toml", source).unwrap_err().to_string();
        assert!(message.starts_with(&format!("bad.toml:{line}:")), "{message}");
        assert!(message.contains(expected), "{message}");
    }
}
