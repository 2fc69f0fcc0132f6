//! Scene files: output, camera, lights and objects in TOML, object
//! hierarchies, and keyframe animation.
//!
//! The format is documented key by key in docs/scene-format.md. Transforms are
//! the same op strings `gimbal matrix` takes, applied in the listed order.
//!
//! ```
//! use gimbal::scene::Scene;
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("tiny.toml");
//! std::fs::write(&path, r#"
//! [output]
//! size = [32, 24]
//!
//! [[object]]
//! name = "base"
//! transform = ["translate 1 0 0"]
//!
//! [[object]]
//! name = "arm"
//! parent = "base"
//! transform = ["scale 2"]
//! "#).unwrap();
//! let scene = Scene::load(&path).unwrap();
//! assert_eq!(scene.frame_count(), 1);
//! let world = scene.world_matrices(0).unwrap();
//! // The arm's world matrix is its parent's times its own.
//! assert_eq!(world[1], world[0] * glam::Mat4::from_scale(glam::Vec3::splat(2.0)));
//! ```

pub mod animation;
mod build;
pub mod camera_pose;
mod error;
pub mod figure;
mod figure_camera;
pub(crate) mod figure_model;
pub(crate) mod figure_render;
pub(crate) mod figure_style;
mod golden;
mod golden_scenes;
pub mod hierarchy;
mod load;
pub(crate) mod model;
mod object;
pub mod overlays;
mod panels;
pub mod primitive;
mod range;
pub(crate) mod render;
pub(crate) mod text_model;
pub mod texts;
pub mod units;

use std::path::{Path, PathBuf};

use animation::Animation;

use crate::camera::Camera;
use glam::Mat4;

pub use error::{Location, SceneError};
pub use golden::GoldenSettings;
pub use golden_scenes::{GOLDEN_SCENES_DIR, GoldenScenes, GoldenScenesError};
pub use load::{MAX_FRAMES, MAX_SIDE};
pub use object::SceneObject;
pub use range::{RangeError, check_range, parse_range};

use crate::light::Lighting;
use crate::mesh::Mesh;
use crate::raster::{Frame, Settings};

/// A validated scene, with its meshes loaded (each file once).
///
/// # Guarantees
/// Every op parsed and built a finite, invertible matrix; every parent exists
/// and the hierarchy has no cycle; every mesh loaded; animation keys are in
/// range and increasing.
#[derive(Debug, Clone)]
pub struct Scene {
    path: PathBuf,
    /// The file's one-line `description`, when it has one.
    description: Option<String>,
    /// `[output] raster`: the surface algorithm of each side-by-side panel, when the file says.
    raster: Option<Vec<crate::passes::Raster>>,
    settings: Settings,
    camera: Camera,
    lighting: Lighting,
    objects: Vec<SceneObject>,
    /// Object indices with every parent before its children.
    order: Vec<usize>,
    animation: Option<Animation>,
    meshes: Vec<Mesh>,
    golden: GoldenSettings,
    /// `[[axes]]`, `[[arrow]]`, `[grid]` and `[[path]]`, in file order.
    overlays: Vec<overlays::SceneOverlay>,
    /// Labels, captions, the legend and step captions.
    texts: texts::SceneTexts,
    /// Dots, arcs, planes, ghosts, 2D mode, theme and scale.
    figure: figure::Figure,
    /// The scene file and every mesh, library and texture file it read.
    input_files: Vec<PathBuf>,
}

