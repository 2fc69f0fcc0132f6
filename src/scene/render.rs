//! Rendering a scene frame: its passes (surfaces, then any wireframe the
//! caller asks for), then the wireframe overlays of the objects whose scene
//! entry says `wireframe = true` (drawn over the shaded image, hidden lines
//! removed with the frame's depth buffer), then the figure overlays in file
//! order, depth-tested against the same buffer. Translucent surfaces are blended
//! in after the opaque ones, and the figure lines (dots, arcs, plane outlines,
//! dashed ghosts) come after the overlays (`figure_render`); the text (labels,
//! captions, legend, the step caption) is drawn last, over everything.

use super::Scene;
use super::error::SceneError;
use super::figure_render;
use super::figure_style::styled_overlays;
use super::overlays::draw_overlays;
use super::texts::{TextTarget, default_text_color, draw_texts, halo_color, label_boxes};
use crate::overlay::{WireframeStyle, draw_wireframe};
use crate::passes::Options;
use crate::raster::Rendered;

/// Renders frame `index` of `scene` with `options`.
pub(super) fn render_frame(scene: &Scene, index: u32, options: &Options) -> Result<Rendered, SceneError> {
    let frame = scene.frame(index)?;
    let world = scene.world_matrices(index)?;
    let mut rendered = figure_render::surfaces(scene, &frame, &world, index, options)?;
    let view_projection = frame.projection * frame.view;
    let line_scale = scene.figure.line_scale(rendered.color.height());
    let mut style = WireframeStyle::default();
    style.line.width *= line_scale;
    let already_drawn = |i: &usize| options.wireframe.as_ref().is_some_and(|w| w.items.contains(i));
    for item in
        scene.wireframe_items().iter().filter(|i| !already_drawn(i)).filter_map(|&i| frame.items.get(i))
    {
        let Rendered { color, depth } = &mut rendered;
        draw_wireframe(color, Some(depth), item.mesh, view_projection * item.model, &style)
            .map_err(|source| SceneError::Overlay { frame: index, source })?;
    }
    if !scene.overlays().is_empty() {
        let overlays = styled_overlays(scene.overlays(), line_scale, scene.figure.theme);
        let Rendered { color, depth } = &mut rendered;
        draw_overlays(color, Some(depth), &overlays, &world, view_projection)
            .map_err(|source| SceneError::FigureOverlay { frame: index, source })?;
    }
    figure_render::lines(scene, &mut rendered, &world, view_projection, index, line_scale)?;
    if !scene.texts().is_empty() {
        let Rendered { color, depth } = &mut rendered;
        let target = TextTarget {
            scale: scene.figure.pixels_per_point(color.height()),
            depth: Some(depth),
            default_color: text_ink(scene),
            halo_color: text_halo(scene),
            frame: index,
            legible_on: legible_background(scene),
            legible_labels: legible_labels(scene),
        };
        draw_texts(color, scene.texts(), &world, view_projection, &target)
            .map_err(|source| SceneError::Text { frame: index, source })?;
    }
    Ok(rendered)
}

impl Scene {
    /// Where each label of frame `index` lands on the image, as drawn: its
    /// source text and box in pixels, labels a surface hides (and removes) left
    /// out. For checking that labels keep clear of each other and of the lines.
    ///
    /// ```
    /// let text = "[output]\nsize = [64, 48]\n[[label]]\ntext = 'p'\nat = [0.0, 0.0, 0.0]\nside = \"center\"\n";
    /// let scene = gimbal::scene::Scene::parse("s.toml", text).unwrap();
    /// let boxes = scene.label_boxes(0).unwrap();
    /// assert_eq!(boxes.len(), 1);
    /// let (source, rect) = &boxes[0];
    /// assert_eq!(source, "p");
    /// assert!((rect.centre().x - 32.0).abs() < 1.0); // centred on the origin's projection
    /// ```
    pub fn label_boxes(&self, index: u32) -> Result<Vec<(String, crate::text::TextBox)>, SceneError> {
        let rendered = render_frame(self, index, &Options::default())?;
        let frame = self.frame(index)?;
        let world = self.world_matrices(index)?;
        let size = (rendered.color.width(), rendered.color.height());
        let target = TextTarget {
            scale: self.figure.pixels_per_point(size.1),
            depth: Some(&rendered.depth),
            default_color: text_ink(self),
            halo_color: text_halo(self),
            frame: index,
            legible_on: legible_background(self),
            legible_labels: legible_labels(self),
        };
        label_boxes(size, self.texts(), &world, frame.projection * frame.view, &target)
            .map_err(|source| SceneError::Text { frame: index, source })
    }
}

/// The text's default colour: the dark theme's near-white ink (also on a
/// transparent background, which goes onto a dark slide), else black or white
/// against the background the frame was drawn on (not the file's, which the
/// theme may have replaced).
pub(crate) fn text_ink(scene: &Scene) -> crate::color::LinearRgba {
    if scene.figure.theme == super::figure::Theme::Dark {
        let black = crate::color::LinearRgba::opaque(glam::Vec3::ZERO);
        return super::figure_style::themed(black, super::figure::Theme::Dark);
    }
    default_text_color(super::figure_style::output_settings(scene).background)
}

/// A figure's text keeps WCAG contrast 4.5:1 with the background it is drawn on
/// (the halo's colour: the background, the dark grey of a transparent dark figure,
/// white of a transparent light one); a plain scene draws its colours as given.
pub(crate) fn legible_background(scene: &Scene) -> Option<glam::Vec3> {
    scene.figure.in_points.then(|| text_halo(scene).rgb)
}

/// Whether labels, too, keep 4.5:1 ([`TextTarget::legible_labels`]): in a dark figure.
pub(crate) fn legible_labels(scene: &Scene) -> bool {
    scene.figure.in_points && scene.figure.theme == super::figure::Theme::Dark
}

/// The colour of a label's halo (`halo = true`): the background the frame was
/// drawn on, and the dark theme's grey on a transparent dark-theme figure.
pub(crate) fn text_halo(scene: &Scene) -> crate::color::LinearRgba {
    let background = super::figure_style::output_settings(scene).background;
    if scene.figure.theme == super::figure::Theme::Dark
        && background == crate::raster::Background::Transparent
    {
        let [r, g, b] = super::figure::DARK_BACKGROUND.map(crate::color::srgb8_to_linear);
        return crate::color::LinearRgba::opaque(glam::Vec3::new(r, g, b));
    }
    halo_color(background)
}
