//! Scripts placed as TeX places them, checked by glyph positions: in `$p'_x$`
//! both the prime and the subscript belong to the base (`p^{\prime}_x`), so the
//! subscript sits under the prime, where it sits in `$p_x$`, not after it.

use gimbal::text::{PlacedGlyph, set};

/// Pixels per em: large, so a misplacement is many pixels.
const SIZE: f32 = 40.0;

fn glyphs(source: &str) -> Vec<PlacedGlyph> {
    set(source, SIZE).unwrap_or_else(|e| panic!("{source}: {e}")).glyphs
}

#[test]
fn a_subscript_after_a_prime_sits_under_the_prime() {
    let (plain, primed, both) = (glyphs("$p_x$"), glyphs("$p'$"), glyphs("$p'_x$"));
    assert_eq!((plain.len(), primed.len(), both.len()), (2, 2, 3));
    let (sub_alone, prime_alone) = (plain[1], primed[1]);
    let prime = *both.iter().find(|g| g.glyph == prime_alone.glyph).expect("the prime");
    let sub = *both.iter().find(|g| g.glyph == sub_alone.glyph && g.size < SIZE).expect("the subscript");
    // The subscript starts where it starts without the prime: at the base's right edge.
    assert!((sub.x - sub_alone.x).abs() < 1e-3, "x at {} in p'_x, {} in p_x", sub.x, sub_alone.x);
    // So it begins under the prime (at or before the prime's pen position), not after it.
    assert!(sub.x <= prime.x + 1e-3, "subscript at {}, prime at {}", sub.x, prime.x);
    // And the prime itself has not moved, nor the subscript's depth below the baseline.
    assert!((prime.x - prime_alone.x).abs() < 1e-3 && (prime.y - prime_alone.y).abs() < 1e-3);
    assert!(sub.y < 0.0, "the subscript is lowered: {}", sub.y);
}

#[test]
fn the_width_covers_the_longer_of_the_prime_and_the_subscript() {
    let primed = set("$p'$", SIZE).unwrap();
    let both = set("$p'_{xyz}$", SIZE).unwrap();
    let long_sub = set("$p_{xyz}$", SIZE).unwrap();
    // A long subscript reaches past the prime: the width is the subscript's.
    assert!((both.width - long_sub.width).abs() < 1e-3, "{} vs {}", both.width, long_sub.width);
    assert!(both.width > primed.width);
}
