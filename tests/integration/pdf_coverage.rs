//! How the vector tests read a silhouette's coverage from pdftoppm and from
//! gimbal's z-buffer (`vector_support::pdf_coverage`, `zbuffer_coverage`),
//! checked against shapes whose coverage of every pixel is computed exactly.

use glam::{DVec2, Mat4, Vec3};

use crate::vector_support::{
    Window, have_pdftoppm, pdf_coverage, rasterize_pdf, splash_count, without_stroke_adjustment,
    zbuffer_coverage,
};
use gimbal::light::Lighting;
use gimbal::mesh::{Mesh, MeshData};
use gimbal::raster::{Background, Cull, DrawItem, Frame, Settings, Shading};
use gimbal::vector::{Figure, Paint, Shape};

/// The page the shapes are drawn on, in pixels.
const PAGE: u32 = 32;

/// The area of a closed polygon, positive when it turns counter-clockwise in
/// y-up terms (the shoelace formula).
fn signed_area(polygon: &[DVec2]) -> f64 {
    polygon.iter().zip(polygon.iter().cycle().skip(1)).map(|(p, q)| p.perp_dot(*q)).sum::<f64>() / 2.0
}

/// `polygon` cut to the half-plane where `inside` holds, `at` giving where an
/// edge crosses its boundary (Sutherland–Hodgman, one side of the pixel).
fn clip(polygon: &[DVec2], inside: impl Fn(DVec2) -> bool, at: impl Fn(DVec2, DVec2) -> DVec2) -> Vec<DVec2> {
    let mut out = Vec::new();
    for (i, &p) in polygon.iter().enumerate() {
        let q = polygon[(i + 1) % polygon.len()];
        if inside(p) {
            out.push(p);
        }
        if inside(p) != inside(q) {
            out.push(at(p, q));
        }
    }
    out
}

/// How much of pixel `(x, y)` the convex `polygon` covers, exactly: the
/// polygon clipped to the pixel's four sides, its area.
fn pixel_coverage(polygon: &[DVec2], x: f64, y: f64) -> f64 {
    let along_x = |edge: f64| move |p: DVec2, q: DVec2| p + (q - p) * ((edge - p.x) / (q.x - p.x));
    let along_y = |edge: f64| move |p: DVec2, q: DVec2| p + (q - p) * ((edge - p.y) / (q.y - p.y));
    let mut cut = polygon.to_vec();
    cut = clip(&cut, |p| p.x >= x, along_x(x));
    cut = clip(&cut, |p| p.x <= x + 1.0, along_x(x + 1.0));
    cut = clip(&cut, |p| p.y >= y, along_y(y));
    cut = clip(&cut, |p| p.y <= y + 1.0, along_y(y + 1.0));
    if cut.len() < 3 { 0.0 } else { signed_area(&cut).abs() }
}

/// The exact coverage of every pixel of the page by `polygon`, row by row.
fn exact_coverage(polygon: &[DVec2]) -> Vec<f64> {
    (0..PAGE * PAGE).map(|i| pixel_coverage(polygon, f64::from(i % PAGE), f64::from(i / PAGE))).collect()
}

/// The test shapes: an axis-aligned square, a 30°–60°–90° triangle and a
/// sliver 24 px long and under a pixel wide, at no particular sub-pixel
/// position, and a rectangle whose edges lie on sub-cell boundaries (half
/// and quarter pixels), where Splash's touched sub-cells are one-sided.
fn shapes() -> [(&'static str, Vec<DVec2>); 4] {
    let tan30 = libm::tan(std::f64::consts::PI / 6.0);
    let points = |p: &[(f64, f64)]| p.iter().map(|&(x, y)| DVec2::new(x, y)).collect::<Vec<_>>();
    [
        ("square", points(&[(10.3, 12.6), (17.6, 12.6), (17.6, 19.9), (10.3, 19.9)])),
        ("triangle", points(&[(6.2, 24.7), (26.2, 24.7), (6.2, 24.7 - 20.0 * tan30)])),
        ("sliver", points(&[(4.13, 6.27), (28.41, 10.52), (4.37, 7.11)])),
        ("square on the grid", points(&[(5.5, 4.0), (20.5, 4.0), (20.5, 9.25), (5.5, 9.25)])),
    ]
}

fn perimeter(polygon: &[DVec2]) -> f64 {
    polygon.iter().zip(polygon.iter().cycle().skip(1)).map(|(p, q)| p.distance(*q)).sum()
}

/// Σ |a − b| over the pixels.
fn total_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(p, q)| (p - q).abs()).sum()
}

