//! Animation exports: GIF and APNG decode back to the frames that went in,
//! the contact sheet has the size and layout it promises.

use std::io::Cursor;

use gimbal::encode::{self, EncodeError, contact_sheet, encode_apng, encode_gif, straight_rgba};
use image::AnimationDecoder;
use image::codecs::gif::GifDecoder;
use tiny_skia::{Color, Paint, Pixmap, Rect, Transform};

/// Frames of three colors (transparent, opaque red, opaque blue) in which a
/// blue square moves, so every frame differs and GIF's palette is exact.
fn frames(count: u32) -> Vec<Pixmap> {
    (0..count)
        .map(|i| {
            let mut pixmap = Pixmap::new(24, 16).unwrap();
            let mut paint = Paint { anti_alias: false, ..Paint::default() };
            paint.set_color(Color::from_rgba8(220, 30, 30, 255));
            pixmap.fill_rect(
                Rect::from_xywh(2.0, 2.0, 20.0, 4.0).unwrap(),
                &paint,
                Transform::identity(),
                None,
            );
            paint.set_color(Color::from_rgba8(20, 40, 230, 255));
            let square = Rect::from_xywh(2.0 + 3.0 * i as f32, 8.0, 5.0, 5.0).unwrap();
            pixmap.fill_rect(square, &paint, Transform::identity(), None);
            pixmap
        })
        .collect()
}

#[test]
fn gif_decodes_to_the_frames_that_went_in() {
    let input = frames(5);
    let bytes = encode_gif(&input, 10.0).unwrap();
    let decoded = GifDecoder::new(Cursor::new(bytes)).unwrap().into_frames().collect_frames().unwrap();
    assert_eq!(decoded.len(), 5);
    for (i, (frame, pixmap)) in decoded.iter().zip(&input).enumerate() {
        assert_eq!(frame.buffer().dimensions(), (24, 16));
        assert_eq!(frame.buffer().as_raw(), &straight_rgba(pixmap), "frame {i} differs");
        // 10 fps: 100 ms per frame, a whole number of centiseconds.
        assert_eq!(frame.delay().numer_denom_ms(), (100, 1), "frame {i} delay");
    }
}

#[test]
fn gif_keeps_one_bit_alpha_by_thresholding_at_half() {
    let mut pixmap = Pixmap::new(2, 1).unwrap();
    let pixels = pixmap.pixels_mut();
    // Premultiplied: alpha 100 (transparent in GIF) and alpha 200 (opaque in GIF).
    pixels[0] = tiny_skia::PremultipliedColorU8::from_rgba(50, 0, 0, 100).unwrap();
    pixels[1] = tiny_skia::PremultipliedColorU8::from_rgba(0, 100, 0, 200).unwrap();
    let bytes = encode_gif(&[pixmap.clone()], 5.0).unwrap();
    let decoded = GifDecoder::new(Cursor::new(bytes)).unwrap().into_frames().collect_frames().unwrap();
    let rgba = decoded[0].buffer().as_raw();
    assert_eq!(rgba[3], 0, "alpha 100 becomes transparent");
    let straight = straight_rgba(&pixmap);
    assert_eq!(
        &rgba[4..8],
        &[straight[4], straight[5], straight[6], 255],
        "alpha 200 becomes opaque, color kept"
    );
}

#[test]
fn apng_decodes_to_every_frame_exactly() {
    let input = frames(4);
    let bytes = encode_apng(&input, 24.0).unwrap();
    let mut reader = png::Decoder::new(Cursor::new(bytes)).read_info().unwrap();
    let control = reader.info().animation_control().copied().unwrap();
    assert_eq!(control.num_frames, 4);
    assert_eq!(control.num_plays, 0, "loops forever");
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    for (i, pixmap) in input.iter().enumerate() {
        let info = reader.next_frame(&mut buffer).unwrap();
        assert_eq!((info.width, info.height), (24, 16));
        let fc = reader.info().frame_control().copied().unwrap();
        assert_eq!((fc.delay_num, fc.delay_den), (1, 24), "frame {i} lasts 1/24 s");
        assert_eq!(&buffer[..info.buffer_size()], straight_rgba(pixmap).as_slice(), "frame {i} differs");
    }
}

