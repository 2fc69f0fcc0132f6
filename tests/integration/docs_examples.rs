//! Every TOML example in docs/scene-format.md is a whole scene that loads and
//! renders, so the documentation cannot drift from the loader.
//!
//! Each fenced ```` ```toml ```` block is parsed as if it were a file in
//! assets/scenes/ (so `mesh = "../meshes/..."` resolves as the docs say) and
//! its first frame rendered at 32×18.

use std::path::Path;

use gimbal::scene::Scene;

/// The fenced `toml` blocks of a Markdown text, with the line each starts on.
fn toml_blocks(markdown: &str) -> Vec<(usize, String)> {
    let mut blocks = Vec::new();
    let mut current: Option<(usize, String)> = None;
    for (index, line) in markdown.lines().enumerate() {
        let fence = line.trim_start();
        match current.take() {
            None if fence.starts_with("```toml") => current = Some((index + 1, String::new())),
            None => {}
            Some(block) if fence.starts_with("```") => blocks.push(block),
            Some((start, mut text)) => {
                text.push_str(line);
                text.push('\n');
                current = Some((start, text));
            }
        }
    }
    assert!(current.is_none(), "an unclosed ```toml block");
    blocks
}

#[test]
fn toml_blocks_are_found_with_their_lines() {
    let blocks = toml_blocks("text\n```toml\na = 1\n```\n\n```sh\nno\n```\n```toml\nb = 2\n```\n");
    assert_eq!(blocks, vec![(2, "a = 1\n".to_string()), (9, "b = 2\n".to_string())]);
}

#[test]
fn every_scene_format_example_loads_and_renders() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let docs = std::fs::read_to_string(root.join("docs/scene-format.md")).unwrap();
    let blocks = toml_blocks(&docs);
    assert!(blocks.len() >= 12, "found only {} examples", blocks.len());
    let mut failures = Vec::new();
    for (line, text) in &blocks {
        let path = root.join(format!("assets/scenes/scene-format.md-line-{line}.toml"));
        let result = Scene::parse(&path, text).map_err(|e| e.to_string()).and_then(|mut scene| {
            let mut settings = *scene.settings();
            (settings.width, settings.height, settings.ssaa) = (32, 18, gimbal::raster::Ssaa::X1);
            scene.set_settings(settings);
            scene.render(0).map(drop).map_err(|e| e.to_string())
        });
        if let Err(error) = result {
            failures.push(format!("docs/scene-format.md:{line}: {error}"));
        }
    }
    assert!(failures.is_empty(), "examples that do not load or render:\n{}", failures.join("\n"));
}
