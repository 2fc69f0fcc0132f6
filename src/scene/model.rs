//! The scene file as written: serde structs that mirror the TOML one to one.
//!
//! Every table denies unknown keys, so a misspelt key is an error with its line
//! and column rather than a silently ignored setting. Values that need checking
//! after parsing (op strings, colors, angles, names) are kept [`Spanned`] so the
//! checks in the loader (`scene::load`) can point at them. The meaning of each key is in
//! docs/scene-format.md.

use serde::Deserialize;
use toml::Spanned;

/// A whole scene file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// `[output]`: image size, samples, background, culling.
    #[serde(default)]
    pub output: OutputSpec,
    /// `[camera]`.
    #[serde(default)]
    pub camera: CameraSpec,
    /// `[[light]]` tables; none means gimbal's default lighting.
    #[serde(default, rename = "light")]
    pub lights: Vec<Spanned<LightSpec>>,
    /// `[[object]]` tables.
    #[serde(default, rename = "object")]
    pub objects: Vec<Spanned<ObjectSpec>>,
    /// `[animation]`, absent for a still image.
    pub animation: Option<Spanned<AnimationSpec>>,
    /// `[golden]`: how the golden suite uses this scene.
    pub golden: Option<Spanned<GoldenSpec>>,
}

/// `[golden]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoldenSpec {
    /// Which frame the golden image shows.
    pub frame: Option<Spanned<u32>>,
    /// Per-channel threshold, 0..=255.
    pub threshold: Option<u8>,
    /// At most this many differing pixels.
    pub max_diff_pixels: Option<u64>,
    /// At most this fraction of differing pixels, 0..=1.
    pub max_diff_ratio: Option<Spanned<f64>>,
    /// Ignore anti-aliased edges.
    #[serde(default)]
    pub aa: bool,
    /// Why the comparison is not exact.
    pub reason: Option<String>,
}

/// `[output]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// `[width, height]` in pixels.
    #[serde(default = "default_size")]
    pub size: Spanned<[u32; 2]>,
    /// `"transparent"`, `"#rrggbb"` or `"#rrggbbaa"`.
    pub background: Option<Spanned<String>>,
    /// Samples per pixel: 1, 4 or 16.
    pub ssaa: Option<Spanned<u32>>,
    /// Face culling.
    #[serde(default)]
    pub cull: CullSpec,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self { size: default_size(), background: None, ssaa: None, cull: CullSpec::default() }
    }
}

fn default_size() -> Spanned<[u32; 2]> {
    Spanned::new(0..0, [960, 540])
}

/// `cull = "back" | "front" | "none"`.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum CullSpec {
    /// Discard back faces.
    #[default]
    Back,
    /// Discard front faces.
    Front,
    /// Keep both.
    None,
}

/// `[camera]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Where the camera is.
    #[serde(default = "default_eye")]
    pub eye: Spanned<[f32; 3]>,
    /// The point it looks at.
    #[serde(default = "default_target")]
    pub target: Spanned<[f32; 3]>,
    /// Which way is up (need not be perpendicular to the view direction).
    #[serde(default = "default_up")]
    pub up: Spanned<[f32; 3]>,
    /// Vertical field of view with a unit, as `"40deg"`; perspective.
    pub fov: Option<Spanned<String>>,
    /// View height in world units; orthographic instead of perspective.
    pub ortho: Option<Spanned<f32>>,
    /// Near clip distance.
    #[serde(default = "default_near")]
    pub near: Spanned<f32>,
    /// Far clip distance.
    #[serde(default = "default_far")]
    pub far: Spanned<f32>,
}

impl Default for CameraSpec {
    fn default() -> Self {
        Self {
            eye: default_eye(),
            target: default_target(),
            up: default_up(),
            fov: None,
            ortho: None,
            near: default_near(),
            far: default_far(),
        }
    }
}

fn default_eye() -> Spanned<[f32; 3]> {
    Spanned::new(0..0, [0.0, 0.0, 5.0])
}
fn default_target() -> Spanned<[f32; 3]> {
    Spanned::new(0..0, [0.0; 3])
}
fn default_up() -> Spanned<[f32; 3]> {
    Spanned::new(0..0, [0.0, 1.0, 0.0])
}
fn default_near() -> Spanned<f32> {
    Spanned::new(0..0, 0.1)
}
fn default_far() -> Spanned<f32> {
    Spanned::new(0..0, 100.0)
}