#[test]
fn files_are_written_and_bad_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let input = frames(3);
    encode::write_gif(&dir.path().join("a.gif"), &input, 12.0).unwrap();
    encode::write_apng(&dir.path().join("a.png"), &input, 12.0).unwrap();
    assert!(std::fs::read(dir.path().join("a.gif")).unwrap().starts_with(b"GIF89a"));
    assert!(std::fs::read(dir.path().join("a.png")).unwrap().starts_with(b"\x89PNG"));
    assert!(matches!(encode_gif(&[], 12.0), Err(EncodeError::NoFrames)));
    assert!(matches!(encode_apng(&input, 0.0), Err(EncodeError::BadFps(_))));
    assert!(matches!(encode_gif(&input, f32::NAN), Err(EncodeError::BadFps(_))));
    let odd = vec![input[0].clone(), Pixmap::new(3, 3).unwrap()];
    let error = encode_apng(&odd, 12.0).unwrap_err();
    assert_eq!(error.to_string(), "frame 1 is 3×3 but frame 0 is 24×16");
    // Nothing half-written is left behind by a failed export.
    assert!(encode::write_gif(&dir.path().join("b.gif"), &[], 12.0).is_err());
    assert!(!dir.path().join("b.gif").exists());
}

#[test]
fn contact_sheet_has_the_promised_size_and_layout() {
    let input = frames(5);
    let sheet = contact_sheet(&input, &[10, 11, 12, 13, 14], 2).unwrap();
    // By hand: 2 columns of 24 px with 3 gaps of 4; 3 rows of 16 + 18 (label) with 4 gaps of 4.
    assert_eq!((sheet.width(), sheet.height()), (2 * 24 + 3 * 4, 3 * (16 + 18) + 4 * 4));
    // Frame 3 (row 1, column 1) starts at (4 + 24 + 4, 4 + 16 + 18 + 4) = (32, 42).
    let at = |x: u32, y: u32| sheet.pixel(x, y).unwrap();
    let frame3 = &input[3];
    // Opaque pixels are copied; transparent ones show the sheet's grey (sRGB 236).
    for (x, y) in [(2, 2), (11, 9), (15, 12)] {
        assert_eq!(frame3.pixel(x, y).unwrap().alpha(), 255);
        assert_eq!(at(32 + x, 42 + y), frame3.pixel(x, y).unwrap(), "({x}, {y})");
    }
    for (x, y) in [(0, 0), (23, 15), (10, 9), (16, 9)] {
        assert_eq!(frame3.pixel(x, y).unwrap().alpha(), 0);
        let grey = tiny_skia::PremultipliedColorU8::from_rgba(236, 236, 236, 255).unwrap();
        assert_eq!(at(32 + x, 42 + y), grey, "({x}, {y})");
    }
    // The label strip under frame 0 holds dark digit pixels; the gap above it does not.
    let dark = |x0: u32, y0: u32, w: u32, h: u32| {
        (y0..y0 + h)
            .flat_map(|y| (x0..x0 + w).map(move |x| (x, y)))
            .filter(|&(x, y)| at(x, y).red() < 100)
            .count()
    };
    assert!(dark(4, 4 + 16, 24, 18) > 0, "frame 0 has no label");
    assert_eq!(dark(0, 0, sheet.width(), 4), 0, "the top margin is empty");
}

#[test]
fn contact_sheet_chooses_a_square_grid_for_zero_columns() {
    let sheet = contact_sheet(&frames(5), &[], 0).unwrap();
    assert_eq!((sheet.width(), sheet.height()), encode::sheet_size(5, 24, 16, 3));
    assert!(matches!(contact_sheet(&[], &[], 2), Err(EncodeError::NoFrames)));
}
