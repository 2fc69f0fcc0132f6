//! Framing a figure: `[camera] fit = true` (and `gimbal render --fit`) moves the
//! camera so every object *and every overlay* is inside the image, and `[figure]
//! mode = "2d"` looks straight down −z at the xy plane, orthographically.
//!
//! The fit keeps the camera's view direction and up vector. It takes every
//! point that can be drawn (each mesh's bounding-box corners, axes tips, arrow
//! ends, path and grid points, dots, arc samples, plane corners, ghosts), at
//! every frame of the animation, in the camera's basis `(u, v, w)` about their
//! bounding-box centre `c` (`w` points back, towards the eye), and puts the eye at
//! `c + D·w` with `D` the smallest distance at which each point `(x, y, z)` lies
//! within [`FIT_SHARE`] of the half field of view: `|x| ≤ (D − z) · tan(fovx/2) · share`,
//! the same in y. An orthographic view instead gets the height that holds them
//! all. The share leaves room for line widths, arrowheads and dots, which are
//! sized in pixels.

use glam::{Mat4, Vec3};

use super::Scene;
use super::error::{Location, SceneError};
use super::figure::{FigureMode, FigureShape, GhostPose, Theme};
use super::overlays::OverlayShape;
use crate::camera::{Camera, Projection};
use crate::transform::trig;

/// The share of the half field of view (or half height) the fitted content fills.
pub const FIT_SHARE: f32 = 0.85;

impl Scene {
    /// Multiplies the image size, every line width and dot size by `scale`
    /// (`gimbal render --scale 2`: a retina slide with the same look). Replaces,
    /// never compounds, a scale given before or in the file's `[figure]`.
    ///
    /// ```
    /// let mut scene = gimbal::scene::Scene::parse("s.toml", "[output]\nsize = [40, 30]\n").unwrap();
    /// scene.set_figure_scale(2.0).unwrap();
    /// let image = scene.render(0).unwrap().color;
    /// assert_eq!((image.width(), image.height()), (80, 60));
    /// assert!(scene.set_figure_scale(1000.0).is_err());
    /// ```
    pub fn set_figure_scale(&mut self, scale: f32) -> Result<(), SceneError> {
        let largest = self.settings.width.max(self.settings.height) as f32 * scale;
        if !(scale.is_finite() && scale > 0.0 && largest <= super::MAX_SIDE as f32) {
            let message = format!(
                "scale {scale} makes the image {}×{}; each side must be 1..={} (and the scale > 0)",
                self.settings.width as f32 * scale,
                self.settings.height as f32 * scale,
                super::MAX_SIDE
            );
            return Err(SceneError::invalid(Location::file(&self.path), message));
        }
        self.figure.scale = scale;
        Ok(())
    }

    /// Measures line widths and dot sizes in points, like text, so they scale
    /// with the image ([`Figure::line_scale`](super::figure::Figure::line_scale)); what a `[figure]` table does.
    pub fn set_sizes_in_points(&mut self) {
        self.figure.in_points = true;
    }

    /// Draws the figure for a light or a dark slide ([`Theme`]).
    pub fn set_theme(&mut self, theme: Theme) {
        self.figure.theme = theme;
    }

    /// A transparent background whatever the theme or the file says.
    pub fn set_transparent(&mut self, transparent: bool) {
        self.figure.transparent = transparent;
    }

    /// The figure settings and primitives (`[figure]`, `[[point]]`, `[[arc]]`, `[[plane]]`, `[[ghost]]`).
    pub fn figure(&self) -> &super::figure::Figure {
        &self.figure
    }

    /// Turns the camera fit on (as `[camera] fit = true`) and frames the scene now.
    pub fn fit_camera(&mut self) -> Result<(), SceneError> {
        self.figure.fit = true;
        self.frame_camera()
    }

    /// Applies 2D mode and the fit to the camera; called after loading and when the aspect changes.
    pub(super) fn frame_camera(&mut self) -> Result<(), SceneError> {
        if self.figure.mode == FigureMode::TwoD {
            let distance = (self.camera.eye - self.camera.target).length().max(1.0);
            self.camera.eye = self.camera.target + Vec3::Z * distance;
            self.camera.up = Vec3::Y;
            if let Projection::Perspective { near, far, .. } = self.camera.projection {
                self.camera.projection = Projection::Orthographic { height: 2.0, near, far };
            }
        }
        if !self.figure.fit {
            return Ok(());
        }
        let points = self.drawable_points()?;
        let aspect = self.settings.width as f32 / self.settings.height as f32;
        if let Some(camera) = fitted(&self.camera, &points, aspect) {
            self.camera = camera;
        }
        Ok(())
    }

