//! No label text makes the parser, the layout or the rasterizer panic: each
//! either sets or is an error whose byte position lies inside the string.

use gimbal::color::LinearRgba;
use gimbal::text::{TextError, draw_layout, parse, set};
use proptest::prelude::*;

/// Characters that exercise every branch: formula delimiters, braces, scripts, commands, escapes, non-ASCII.
fn tricky() -> impl Strategy<Value = String> {
    let pieces = prop::sample::select(vec![
        "$",
        "\\",
        "{",
        "}",
        "^",
        "_",
        "'",
        "x",
        "1",
        " ",
        "-",
        "=",
        "&",
        "~",
        "φ",
        "é",
        "\\frac",
        "\\sqrt",
        "\\vec",
        "\\mathbf",
        "\\text",
        "\\phi",
        "\\,",
        "\\$",
        "\\iint",
        "{}",
        "\u{1F600}",
    ]);
    prop::collection::vec(pieces, 0..24).prop_map(|p| p.concat())
}

fn position(error: &TextError) -> Option<usize> {
    match error {
        TextError::Unsupported { position, .. }
        | TextError::Malformed { position, .. }
        | TextError::MissingGlyph { position, .. } => Some(*position),
        _ => None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn any_text_sets_or_fails_with_a_place_inside_it(source in tricky(), size in 1.0f32..80.0) {
        match set(&source, size) {
            Ok(layout) => {
                prop_assert!(layout.width.is_finite() && layout.ascent.is_finite() && layout.descent.is_finite());
                let mut pixmap = tiny_skia::Pixmap::new(64, 32).unwrap();
                let red = LinearRgba::opaque(glam::Vec3::X);
                draw_layout(&mut pixmap, &layout, glam::Vec2::new(-10.0, 20.0), red, 1.0).unwrap();
            }
            Err(error) => {
                let at = position(&error).expect("a notation error has a position");
                prop_assert!(at < source.len() && source.is_char_boundary(at), "{error} for {source:?}");
            }
        }
        // What parses sets, unless a glyph is missing from both faces (the emoji).
        if parse(&source).is_ok() {
            let set_error = set(&source, size).err();
            prop_assert!(
                set_error.as_ref().is_none_or(|e| matches!(e, TextError::MissingGlyph { .. })),
                "{:?} for {:?}", set_error, source
            );
        }
    }
}
