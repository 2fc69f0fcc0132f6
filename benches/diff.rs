//! How long `compare` takes on a 4K frame: identical images (the common
//! golden case) and images with 1 % of the pixels changed.
//!
//! Inputs are seeded and deterministic; sizes are parameters.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use gimbal::golden::{Tolerance, compare};
use image::{Rgba, RgbaImage};

/// A busy deterministic image, so no row is trivially compressible.
fn noise(width: u32, height: u32) -> RgbaImage {
    RgbaImage::from_fn(width, height, |x, y| {
        let h = (x.wrapping_mul(73_856_093) ^ y.wrapping_mul(19_349_663)).wrapping_mul(2_654_435_761);
        Rgba([(h >> 24) as u8, (h >> 16) as u8, (h >> 8) as u8, 255])
    })
}

/// `image` with every hundredth pixel (1 %) changed, spread over all rows.
fn one_percent_changed(image: &RgbaImage) -> RgbaImage {
    let mut changed = image.clone();
    for (i, pixel) in changed.pixels_mut().enumerate() {
        if i % 100 == 37 {
            pixel.0[1] ^= 0x5a;
        }
    }
    changed
}

fn bench_compare(c: &mut Criterion) {
    let mut group = c.benchmark_group("compare");
    group.sample_size(20);
    for (width, height) in [(1920u32, 1080u32), (3840, 2160)] {
        let expected = noise(width, height);
        let same = expected.clone();
        let changed = one_percent_changed(&expected);
        let size = format!("{width}x{height}");
        let aa = Tolerance { ignore_anti_aliasing: true, ..Tolerance::exact() };
        group.bench_with_input(BenchmarkId::new("identical", &size), &same, |b, actual| {
            b.iter(|| compare(black_box(&expected), black_box(actual), &Tolerance::exact()))
        });
        group.bench_with_input(BenchmarkId::new("1%_changed", &size), &changed, |b, actual| {
            b.iter(|| compare(black_box(&expected), black_box(actual), &Tolerance::exact()))
        });
        group.bench_with_input(BenchmarkId::new("1%_changed_aa", &size), &changed, |b, actual| {
            b.iter(|| compare(black_box(&expected), black_box(actual), &aa))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_compare);
criterion_main!(benches);