/// `polygon` as a black fill on the white page.
fn page_with(polygon: &[DVec2]) -> Figure {
    Figure {
        width: PAGE,
        height: PAGE,
        background: Some(Paint { rgb: [255; 3], alpha: 255 }),
        shapes: vec![Shape::Fill {
            paint: Paint { rgb: [0; 3], alpha: 255 },
            contours: vec![polygon.to_vec()],
        }],
    }
}

/// A frame drawing `mesh` with pixel coordinates as world coordinates (x
/// right, y down, at z = −1 before an identity view), over a transparent page.
fn pixel_frame(mesh: &Mesh) -> Frame<'_> {
    let size = PAGE as f32;
    Frame {
        items: vec![DrawItem {
            mesh,
            model: Mat4::IDENTITY,
            shading: Shading::Unlit,
            color: Some(Vec3::ZERO),
        }],
        view: Mat4::IDENTITY,
        projection: glam::camera::rh::proj::directx::orthographic(0.0, size, size, 0.0, 0.0, 4.0),
        lighting: Lighting::default(),
        settings: Settings {
            width: PAGE,
            height: PAGE,
            background: Background::Transparent,
            cull: Cull::None,
            ..Settings::default()
        },
    }
}

/// A convex polygon as a triangle fan.
fn fan(polygon: &[DVec2]) -> Mesh {
    Mesh::new(MeshData {
        positions: polygon.iter().map(|p| Vec3::new(p.x as f32, p.y as f32, -1.0)).collect(),
        normals: vec![Vec3::Z; polygon.len()],
        indices: (1..polygon.len() as u32 - 1).flat_map(|i| [0, i, i + 1]).collect(),
        ..MeshData::default()
    })
    .unwrap()
}

/// Splash, pdftoppm's rasterizer, covers every one of a pixel's 4 × 4
/// sub-cells that a shape touches, each closed at its right and bottom side:
/// an L whose edges lie on pixel boundaries comes out with its left and top
/// edges exact and the column past its right edge and the row below its
/// bottom a quarter covered (the sub-cells that only touch the edge), and a
/// square's edge pixels are covered by whole touched sub-cells. A lone
/// four-cornered fill is not anti-aliased at all but snapped to whole pixels
/// (its stroke-adjustment hints). Every pixel of these one-fill pages is one
/// of Splash's 17 levels (`splash_count` panics otherwise).
#[test]
fn pdftoppm_covers_every_sub_cell_an_edge_touches() {
    if !have_pdftoppm() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let counts = |polygon: &[DVec2]| -> Vec<u32> {
        let image = rasterize_pdf(
            &gimbal::vector::pdf::to_pdf(&page_with(polygon)),
            PAGE,
            PAGE,
            1,
            false,
            dir.path(),
        );
        image.pixels().iter().map(|p| splash_count(p.red())).collect()
    };
    let corners = [(10.0, 10.0), (20.0, 10.0), (20.0, 15.0), (15.0, 15.0), (15.0, 20.0), (10.0, 20.0)];
    let l_shape: Vec<DVec2> = corners.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let l = counts(&l_shape);
    let at = |image: &[u32], x: u32, y: u32| image[(y * PAGE + x) as usize];
    assert_eq!([at(&l, 9, 12), at(&l, 10, 12), at(&l, 19, 12)], [0, 16, 16], "left edge exact");
    assert_eq!([at(&l, 12, 9), at(&l, 12, 10), at(&l, 12, 19)], [0, 16, 16], "top edge exact");
    assert_eq!(at(&l, 20, 12), 4, "a quarter of the column past the right edge");
    assert_eq!(at(&l, 12, 20), 4, "a quarter of the row below the bottom edge");

    let square = &shapes()[0].1;
    // A lone four-cornered fill is snapped to whole pixels (stroke
    // adjustment): 10.3..17.6 × 12.6..19.9 fills pixels 10..17 × 13..19, unsmoothed.
    let snapped = counts(square);
    assert_eq!(
        [at(&snapped, 9, 15), at(&snapped, 10, 15), at(&snapped, 17, 15), at(&snapped, 18, 15)],
        [0, 16, 16, 0]
    );
    assert_eq!(
        [at(&snapped, 14, 12), at(&snapped, 14, 13), at(&snapped, 14, 19), at(&snapped, 14, 20)],
        [0, 16, 16, 0]
    );
    // With a fifth corner halfway along its top it is anti-aliased. Pixel 10's
    // sub-cell columns start at 40: x = 10.3 is 41.2, so 41..43 are touched
    // (3 of 4; 2.8 covered). x = 17.6 is 70.4: 68..70 (3; 2.4 covered). Rows:
    // y = 12.6 is sub-row 50.4, so 50 and 51 of pixel 12's 48..51 (2; 1.6
    // covered); y = 19.9 is 79.6: 76..79, all of pixel 19 (4; 3.6 covered).
    let mut five = square.clone();
    five.insert(1, (square[0] + square[1]) / 2.0);
    let smooth = counts(&five);
    assert_eq!(
        [at(&smooth, 9, 15), at(&smooth, 10, 15), at(&smooth, 17, 15), at(&smooth, 18, 15)],
        [0, 12, 12, 0]
    );
    assert_eq!(
        [at(&smooth, 14, 11), at(&smooth, 14, 12), at(&smooth, 14, 19), at(&smooth, 14, 20)],
        [0, 8, 16, 0]
    );
}

