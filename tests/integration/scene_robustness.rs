//! No input makes scene loading panic: arbitrary text, and every shipped scene
//! cut short or with a byte replaced, give a scene or an error.

use gimbal::scene::Scene;
use proptest::prelude::*;

const DEMO: &str = include_str!("../../assets/scenes/demo.toml");
const GIMBAL_LOCK: &str = include_str!("../../assets/scenes/gimbal_lock.toml");

/// Parses as if the scene were in assets/scenes, so primitive and mesh paths resolve.
fn parse(text: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/fuzz.toml");
    if let Err(error) = Scene::parse(&path, text) {
        // Every error names the file.
        assert!(error.to_string().contains("fuzz.toml"), "{error}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,200}") {
        parse(&text);
    }

    #[test]
    fn truncated_scenes_never_panic(cut in 0usize..DEMO.len()) {
        let end = (0..=cut).rev().find(|&i| DEMO.is_char_boundary(i)).unwrap_or(0);
        parse(&DEMO[..end]);
    }

    #[test]
    fn a_replaced_byte_never_panics(at in 0usize..GIMBAL_LOCK.len(), byte in prop::sample::select(b"0-9.[]{}=\"#,x ".to_vec())) {
        let mut bytes = GIMBAL_LOCK.as_bytes().to_vec();
        bytes[at] = byte;
        if let Ok(text) = String::from_utf8(bytes) {
            parse(&text);
        }
    }
}