    /// Every world point a frame may draw, over all frames.
    fn drawable_points(&self) -> Result<Vec<Vec3>, SceneError> {
        let mut points = Vec::new();
        for frame in 0..self.frame_count() {
            let world = self.world_matrices(frame)?;
            let place =
                |object: Option<usize>| object.and_then(|i| world.get(i)).copied().unwrap_or(Mat4::IDENTITY);
            for (object, model) in self.objects.iter().zip(&world) {
                if let Some(bounds) = object.mesh.and_then(|m| self.meshes.get(m)).and_then(|m| m.bounds()) {
                    points.extend(corners(bounds.min, bounds.max).map(|p| model.transform_point3(p)));
                }
            }
            for overlay in &self.overlays {
                let model = place(overlay.object);
                points.extend(overlay_points(&overlay.shape).into_iter().map(|p| model.transform_point3(p)));
            }
            for overlay in &self.figure.overlays {
                let model = place(overlay.object);
                points.extend(figure_points(&overlay.shape).into_iter().map(|p| model.transform_point3(p)));
            }
            for plane in &self.figure.planes {
                let model = place(plane.object);
                points.extend(plane.mesh.positions().iter().map(|&p| model.transform_point3(p)));
            }
            for ghost in &self.figure.ghosts {
                let model = match ghost.pose {
                    GhostPose::Local(local) => {
                        place(self.objects.get(ghost.object).and_then(|o| o.parent)) * local
                    }
                    GhostPose::Frame(at) => {
                        self.world_matrices(at)?.get(ghost.object).copied().unwrap_or(Mat4::IDENTITY)
                    }
                };
                let mesh =
                    self.objects.get(ghost.object).and_then(|o| o.mesh).and_then(|m| self.meshes.get(m));
                if let Some(bounds) = mesh.and_then(|m| m.bounds()) {
                    points.extend(corners(bounds.min, bounds.max).map(|p| model.transform_point3(p)));
                }
            }
        }
        Ok(points.into_iter().filter(|p| p.is_finite()).collect())
    }
}

/// The eight corners of a box.
fn corners(min: Vec3, max: Vec3) -> impl Iterator<Item = Vec3> {
    (0..8).map(move |i| {
        Vec3::new(
            if i & 1 == 0 { min.x } else { max.x },
            if i & 2 == 0 { min.y } else { max.y },
            if i & 4 == 0 { min.z } else { max.z },
        )
    })
}

/// The points an overlay's lines pass through or end at, in its own frame.
fn overlay_points(shape: &OverlayShape) -> Vec<Vec3> {
    match shape {
        OverlayShape::Axes(axes) => {
            let tips = [Vec3::X, Vec3::Y, Vec3::Z].into_iter().zip(axes.drawn);
            let mut points = vec![axes.origin];
            points.extend(tips.filter(|(_, drawn)| *drawn).map(|(d, _)| axes.origin + d * axes.length));
            points
        }
        OverlayShape::Arrow { from, to, .. } => vec![*from, *to],
        OverlayShape::Grid { grid, .. } => {
            let (span_u, span_v) = (grid.step_u * grid.cells_u as f32, grid.step_v * grid.cells_v as f32);
            vec![grid.corner, grid.corner + span_u, grid.corner + span_v, grid.corner + span_u + span_v]
        }
        OverlayShape::Path { points, .. } => points.clone(),
    }
}

/// The points of a figure line drawing, in its own frame.
fn figure_points(shape: &FigureShape) -> Vec<Vec3> {
    match shape {
        FigureShape::Dot(dot) => vec![dot.position],
        FigureShape::Arc { arc, .. } => arc.points().unwrap_or_default(),
        FigureShape::Path { points, .. } => points.clone(),
    }
}