/// The correction the vector tests use, proven on shapes of known coverage:
/// at k times the resolution (sub-cells 1/(4k) px), pdftoppm's region and
/// complement averaged, (region + 1 − complement) / 2, and gimbal's
/// 16-sample z-buffer, each averaged down to pixels, are within half a
/// sub-cell of the exact coverage along the whole outline: Σ |estimate −
/// exact| ≤ perimeter / (8k) px². pdftoppm's region alone is not: it is the
/// shape grown, by half a sub-cell along every edge on average (its area
/// exceeds the exact one by more than half that bound).
#[test]
fn the_correction_gives_exact_areas_within_half_a_sub_cell() {
    if !have_pdftoppm() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let whole = Window::whole(PAGE, PAGE);
    for (name, polygon) in shapes() {
        let exact = exact_coverage(&polygon);
        let area = signed_area(&polygon).abs();
        assert!((exact.iter().sum::<f64>() - area).abs() < 1e-9, "{name}: the pixels add up to the area");
        let mesh = fan(&polygon);
        for factor in [1, 2, 4] {
            let bound = perimeter(&polygon) / (8.0 * f64::from(factor));
            let corrected =
                pdf_coverage(std::slice::from_ref(&polygon), PAGE, PAGE, whole, factor, dir.path());
            let zbuffer = zbuffer_coverage(&pixel_frame(&mesh), whole, factor);
            let region = region_only(&polygon, factor, dir.path());
            let (pdf_error, zbuffer_error) =
                (total_difference(&corrected, &exact), total_difference(&zbuffer, &exact));
            let grown = region.iter().sum::<f64>() - area;
            eprintln!(
                "{name} (area {area:.3}) at {factor}x: bound {bound:.4}, corrected PDF off by {pdf_error:.4} \
                 ({:+.4} in area), z-buffer by {zbuffer_error:.4} ({:+.4}), PDF region alone {:.4} ({grown:+.4})",
                corrected.iter().sum::<f64>() - area,
                zbuffer.iter().sum::<f64>() - area,
                total_difference(&region, &exact),
            );
            assert!(
                pdf_error <= bound,
                "{name} at {factor}x: the corrected PDF is off by {pdf_error} > {bound}"
            );
            assert!(
                zbuffer_error <= bound,
                "{name} at {factor}x: the z-buffer is off by {zbuffer_error} > {bound}"
            );
            assert!(grown > bound / 2.0, "{name} at {factor}x: the region alone grows by only {grown}");
        }
    }
}

/// pdftoppm's coverage of `polygon` filled alone, at `factor` times the
/// resolution averaged down: what the correction starts from.
fn region_only(polygon: &[DVec2], factor: u32, dir: &std::path::Path) -> Vec<f64> {
    let fine = PAGE * factor;
    let page = page_with(&without_stroke_adjustment(&[polygon.to_vec()])[0]);
    let image = rasterize_pdf(&gimbal::vector::pdf::to_pdf(&page), fine, fine, 1, false, dir);
    let count: Vec<f64> = image.pixels().iter().map(|p| f64::from(splash_count(p.red())) / 16.0).collect();
    let n = f64::from(factor * factor);
    (0..PAGE * PAGE)
        .map(|i| {
            let (x, y) = (i % PAGE * factor, i / PAGE * factor);
            let mut sum = 0.0;
            for fy in y..y + factor {
                for fx in x..x + factor {
                    sum += count[(fy * fine + fx) as usize];
                }
            }
            sum / n
        })
        .collect()
}
