//! The figure presets (assets/scenes/figures/): one for each figure of the
//! lecture, each with a description, each guarded by a golden image
//! (golden/figures/NAME.png, rendered small through the golden harness), and
//! the gallery `gimbal figure all` writes.
//!
//! ```text
//! cargo test --test figure_presets
//! GIMBAL_BLESS='figure_*' cargo test --test figure_presets   # rewrite reviewed figure goldens, then fail
//! ```

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gimbal::figure::{FigureOptions, Preset, figure_scene, gallery_kind, load_presets, write_gallery};
use gimbal::golden::{GoldenSuite, Tolerance, load_png};
use gimbal::scene::figure::Theme;

/// The size figure goldens are rendered at: a 16:9 slide, small so the suite stays fast.
const GOLDEN_SIZE: (u32, u32) = (320, 180);

/// The lecture's figures (issue 10 §3), in its order, by preset name.
const LECTURE_FIGURES: &[&str] = &[
    "translation",
    "scaling",
    "shear",
    "reflection",
    "rotation_2d",
    "rotation_axes",
    "order_matters",
    "yaw_pitch_roll",
    "gimbal_lock",
    "seven_steps",
    "axis_angle",
    "lerp_vs_slerp",
    "general_form",
    "km_inverse",
    "parent_child",
    "two_frames",
    "change_of_basis",
    "frame_3d",
    "orthonormal_basis",
    "painter_vs_zbuffer",
];

/// Goldens beyond the light, scale-1 one of every preset: `(golden name, preset, options)`.
fn extra_goldens() -> Vec<(&'static str, &'static str, FigureOptions)> {
    vec![
        // The dark theme: near-white ink and text on dark grey.
        (
            "figure_rotation_2d_dark",
            "rotation_2d",
            FigureOptions { theme: Some(Theme::Dark), ..FigureOptions::sized(320, 180) },
        ),
        // --scale 2 of a 160×90 figure: 320×180 with every line, dot and letter twice as large.
        ("figure_shear_scale2", "shear", FigureOptions { scale: Some(2.0), ..FigureOptions::sized(160, 90) }),
    ]
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn figures_dir() -> PathBuf {
    root().join("assets/scenes/figures")
}

fn presets() -> Vec<Preset> {
    load_presets(&figures_dir()).unwrap_or_else(|e| panic!("{e}"))
}

fn gimbal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).current_dir(root()).output().unwrap()
}

#[test]
fn every_lecture_figure_has_a_preset_with_a_description() {
    let presets = presets();
    let names: BTreeSet<&str> = presets.iter().map(Preset::name).collect();
    let missing: Vec<&&str> = LECTURE_FIGURES.iter().filter(|name| !names.contains(**name)).collect();
    assert!(missing.is_empty(), "lecture figures without a preset: {missing:?}");
    for preset in &presets {
        assert!(preset.description().len() >= 20, "{}: description too short", preset.name());
        // Slide size: 16:9 at 1280×720, so a figure drops onto a slide unscaled.
        let settings = preset.scene().settings();
        assert_eq!((settings.width, settings.height), (1280, 720), "{}", preset.name());
    }
}

#[test]
fn every_preset_matches_its_golden() {
    let mut suite =
        GoldenSuite::from_env(root().join("golden/figures"), root().join("target/golden-report-figures"))
            .unwrap_or_else(|e| panic!("{e}"));
    let presets = presets();
    let light = presets
        .iter()
        .map(|p| (format!("figure_{}", p.name()), p, FigureOptions::sized(GOLDEN_SIZE.0, GOLDEN_SIZE.1)));
    let extra = extra_goldens().into_iter().map(|(name, preset, options)| {
        let preset =
            presets.iter().find(|p| p.name() == preset).unwrap_or_else(|| panic!("no preset {preset}"));
        (name.to_string(), preset, options)
    });
    let cases: Vec<_> = light.chain(extra).collect();
    for (name, preset, options) in &cases {
        let scene = figure_scene(preset, options).unwrap_or_else(|e| panic!("{e}"));
        suite.check_rendered(name, &Tolerance::EXACT, |_| {
            scene.render(scene.golden().frame).map(|rendered| rendered.color)
        });
    }
    let summary = suite.finish_or_panic();
    assert_eq!(summary.passed.len(), cases.len());
}