/// `camera` moved (same direction and up) so that `points` fit, as the module
/// describes; `None` without points or with a degenerate camera.
///
/// ```
/// use gimbal::camera::{Camera, Projection};
/// use gimbal::scene::figure::fit_camera_to_points;
/// use glam::Vec3;
/// let camera = Camera { eye: Vec3::new(0.0, 0.0, 50.0), target: Vec3::ZERO, up: Vec3::Y,
///     projection: Projection::Orthographic { height: 1.0, near: 0.1, far: 100.0 } };
/// let fitted = fit_camera_to_points(&camera, &[Vec3::new(-2.0, -1.0, 0.0), Vec3::new(2.0, 1.0, 0.0)], 1.0).unwrap();
/// // 4 units wide on a square image: the height holds 4 / 0.85.
/// let Projection::Orthographic { height, .. } = fitted.projection else { panic!() };
/// assert!((height - 4.0 / 0.85).abs() < 1e-5);
/// ```
pub fn fitted(camera: &Camera, points: &[Vec3], aspect: f32) -> Option<Camera> {
    let (first, rest) = points.split_first()?;
    let (min, max) = rest.iter().fold((*first, *first), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    let back = (camera.eye - camera.target).try_normalize()?;
    let right = camera.up.cross(back).try_normalize()?;
    let up = back.cross(right);
    // Room in front of the nearest point for the near plane, whatever the content's size.
    let pad = ((max - min).length() * 0.05).max(1e-3);
    let mut centre = (min + max) * 0.5;
    // A few rounds of centring: the first distance is for the box centre; each round
    // moves the centre sideways to the middle of what the image shows, so the
    // margins come out even (perspective makes the near side of a box look bigger).
    for _ in 0..CENTRING_ROUNDS {
        let (distance, projection) =
            fit_distance(camera.projection, &basis_coords(points, centre, right, up, back), aspect, pad);
        let shift = screen_middle(projection, &basis_coords(points, centre, right, up, back), distance);
        centre += right * shift.x + up * shift.y;
    }
    let local = basis_coords(points, centre, right, up, back);
    let (distance, projection) = fit_distance(camera.projection, &local, aspect, pad);
    Some(Camera { eye: centre + back * distance, target: centre, up: camera.up, projection })
}

/// Rounds of re-centring in [`fitted`].
const CENTRING_ROUNDS: usize = 3;

/// The points in the camera basis about `centre`: (right, up, back).
fn basis_coords(points: &[Vec3], centre: Vec3, right: Vec3, up: Vec3, back: Vec3) -> Vec<Vec3> {
    points
        .iter()
        .map(|&p| {
            let d = p - centre;
            Vec3::new(d.dot(right), d.dot(up), d.dot(back))
        })
        .collect()
}

/// The eye distance (along `back` from the centre) and the projection that hold every point.
fn fit_distance(projection: Projection, local: &[Vec3], aspect: f32, pad: f32) -> (f32, Projection) {
    let (z_min, z_max) = local.iter().fold((0.0_f32, 0.0_f32), |(lo, hi), p| (lo.min(p.z), hi.max(p.z)));
    match projection {
        Projection::Perspective { fovy, .. } => {
            let tan_y = trig::tan(fovy * 0.5) * FIT_SHARE;
            let tan_x = tan_y * aspect;
            let needed = local
                .iter()
                .map(|p| p.z + (p.x.abs() / tan_x).max(p.y.abs() / tan_y))
                .fold(z_max + pad, f32::max);
            let near = (needed - z_max) * 0.5;
            let far = (needed - z_min) + pad;
            (needed, Projection::Perspective { fovy, near, far })
        }
        Projection::Orthographic { .. } => {
            let half = local.iter().map(|p| p.y.abs().max(p.x.abs() / aspect)).fold(0.0_f32, f32::max);
            let height = (2.0 * half / FIT_SHARE).max(1e-3);
            let distance = z_max + 2.0 * pad;
            (distance, Projection::Orthographic { height, near: pad, far: distance - z_min + pad })
        }
    }
}

/// How far (right, up, in world units at the centre's depth) the middle of the
/// points' image lies from the image centre.
fn screen_middle(projection: Projection, local: &[Vec3], distance: f32) -> glam::Vec2 {
    let on_screen = |p: &Vec3| match projection {
        // Tangents of the angle off the view axis, scaled back to the centre's depth.
        Projection::Perspective { .. } => glam::Vec2::new(p.x, p.y) / (distance - p.z) * distance,
        Projection::Orthographic { .. } => glam::Vec2::new(p.x, p.y),
    };
    let Some(first) = local.first().map(on_screen) else { return glam::Vec2::ZERO };
    let (lo, hi) = local.iter().map(on_screen).fold((first, first), |(lo, hi), s| (lo.min(s), hi.max(s)));
    (lo + hi) * 0.5
}
