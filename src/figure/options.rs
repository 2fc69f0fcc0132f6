//! How a figure is rendered differently from what its preset file says:
//! the overrides `gimbal figure` takes on the command line.

use crate::scene::Scene;

/// Overrides applied to a preset's scene before it renders; `None` keeps the file's value.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FigureOptions {
    /// Image size in pixels, `(width, height)`.
    pub size: Option<(u32, u32)>,
}

impl FigureOptions {
    /// Applies the overrides to `scene`; sizes are checked when a frame renders.
    pub fn apply(&self, scene: &mut Scene) {
        let mut settings = *scene.settings();
        if let Some((width, height)) = self.size {
            (settings.width, settings.height) = (width, height);
        }
        scene.set_settings(settings);
    }

    /// The command-line flags that give these overrides (`--size 320x180`), for the gallery's commands.
    pub fn flags(&self) -> String {
        let mut flags = String::new();
        if let Some((width, height)) = self.size {
            flags.push_str(&format!(" --size {width}x{height}"));
        }
        flags
    }
}