#[test]
fn every_figure_golden_belongs_to_a_preset() {
    let mut names: BTreeSet<String> = presets().iter().map(|p| format!("figure_{}.png", p.name())).collect();
    names.extend(extra_goldens().iter().map(|(name, _, _)| format!("{name}.png")));
    let dir = root().join("golden/figures");
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let file = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(names.contains(&file), "golden/figures/{file} has no preset (or awaits review)");
    }
}

/// `src` values of every `<img>` and `href` values of every `<a>` in a page.
fn attributes(page: &str, tag: &str, attribute: &str) -> Vec<String> {
    let opening = format!("<{tag} ");
    let key = format!("{attribute}=\"");
    page.split(&opening)
        .skip(1)
        .filter_map(|rest| {
            let element = &rest[..rest.find('>')?];
            let start = element.find(&key)? + key.len();
            Some(element[start..].split('"').next()?.to_string())
        })
        .collect()
}

#[test]
fn the_gallery_shows_every_preset_with_its_image_scene_and_command() {
    let dir = tempfile::tempdir().unwrap();
    let presets = presets();
    let options = FigureOptions::sized(96, 54);
    let entries = write_gallery(dir.path(), &presets, &options).unwrap();
    assert_eq!(entries.len(), presets.len());
    let page = std::fs::read_to_string(dir.path().join("index.html")).unwrap();

    let images = attributes(&page, "img", "src");
    assert_eq!(images.len(), presets.len(), "one image per preset");
    for src in &images {
        let image = load_png(&dir.path().join(src)).unwrap_or_else(|e| panic!("{src}: {e}"));
        assert!(image.width() >= 96 && image.height() >= 54, "{src}: {}×{}", image.width(), image.height());
    }
    let links = attributes(&page, "a", "href");
    for preset in &presets {
        let name = preset.name();
        assert!(page.contains(&format!("id=\"{name}\"")), "{name} has no section");
        assert!(images.contains(&format!("{name}.png")), "{name} has no image");
        let scene = format!("scenes/{name}.toml");
        assert!(links.contains(&scene), "{name} has no scene link");
        // The linked scene is the preset, byte for byte.
        assert_eq!(std::fs::read(dir.path().join(&scene)).unwrap(), std::fs::read(preset.path()).unwrap());
        let kind = if preset.is_animated() { "--sheet" } else { "-o" };
        let command = format!("gimbal figure {name} {kind} {name}.png --size 96x54");
        assert!(page.contains(&command), "{name}: no `{command}` on the page");
        assert!(page.contains(&gimbal::figure::escape_html(preset.description())), "{name}: no description");
    }
    // An animated preset's image is its contact sheet: larger than one frame.
    let lock = presets.iter().find(|p| p.name() == "gimbal_lock").unwrap();
    assert_eq!(gallery_kind(lock), gimbal::figure::FigureKind::Sheet);
    let sheet = load_png(&dir.path().join("gimbal_lock.png")).unwrap();
    assert!(sheet.width() > 2 * 96 && sheet.height() > 2 * 54, "{}×{}", sheet.width(), sheet.height());
}

