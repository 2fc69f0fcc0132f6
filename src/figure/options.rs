//! How a figure is rendered differently from what its preset file says:
//! the overrides `gimbal figure` takes on the command line.

use super::error::FigureError;
use crate::scene::Scene;
use crate::scene::figure::Theme;

/// Overrides applied to a preset's scene before it renders; `None` (and `false`) keeps the file's value.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FigureOptions {
    /// Image size in pixels, `(width, height)`, before the scale.
    pub size: Option<(u32, u32)>,
    /// Multiplies the image size, line widths, dot sizes and text (2 for a retina slide).
    pub scale: Option<f32>,
    /// Light or dark slide colours.
    pub theme: Option<Theme>,
    /// A transparent background whatever the theme or the file says.
    pub transparent: bool,
}

impl FigureOptions {
    /// Only a size: how the tests and the gallery render small.
    pub fn sized(width: u32, height: u32) -> Self {
        Self { size: Some((width, height)), ..Self::default() }
    }

    /// Applies the overrides to `scene`; a scale that makes the image too large is an error.
    pub fn apply(&self, scene: &mut Scene) -> Result<(), FigureError> {
        let mut settings = *scene.settings();
        if let Some((width, height)) = self.size {
            (settings.width, settings.height) = (width, height);
        }
        scene.set_settings(settings);
        // A preset is a figure: its lines scale with the image like its text.
        scene.set_sizes_in_points();
        if let Some(scale) = self.scale {
            scene.set_figure_scale(scale)?;
        }
        if let Some(theme) = self.theme {
            scene.set_theme(theme);
        }
        if self.transparent {
            scene.set_transparent(true);
        }
        Ok(())
    }

    /// The command-line flags that give these overrides (`--size 320x180 --theme dark`), for the gallery's commands.
    pub fn flags(&self) -> String {
        let mut flags = String::new();
        if let Some((width, height)) = self.size {
            flags.push_str(&format!(" --size {width}x{height}"));
        }
        if let Some(scale) = self.scale {
            flags.push_str(&format!(" --scale {scale}"));
        }
        match self.theme {
            Some(Theme::Dark) => flags.push_str(" --theme dark"),
            Some(Theme::Light) => flags.push_str(" --theme light"),
            None => {}
        }
        if self.transparent {
            flags.push_str(" --transparent");
        }
        flags
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_name_every_override() {
        assert_eq!(FigureOptions::default().flags(), "");
        let all = FigureOptions {
            size: Some((320, 180)),
            scale: Some(2.0),
            theme: Some(Theme::Dark),
            transparent: true,
        };
        assert_eq!(all.flags(), " --size 320x180 --scale 2 --theme dark --transparent");
    }
}