impl Scene {
    /// Reads, parses and validates a scene file; mesh paths are relative to its folder.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, SceneError> {
        load::load(path.as_ref())
    }

    /// Validates scene text as if read from `path` (used for locations in
    /// errors and to resolve mesh paths).
    ///
    /// ```
    /// let error = gimbal::scene::Scene::parse("s.toml", "[output]\nsize = [0, 10]\n").unwrap_err();
    /// assert!(error.to_string().starts_with("s.toml:2:8: image size 0×10"), "{error}");
    /// ```
    pub fn parse(path: impl AsRef<Path>, source: &str) -> Result<Self, SceneError> {
        load::parse(path.as_ref(), source)
    }

    /// The scene file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The scene file and every file its meshes were read from (OBJ, MTL,
    /// textures): the files an output must not overwrite.
    pub fn input_files(&self) -> &[PathBuf] {
        &self.input_files
    }

    /// The scene's one-line `description` (what a figure shows), when the file gives one.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// `[output] raster`: the surface algorithm of each panel, left to right,
    /// when the file names it (then it wins over the options a caller passes).
    pub fn raster(&self) -> Option<&[crate::passes::Raster]> {
        self.raster.as_deref()
    }

    /// Frames in the scene: the animation's frame count, 1 for a still.
    pub fn frame_count(&self) -> u32 {
        self.animation.as_ref().map_or(1, |a| a.frames)
    }

    /// Frames per second for GIF and APNG (24 when the scene has no animation).
    pub fn fps(&self) -> f32 {
        self.animation.as_ref().map_or(24.0, |a| a.fps)
    }

    /// Image size, samples, background and culling.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The camera before animation.
    ///
    /// # Guarantees
    /// `eye != target`, `up` is not parallel to `target - eye`, every value is
    /// finite, `near < far` (and `near > 0` in perspective); [`Camera::view`]
    /// succeeds, and so does [`Camera::projection_matrix`] at the output's
    /// aspect ratio.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The lights.
    pub fn lighting(&self) -> &Lighting {
        &self.lighting
    }

    /// The objects, in file order.
    pub fn objects(&self) -> &[SceneObject] {
        &self.objects
    }

    /// The animation, if any.
    pub fn animation(&self) -> Option<&Animation> {
        self.animation.as_ref()
    }

    /// How the golden suite renders and compares this scene (`[golden]`;
    /// frame 0, exact, when the table is absent).
    pub fn golden(&self) -> &GoldenSettings {
        &self.golden
    }

    /// The figure overlays (`[[axes]]`, `[[arrow]]`, `[grid]`, `[[path]]`) in
    /// file order, drawn over every frame after the surfaces and wireframes.
    pub fn overlays(&self) -> &[overlays::SceneOverlay] {
        &self.overlays
    }

    /// The labels, captions, legend and step captions, drawn over every frame after the overlays.
    pub fn texts(&self) -> &texts::SceneTexts {
        &self.texts
    }

    /// The loaded meshes that [`SceneObject::mesh`] indexes.
    pub fn meshes(&self) -> &[Mesh] {
        &self.meshes
    }

    /// Every object's world matrix at `frame`, in file order.
    pub fn world_matrices(&self, frame: u32) -> Result<Vec<Mat4>, SceneError> {
        build::world(self, frame)
    }

    /// The camera at `frame`, after animation ([`camera_pose::posed`]).
    pub fn camera_at(&self, frame: u32) -> Result<Camera, SceneError> {
        build::camera(self, frame)
    }

    /// What the rasterizer draws for frame `frame` (`0..frame_count()`).
    /// Objects without a mesh (groups) only place their children.
    pub fn frame(&self, frame: u32) -> Result<Frame<'_>, SceneError> {
        build::frame(self, frame)
    }

    /// Renders frame `frame` (`0..frame_count()`): the rasterizer, then the
    /// wireframe overlays of objects with `wireframe = true`, then the figure
    /// overlays ([`Scene::overlays`]).
    ///
    /// ```
    /// let scene = gimbal::scene::Scene::parse("s.toml", r##"
    /// [output]
    /// size = [16, 16]
    /// background = "#000000"
    /// ssaa = 1
    /// [[object]]
    /// name = "box"
    /// primitive = "cube"
    /// shading = "unlit"
    /// color = "#ffffff"
    /// "##).unwrap();
    /// let image = scene.render(0).unwrap().color;
    /// // The cube, 2 units wide seen from 5 units away, covers the centre only.
    /// assert_eq!(image.pixel(8, 8).unwrap().red(), 255);
    /// assert_eq!(image.pixel(0, 0).unwrap().red(), 0);
    /// ```
    pub fn render(&self, frame: u32) -> Result<crate::raster::Rendered, SceneError> {
        panels::render(self, frame, &crate::passes::Options::default())
    }

    /// Renders frame `frame` with [`passes::Options`](crate::passes::Options) (painter's algorithm,
    /// line drawing, wireframe over the items listed there); objects with
    /// `wireframe = true` still get their own overlay. A scene whose `[output]`
    /// names its `raster` is drawn by that algorithm (or those, side by side)
    /// whatever `options.raster` says.
    pub fn render_with(
        &self,
        frame: u32,
        options: &crate::passes::Options,
    ) -> Result<crate::raster::Rendered, SceneError> {
        panels::render(self, frame, options)
    }

    /// Replaces the output settings (image size, samples, background, culling),
    /// as `gimbal render --size` does. The size is checked when a frame renders.
    pub fn set_settings(&mut self, settings: Settings) {
        self.settings = settings;
        // A fitted camera depends on the aspect ratio; the fit itself succeeded at load.
        if self.figure.fit {
            let _ = self.frame_camera();
        }
    }

    /// How many objects have a mesh, i.e. how many items [`Scene::frame`] draws.
    pub fn drawn_object_count(&self) -> usize {
        self.objects.iter().filter(|o| o.mesh.is_some()).count()
    }

    /// The frames in `range` (numbered as in the whole sequence), rendered one at
    /// a time and in order as the iterator is advanced, with `options` as
    /// [`Scene::render_with`] takes them: an animation is streamed to its outputs
    /// (`gimbal render --gif`, `--frames`) without holding every frame.
    ///
    /// # Errors
    /// A range outside the animation, before anything renders; then each item
    /// carries its own frame's error.
    ///
    /// ```
    /// let scene = gimbal::scene::Scene::parse("s.toml", "[output]\nsize = [8, 8]\n[animation]\nframes = 3\n").unwrap();
    /// let options = gimbal::passes::Options::default();
    /// let indices: Vec<u32> = scene.render_range(1..3, &options).unwrap().map(|(i, _)| i).collect();
    /// assert_eq!(indices, vec![1, 2]);
    /// assert!(scene.render_range(2..4, &options).is_err());
    /// ```
    pub fn render_range<'a>(
        &'a self,
        range: std::ops::Range<u32>,
        options: &'a crate::passes::Options,
    ) -> Result<
        impl ExactSizeIterator<Item = (u32, Result<crate::raster::Rendered, SceneError>)> + 'a,
        SceneError,
    > {
        range::check_range(&range, self.frame_count())?;
        Ok(range.map(move |index| (index, self.render_with(index, options))))
    }

    /// Indices into [`Frame::items`] of the objects drawn with a wireframe overlay.
    pub fn wireframe_items(&self) -> Vec<usize> {
        self.objects
            .iter()
            .filter(|o| o.mesh.is_some())
            .enumerate()
            .filter(|(_, o)| o.wireframe)
            .map(|(i, _)| i)
            .collect()
    }
}