/// One `[[light]]`. A flat struct rather than a tagged enum so that toml keeps
/// the spans of its values; the loader (`scene::load`) checks which keys each kind takes.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightSpec {
    /// `"directional"`, `"point"` or `"ambient"`.
    pub kind: LightKind,
    /// Directional: the direction the light travels.
    pub direction: Option<Spanned<[f32; 3]>>,
    /// Point: where the light is.
    pub position: Option<Spanned<[f32; 3]>>,
    /// `"#rrggbb"` (sRGB), default white.
    pub color: Option<Spanned<String>>,
    /// Multiplies the color, default 1.
    pub intensity: Option<Spanned<f32>>,
}

/// `kind` of a light.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum LightKind {
    /// Parallel rays along `direction`.
    Directional,
    /// Rays from `position`.
    Point,
    /// Light from everywhere, added to every lit surface.
    Ambient,
}

/// One `[[object]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    /// A unique name, used by `parent` and animation tracks.
    pub name: Spanned<String>,
    /// An OBJ file, relative to the scene file.
    pub mesh: Option<Spanned<String>>,
    /// A built-in mesh: `"cube"`, `"letter_f"`, ...
    pub primitive: Option<Spanned<String>>,
    /// Overrides the mesh's diffuse color, `"#rrggbb"` (sRGB).
    pub color: Option<Spanned<String>>,
    /// How the surface is shaded.
    #[serde(default)]
    pub shading: ShadingSpec,
    /// Op strings, applied in the order listed.
    #[serde(default)]
    pub transform: Vec<Spanned<String>>,
    /// The object whose frame this one's transform is relative to.
    pub parent: Option<Spanned<String>>,
    /// Draw the triangle edges over the surface.
    #[serde(default)]
    pub wireframe: bool,
}

/// `shading = "unlit" | "flat" | "gouraud" | "phong" | "normals"`.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum ShadingSpec {
    /// The material color.
    Unlit,
    /// Face normals.
    Flat,
    /// Lighting per vertex.
    Gouraud,
    /// Lighting per sample.
    #[default]
    Phong,
    /// The normal as a color.
    Normals,
}

/// `[animation]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnimationSpec {
    /// Number of frames, numbered `0..frames`.
    pub frames: Spanned<u32>,
    /// Frames per second of GIF and APNG output.
    #[serde(default = "default_fps")]
    pub fps: Spanned<f32>,
    /// `[[animation.track]]` tables.
    #[serde(default, rename = "track")]
    pub tracks: Vec<Spanned<TrackSpec>>,
}

fn default_fps() -> Spanned<f32> {
    Spanned::new(0..0, 24.0)
}

/// One `[[animation.track]]`: keyframes of one property of one object or the camera.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackSpec {
    /// An object's name, or `"camera"`.
    pub target: Spanned<String>,
    /// Which property the keys set.
    pub property: PropertySpec,
    /// How rotations move between keys (rotation tracks only).
    pub interpolation: Option<Spanned<InterpolationSpec>>,
    /// How time runs between keys.
    #[serde(default)]
    pub timing: TimingSpec,
    /// The keyframes, in increasing frame order.
    pub keys: Vec<Spanned<KeySpec>>,
}

/// `property = "translation" | "rotation" | "scale"`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum PropertySpec {
    /// A translation `[x, y, z]` (for the camera: the eye position).
    Translation,
    /// A rotation (for the camera: an orbit of the eye about the target).
    Rotation,
    /// A per-axis scale `[x, y, z]` or a uniform scale.
    Scale,
}

/// `interpolation = "slerp" | "nlerp" | "lerp" | "euler"`.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum InterpolationSpec {
    /// Spherical linear interpolation: constant angular speed.
    #[default]
    Slerp,
    /// Normalized LERP along the shorter arc.
    Nlerp,
    /// The lecture's LERP: normalized, without the shortest-arc flip.
    Lerp,
    /// Each Euler angle interpolated on its own (keys must be Euler triples).
    Euler,
}

/// `timing = "linear" | "ease-in-out"`.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum TimingSpec {
    /// Constant speed between keys.
    #[default]
    Linear,
    /// Slow at each key, fastest half way (smoothstep).
    EaseInOut,
}

/// One key: a frame number and exactly one value.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KeySpec {
    /// The frame this key sits on.
    pub frame: Spanned<u32>,
    /// Translation or scale: `[x, y, z]`.
    pub value: Option<Spanned<[f32; 3]>>,
    /// Scale: one number for all axes.
    pub uniform: Option<Spanned<f32>>,
    /// Rotation: a unit quaternion `[x, y, z, w]`.
    pub quat: Option<Spanned<[f32; 4]>>,
    /// Rotation: an axis, with `angle`.
    pub axis: Option<Spanned<[f32; 3]>>,
    /// Rotation: the angle about `axis`, as `"90deg"`.
    pub angle: Option<Spanned<String>>,
    /// Rotation: `"ORDER A1 A2 A3 [extrinsic|intrinsic]"`, as the `euler` op.
    pub euler: Option<Spanned<String>>,
}
