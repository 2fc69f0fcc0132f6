//! `[output] raster`: a scene names its surface algorithm, or several drawn
//! side by side (the painter's algorithm against the z-buffer).

use std::path::Path;
use std::process::Command;

use gimbal::passes::{Options, Raster};
use gimbal::scene::Scene;

/// Two bars crossing through each other, `raster_line` in `[output]`, `width` pixels wide.
fn bars(raster_line: &str, width: u32) -> String {
    format!(
        "[output]\nsize = [{width}, 40]\nbackground = \"#ffffff\"\n{raster_line}\n\n\
         [camera]\neye = [0, 2, 6]\nfov = \"30deg\"\n\n\
         [[object]]\nname = \"a\"\nprimitive = \"cube\"\ncolor = \"#e07a2f\"\nshading = \"flat\"\n\
         transform = [\"scale 1.1 0.2 0.2\", \"rotate-y 30deg\"]\n\n\
         [[object]]\nname = \"b\"\nprimitive = \"cube\"\ncolor = \"#2f7ae0\"\nshading = \"flat\"\n\
         transform = [\"scale 1.1 0.2 0.2\", \"rotate-y -30deg\", \"translate 0 0.1 0\"]\n"
    )
}

fn scene(text: &str) -> Scene {
    Scene::parse(Path::new("s.toml"), text).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn side_by_side_panels_are_the_two_renders_next_to_each_other() {
    let both = scene(&bars("raster = [\"painter\", \"zbuffer\"]", 128)).render(0).unwrap().color;
    let plain = scene(&bars("", 64));
    let painter =
        plain.render_with(0, &Options { raster: Raster::Painter, ..Options::default() }).unwrap().color;
    let zbuffer = plain.render_with(0, &Options::default()).unwrap().color;
    assert_ne!(painter.data(), zbuffer.data(), "the crossing bars must tell the algorithms apart");
    for y in 0..40 {
        for x in 0..64 {
            assert_eq!(both.pixel(x, y), painter.pixel(x, y), "left panel at ({x}, {y})");
            assert_eq!(both.pixel(x + 64, y), zbuffer.pixel(x, y), "right panel at ({x}, {y})");
        }
    }
}

#[test]
fn one_named_algorithm_wins_over_the_callers_options() {
    let named = scene(&bars("raster = \"painter\"", 64));
    let painter =
        scene(&bars("", 64)).render_with(0, &Options { raster: Raster::Painter, ..Options::default() });
    assert_eq!(named.raster(), Some(&[Raster::Painter][..]));
    assert_eq!(named.render(0).unwrap().color, painter.unwrap().color);
    assert_eq!(scene(&bars("", 64)).raster(), None);
}

#[test]
fn a_bad_raster_is_an_error_at_its_place() {
    let cases: &[(&str, &str)] = &[
        ("raster = \"fast\"", "raster must be \"zbuffer\" or \"painter\""),
        ("raster = [\"painter\", 3]", "raster must be \"zbuffer\" or \"painter\""),
        ("raster = []", "raster lists 0 algorithms; give 1 to 4"),
        (
            "raster = [\"painter\", \"painter\", \"painter\", \"painter\", \"zbuffer\"]",
            "raster lists 5 algorithms",
        ),
    ];
    for (line, expected) in cases {
        let error = Scene::parse(Path::new("s.toml"), &bars(line, 64)).unwrap_err().to_string();
        assert!(error.starts_with("s.toml:4:10: "), "{line}: {error}");
        assert!(error.contains(expected), "{line}: {error}");
    }
    // Wider than one pixel per panel is needed when the frame is drawn.
    let narrow = scene(&bars("raster = [\"painter\", \"zbuffer\", \"painter\"]", 2));
    let error = narrow.render(0).unwrap_err().to_string();
    assert!(error.contains("2 pixels wide cannot hold 3 raster panels"), "{error}");
}

#[test]
fn render_refuses_raster_for_a_scene_that_names_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bars.toml");
    std::fs::write(&path, bars("raster = [\"painter\", \"zbuffer\"]", 64)).unwrap();
    let out = dir.path().join("out.png");
    let run = |extra: &[&str]| {
        let mut args = vec!["render", path.to_str().unwrap(), "-o", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        Command::new(env!("CARGO_BIN_EXE_gimbal")).args(args).output().unwrap()
    };
    let refused = run(&["--raster", "painter"]);
    assert_eq!(refused.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("names its own `raster`"));
    assert!(run(&[]).status.success());
    let image = gimbal::golden::load_png(&out).unwrap();
    assert_eq!((image.width(), image.height()), (64, 40));
}

#[test]
fn a_caption_is_drawn_once_over_the_whole_image_not_in_each_panel() {
    let text = bars("raster = [\"painter\", \"zbuffer\"]", 512)
        .replace("size = [512, 40]", "size = [512, 270]")
        + "\n[[caption]]\ntext = \"$x$\"\nposition = \"top\"\nsize = 40\n";
    let image = scene(&text).render(0).unwrap().color;
    // Dark ink in the top band, by column: the caption sits at the centre of the
    // whole image (x = 256), not at the centre of each 256-pixel panel (x = 128, 384).
    let inked = |x0: u32, x1: u32| {
        (0..40)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .filter(|&(x, y)| image.pixel(x, y).unwrap().red() < 200)
            .count()
    };
    assert!(inked(236, 276) > 10, "no caption at the image centre");
    assert_eq!(inked(108, 148), 0, "a caption at the left panel's centre");
    assert_eq!(inked(364, 404), 0, "a caption at the right panel's centre");
}
