//! A uniform grid over the image that lists the faces touching each cell, so a
//! face or a line is only tested against faces near it on screen.

use glam::DVec2;

use super::faces::Face;

/// Cell side in pixels: a few typical low-poly faces per cell.
const CELL: f64 = 32.0;

/// Faces by screen cell.
#[derive(Debug, Clone)]
pub(crate) struct Bins {
    columns: usize,
    rows: usize,
    cells: Vec<Vec<u32>>,
}

impl Bins {
    /// Bins the faces of `faces` over a `width × height` image (faces are inside it).
    pub(crate) fn new(faces: &[Face], width: u32, height: u32) -> Self {
        let columns = (f64::from(width) / CELL).ceil().max(1.0) as usize;
        let rows = (f64::from(height) / CELL).ceil().max(1.0) as usize;
        let mut bins = Self { columns, rows, cells: vec![Vec::new(); columns * rows] };
        for (index, face) in faces.iter().enumerate() {
            let (lo, hi) = face.polygon.bounds();
            let (c0, r0, c1, r1) = bins.cell_range(lo, hi);
            for row in r0..=r1 {
                for column in c0..=c1 {
                    bins.cells[row * columns + column].push(index as u32);
                }
            }
        }
        bins
    }

    /// Cells covering the box `lo..hi`, clamped to the grid.
    fn cell_range(&self, lo: DVec2, hi: DVec2) -> (usize, usize, usize, usize) {
        let cell = |v: f64, count: usize| ((v / CELL).floor().max(0.0) as usize).min(count - 1);
        (cell(lo.x, self.columns), cell(lo.y, self.rows), cell(hi.x, self.columns), cell(hi.y, self.rows))
    }

    /// The opaque faces whose cells meet the box `lo..hi`, each once, in index order.
    pub(crate) fn near(&self, lo: DVec2, hi: DVec2, out: &mut Vec<u32>) {
        out.clear();
        let (c0, r0, c1, r1) = self.cell_range(lo, hi);
        for row in r0..=r1 {
            for column in c0..=c1 {
                out.extend_from_slice(&self.cells[row * self.columns + column]);
            }
        }
        out.sort_unstable();
        out.dedup();
    }
}
