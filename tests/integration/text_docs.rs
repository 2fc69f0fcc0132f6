//! Every example of docs/scene-format.md's Text section loads and draws text.

use gimbal::scene::Scene;

/// A scene for the examples: white, the camera on the diagonal (an example that
/// needs an object defines it, so every block also stands alone).
const BASE: &str = r##"
[output]
size = [320, 180]
background = "#ffffff"
ssaa = 1
[camera]
eye = [4.0, 3.0, 6.0]
target = [0.5, 0.5, 0.0]
fov = "40deg"
"##;

/// The ```toml blocks between the Text heading and the next top-level heading.
fn text_section_examples() -> Vec<String> {
    let docs = include_str!("../../docs/scene-format.md");
    let start = docs.find("## Text: labels, captions, legend").expect("the Text section");
    let section = &docs[start..];
    let end = section[3..].find("\n## ").map_or(section.len(), |i| i + 3);
    let mut blocks = Vec::new();
    let mut rest = &section[..end];
    while let Some(open) = rest.find("```toml\n") {
        let body = &rest[open + 8..];
        let close = body.find("```").expect("a closed block");
        blocks.push(body[..close].to_string());
        rest = &body[close + 3..];
    }
    blocks
}

#[test]
fn every_text_example_in_the_docs_renders_text() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/docs_example.toml");
    let bare = Scene::parse(&path, BASE).unwrap().render(0).unwrap().color;
    let examples = text_section_examples();
    assert!(examples.len() >= 5, "found {} examples", examples.len());
    for example in examples {
        let scene =
            Scene::parse(&path, &format!("{BASE}{example}")).unwrap_or_else(|e| panic!("{example}\n{e}"));
        let frames = scene.frame_count();
        // The last frame shows the last step caption; every other example is a still.
        let image = scene.render(frames - 1).unwrap_or_else(|e| panic!("{example}\n{e}")).color;
        assert_ne!(image.data(), bare.data(), "this example drew nothing:\n{example}");
        assert!(!scene.texts().is_empty(), "{example}");
    }
}
