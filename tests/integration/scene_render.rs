//! Scenes through the rasterizer and out to files: numbered PNG frames, a GIF
//! that decodes to exactly those frames, an APNG, a contact sheet.

use std::io::Cursor;

use gimbal::encode;
use gimbal::scene::Scene;
use image::AnimationDecoder;
use image::codecs::gif::GifDecoder;
use tiny_skia::Pixmap;

/// An unlit white cube turning on black, one sample per pixel: two colors only,
/// so GIF's palette holds every frame exactly.
const TWO_COLORS: &str = r##"
[output]
size = [40, 30]
background = "#000000"
ssaa = 1

[camera]
eye = [0, 1, 5]

[[object]]
name = "box"
primitive = "cube"
shading = "unlit"
color = "#ffffff"

[animation]
frames = 4
fps = 10

[[animation.track]]
target = "box"
property = "rotation"
keys = [{ frame = 0, quat = [0, 0, 0, 1] }, { frame = 3, axis = [0, 1, 0], angle = "60deg" }]
"##;

fn render_all(scene: &Scene) -> Vec<Pixmap> {
    (0..scene.frame_count()).map(|i| scene.render(i).unwrap().color).collect()
}

fn read_png_rgba(path: &std::path::Path) -> Vec<u8> {
    gimbal::golden::load_png(path).unwrap().into_raw()
}

#[test]
fn gif_frames_equal_the_png_frames() {
    let scene = Scene::parse("two.toml", TWO_COLORS).unwrap();
    let frames = render_all(&scene);
    let dir = tempfile::tempdir().unwrap();
    for (i, frame) in (0..).zip(&frames) {
        encode::write_png(&encode::frame_path(dir.path(), i), frame).unwrap();
    }
    let names: Vec<String> = {
        let mut names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        names
    };
    assert_eq!(names, ["frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"]);
    // The frames really move: a still animation would make this test vacuous.
    assert_ne!(frames[0].data(), frames[3].data());

    let gif = encode::encode_gif(&frames, scene.fps()).unwrap();
    let decoded = GifDecoder::new(Cursor::new(gif)).unwrap().into_frames().collect_frames().unwrap();
    assert_eq!(decoded.len(), 4);
    for (i, gif_frame) in decoded.iter().enumerate() {
        let png = read_png_rgba(&encode::frame_path(dir.path(), i as u32));
        assert_eq!(gif_frame.buffer().as_raw(), &png, "frame {i}");
    }
}

#[test]
fn apng_frames_equal_the_rendered_frames_of_a_shaded_scene() {
    let text =
        TWO_COLORS.replace("shading = \"unlit\"", "shading = \"phong\"").replace("ssaa = 1", "ssaa = 4");
    let scene = Scene::parse("phong.toml", &text).unwrap();
    let frames = render_all(&scene);
    let apng = encode::encode_apng(&frames, scene.fps()).unwrap();
    let mut reader = png::Decoder::new(Cursor::new(apng)).read_info().unwrap();
    assert_eq!(reader.info().animation_control().unwrap().num_frames, 4);
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    for (i, frame) in frames.iter().enumerate() {
        let info = reader.next_frame(&mut buffer).unwrap();
        assert_eq!(&buffer[..info.buffer_size()], encode::straight_rgba(frame).as_slice(), "frame {i}");
    }
}

#[test]
fn a_contact_sheet_of_a_range_has_the_right_size() {
    let scene = Scene::parse("two.toml", TWO_COLORS).unwrap();
    let range = gimbal::scene::parse_range("1..4").unwrap();
    gimbal::scene::check_range(&range, scene.frame_count()).unwrap();
    let frames: Vec<Pixmap> = range.clone().map(|i| scene.render(i).unwrap().color).collect();
    let labels: Vec<u32> = range.collect();
    let sheet = encode::contact_sheet(&frames, &labels, 2).unwrap();
    assert_eq!((sheet.width(), sheet.height()), encode::sheet_size(3, 40, 30, 2));
    assert_eq!((sheet.width(), sheet.height()), (2 * 40 + 3 * 4, 2 * (30 + 18) + 3 * 4));
    assert!(gimbal::scene::check_range(&(2..5), scene.frame_count()).is_err());
}

#[test]
fn rendering_is_deterministic_and_wireframes_draw() {
    let scene = Scene::parse("two.toml", TWO_COLORS).unwrap();
    assert_eq!(scene.render(2).unwrap().color.data(), scene.render(2).unwrap().color.data());
    let wired = Scene::parse(
        "wire.toml",
        &TWO_COLORS.replace("color = \"#ffffff\"", "color = \"#ffffff\"\nwireframe = true"),
    )
    .unwrap();
    let plain = scene.render(0).unwrap().color;
    let lined = wired.render(0).unwrap().color;
    // Black lines over the white cube: some white pixels darken, none brighten.
    let darker = plain.pixels().iter().zip(lined.pixels()).filter(|(a, b)| b.red() < a.red()).count();
    let brighter = plain.pixels().iter().zip(lined.pixels()).filter(|(a, b)| b.red() > a.red()).count();
    assert!(darker > 20, "only {darker} pixels changed");
    assert_eq!(brighter, 0);
}

#[test]
fn a_range_renders_its_frames_in_order_numbered_as_in_the_whole_sequence() {
    let scene = Scene::parse("two.toml", TWO_COLORS).unwrap();
    let options = gimbal::passes::Options::default();
    let frames: Vec<_> = scene.render_range(1..3, &options).unwrap().collect();
    assert_eq!(frames.iter().map(|(i, _)| *i).collect::<Vec<_>>(), [1, 2]);
    for (i, rendered) in frames {
        let whole = scene.render(i).unwrap().color;
        assert_eq!(rendered.unwrap().color, whole, "frame {i}");
    }
    let error = scene.render_range(3..5, &options).err().unwrap().to_string();
    assert_eq!(error, "the frame range 3..5 goes past the last frame: the scene has 4 frame(s), 0..4");
}
