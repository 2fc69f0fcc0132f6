//! A reusable frame context: what one frame needs besides its pixels, kept from
//! frame to frame so that an animation, a viewer or a benchmark renders its steady
//! frames without allocating.
//!
//! The large per-frame buffers (clip-space vertices, set-up triangles, bins, tile
//! samples) already come back from process-wide pools and per-thread scratch; what
//! a [`Renderer`] adds is the small per-item lists (the prepared items, their
//! materials, the lights), which borrow the frame's meshes and so cannot live in a
//! pool: they are emptied after each frame and refilled by the next.

use super::prepare::Spare;
use super::{Frame, Pass, RenderError, Rendered, render_pass};

/// Renders frames one after another, reusing its buffers between them.
///
/// [`render`](super::render), [`render_into`](super::render_into) and
/// [`render_depth`](super::render_depth) use one per thread (so a scene's
/// animation, rendered frame by frame on one thread, reuses it too); keep your own
/// to say so explicitly. The output is the same either way, byte for byte.
///
/// ```
/// use glam::{Mat4, Vec3};
/// use gimbal::mesh::primitives::cube;
/// use gimbal::raster::{DrawItem, Frame, Rendered, Renderer, Settings, Shading, render};
/// let cube = cube();
/// let mut frame = Frame {
///     items: vec![DrawItem { mesh: &cube, model: Mat4::IDENTITY, shading: Shading::Phong, color: None }],
///     view: Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0)),
///     projection: glam::camera::rh::proj::directx::perspective(0.8, 1.0, 0.1, 20.0),
///     lighting: Default::default(),
///     settings: Settings { width: 32, height: 32, ..Settings::default() },
/// };
/// let (mut renderer, mut target) = (Renderer::new(), Rendered::new(32, 32).unwrap());
/// for step in 0..3 {
///     frame.items[0].model = Mat4::from_rotation_y(0.3 * step as f32);
///     renderer.render_into(&frame, &mut target).unwrap();
///     assert_eq!(target.color, render(&frame).unwrap().color);
/// }
/// ```
#[derive(Debug, Default)]
pub struct Renderer {
    spare: Spare,
}

impl Renderer {
    /// A renderer with nothing kept yet: its first frame allocates what later ones reuse.
    pub fn new() -> Self {
        Self::default()
    }

    /// Renders `frame` into a new image, as [`render`](super::render).
    ///
    /// # Errors
    /// As [`render`](super::render).
    pub fn render(&mut self, frame: &Frame) -> Result<Rendered, RenderError> {
        let mut rendered = Rendered::new(frame.settings.width, frame.settings.height)?;
        self.render_into(frame, &mut rendered)?;
        Ok(rendered)
    }

    /// Renders `frame` into `target`, as [`render_into`](super::render_into): with a
    /// target of the frame's size, a steady frame allocates nothing.
    ///
    /// # Errors
    /// As [`render`](super::render).
    pub fn render_into(&mut self, frame: &Frame, target: &mut Rendered) -> Result<(), RenderError> {
        render_pass(frame, target, Pass::Shaded, true, &mut self.spare)
    }

    /// Renders `frame`'s colour into `target` as [`Renderer::render_into`] does,
    /// byte for byte, but keeps no depth image: `target.depth` is left empty
    /// (0×0, its buffer kept for a later frame), and the tiles' depth never leaves
    /// them. For frames whose depth nobody reads (a benchmark, a viewer, a plain
    /// picture): at 1920×1080 that is 8 MiB a frame less written to memory, the
    /// colour's own size. A frame with meshes' lines or points keeps its depth
    /// (they are depth-tested against it), as `render_into` does.
    ///
    /// ```
    /// use gimbal::mesh::primitives::cube;
    /// use gimbal::raster::{DrawItem, Frame, Rendered, Renderer, Settings, Shading, render};
    /// let cube = cube();
    /// let frame = Frame {
    ///     items: vec![DrawItem { mesh: &cube, model: glam::Mat4::IDENTITY, shading: Shading::Phong, color: None }],
    ///     view: glam::Mat4::from_translation(glam::Vec3::new(0.0, 0.0, -5.0)),
    ///     projection: glam::camera::rh::proj::directx::perspective(0.8, 1.0, 0.1, 20.0),
    ///     lighting: Default::default(),
    ///     settings: Settings { width: 32, height: 32, ..Settings::default() },
    /// };
    /// let mut target = Rendered::new(32, 32).unwrap();
    /// Renderer::new().render_color_into(&frame, &mut target).unwrap();
    /// assert_eq!(target.color, render(&frame).unwrap().color);
    /// assert_eq!((target.depth.width, target.depth.height, target.depth.depth.len()), (0, 0, 0));
    /// ```
    ///
    /// # Errors
    /// As [`render`](super::render).
    pub fn render_color_into(&mut self, frame: &Frame, target: &mut Rendered) -> Result<(), RenderError> {
        render_pass(frame, target, Pass::Shaded, false, &mut self.spare)
    }

    /// Renders only `frame`'s depth into a new image, as [`render_depth`](super::render_depth).
    ///
    /// # Errors
    /// As [`render`](super::render).
    pub fn render_depth(&mut self, frame: &Frame) -> Result<Rendered, RenderError> {
        let mut rendered = Rendered::new(frame.settings.width, frame.settings.height)?;
        render_pass(frame, &mut rendered, Pass::DepthOnly, true, &mut self.spare)?;
        Ok(rendered)
    }
}

thread_local! {
    /// The renderer of the one-shot functions on this thread.
    static THIS_THREADS: std::cell::Cell<Renderer> = std::cell::Cell::new(Renderer::new());
}

/// Runs `f` with this thread's renderer. It is taken out for the call, not
/// borrowed: a render started while this one waits (rayon may run another task
/// on this thread meanwhile) gets a fresh renderer instead of a borrow error.
pub(crate) fn with_this_threads<R>(f: impl FnOnce(&mut Renderer) -> R) -> R {
    let mut renderer = THIS_THREADS.take();
    let result = f(&mut renderer);
    THIS_THREADS.set(renderer);
    result
}