#[test]
fn figure_list_prints_every_name_and_description() {
    let output = gimbal(&["figure", "list"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let stdout = String::from_utf8(output.stdout).unwrap();
    let presets = presets();
    assert_eq!(stdout.lines().count(), presets.len());
    for (line, preset) in stdout.lines().zip(&presets) {
        assert!(line.starts_with(preset.name()) && line.ends_with(preset.description()), "{line}");
    }
}

#[test]
fn figure_name_writes_the_png_at_the_asked_size() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("shear.png");
    let output = gimbal(&["figure", "shear", "-o", out.to_str().unwrap(), "--size", "64x36"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let image = load_png(&out).unwrap();
    assert_eq!((image.width(), image.height()), (64, 36));
    // The same pixels as the library renders.
    let preset = Preset::load(&figures_dir().join("shear.toml")).unwrap();
    let expected = gimbal::figure::render_still(&preset, &FigureOptions::sized(64, 36)).unwrap();
    assert_eq!(image, gimbal::golden::straight_rgba_from_pixmap(&expected));
}

#[test]
fn figure_sheet_and_gif_of_an_animated_preset() {
    let dir = tempfile::tempdir().unwrap();
    let (sheet, gif) = (dir.path().join("s.png"), dir.path().join("a.gif"));
    let args = ["figure", "gimbal_lock", "--sheet", sheet.to_str().unwrap(), "--gif", gif.to_str().unwrap()];
    let output = gimbal(&[&args[..], &["--size", "48x27"]].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let (columns, rows) = (3, 3); // seven frames in a near-square grid
    let expected = gimbal::encode::sheet_size(7, 48, 27, columns);
    let image = load_png(&sheet).unwrap();
    assert_eq!((image.width(), image.height()), expected, "{rows} rows");
    assert!(std::fs::read(&gif).unwrap().starts_with(b"GIF89a"));
}

#[test]
fn a_misspelt_figure_name_suggests_the_right_one() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let output = gimbal(&["figure", "sheer", "-o", out.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("no figure named `sheer`, did you mean `shear`?"), "{stderr}");
    assert!(!out.exists());
    let output = gimbal(&["figure", "shear"]);
    assert_eq!(output.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&output.stderr).contains("no output: give -o OUT.png"));
}

#[test]
fn a_presets_folder_without_descriptions_is_refused_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bare.toml"), "[output]\nsize = [8, 8]\n").unwrap();
    let output = gimbal(&["figure", "list", "--figures", dir.path().to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("bare.toml") && stderr.contains("description"), "{stderr}");
}

#[test]
fn a_description_must_be_one_nonempty_line() {
    let parse = |text: &str| {
        gimbal::scene::Scene::parse(Path::new("s.toml"), text).map(|s| s.description().map(str::to_owned))
    };
    assert_eq!(parse("description = \"  a cube  \"\n").unwrap().as_deref(), Some("a cube"));
    assert_eq!(parse("[output]\nsize = [8, 8]\n").unwrap(), None);
    let error = parse("description = \"\"\n").unwrap_err().to_string();
    assert!(error.starts_with("s.toml:1:15: the description is empty"), "{error}");
    let error = parse("description = \"\"\"\ntwo\nlines\"\"\"\n").unwrap_err().to_string();
    assert!(error.starts_with("s.toml:1:15:") && error.contains("one line"), "{error}");
    let long = format!("description = \"{}\"\n", "x".repeat(201));
    assert!(parse(&long).unwrap_err().to_string().contains("201 characters"));
}

#[test]
fn figure_flags_scale_theme_and_transparent_reach_the_image() {
    let dir = tempfile::tempdir().unwrap();
    let render = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let args =
            [&["figure", "translation", "-o", out.to_str().unwrap(), "--size", "64x36"], extra].concat();
        let output = gimbal(&args);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        load_png(&out).unwrap()
    };
    let light = render("light.png", &[]);
    let scaled = render("scaled.png", &["--scale", "2"]);
    assert_eq!((scaled.width(), scaled.height()), (128, 72));
    // The preset's white background; the dark theme's #202124; none with --transparent.
    assert_eq!(light.get_pixel(0, 35).0, [255, 255, 255, 255]);
    let dark = render("dark.png", &["--theme", "dark"]);
    assert_eq!(dark.get_pixel(0, 35).0, [0x20, 0x21, 0x24, 255]);
    let clear = render("clear.png", &["--transparent"]);
    assert_eq!(clear.get_pixel(0, 35).0[3], 0);
    // The gallery's command line for these options names each of them.
    let options = FigureOptions {
        scale: Some(2.0),
        theme: Some(Theme::Dark),
        transparent: true,
        ..FigureOptions::sized(64, 36)
    };
    let preset = Preset::load(&figures_dir().join("translation.toml")).unwrap();
    let entry = gimbal::figure::GalleryEntry::new(&preset, &options);
    assert_eq!(
        entry.command,
        "gimbal figure translation -o translation.png --size 64x36 --scale 2 --theme dark --transparent"
    );
}
