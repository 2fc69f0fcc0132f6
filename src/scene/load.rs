//! Reading a scene file: TOML → [`model`] structs → a validated [`Scene`].
//!
//! Every check happens here, before anything is rendered, and every failure
//! names the file, the line and column of the offending value, and what was
//! expected. Meshes are loaded here too (once each, however many objects use
//! them), so `gimbal check` also catches a broken OBJ.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use glam::{Mat4, Vec3};
use toml::Spanned;

use super::Scene;
use super::animation::{Animation, Channel, Interpolation, Key, RotationKey, Target, Timing, Track};
use super::camera::{Camera, Projection};
use super::error::{Location, SceneError};
use super::golden::GoldenSettings;
use super::hierarchy::evaluation_order;
use super::model::{
    AnimationSpec, CameraSpec, CullSpec, GoldenSpec, InterpolationSpec, KeySpec, LightKind, LightSpec,
    ObjectSpec, OutputSpec, PropertySpec, SceneFile, ShadingSpec, TimingSpec, TrackSpec,
};
use super::object::SceneObject;
use super::primitive::{self, PRIMITIVE_NAMES};
use super::units::parse_angle;
use crate::color::LinearRgba;
use crate::light::{Light, Lighting};
use crate::mesh::Mesh;
use crate::raster::{Background, Cull, Settings, Shading, Ssaa};
use crate::transform::TransformError;
use crate::transform::euler::{Euler, Frame, Order};
use crate::transform::op::Op;
use crate::transform::quaternion::{Quaternion, ROTATION_TOLERANCE};

/// The largest image side a scene may ask for: the rasterizer's limit.
pub const MAX_SIDE: u32 = crate::raster::viewport::MAX_SIDE;
/// The most frames an animation may have.
pub const MAX_FRAMES: u32 = 100_000;

/// Reads and validates the scene file at `path`.
pub(super) fn load(path: &Path) -> Result<Scene, SceneError> {
    let source = std::fs::read_to_string(path)
        .map_err(|source| SceneError::Read { path: path.to_path_buf(), source })?;
    parse(path, &source)
}

/// Validates `source` as the scene file `path` (mesh paths are relative to its folder).
pub(super) fn parse(path: &Path, source: &str) -> Result<Scene, SceneError> {
    let ctx = Ctx { file: path, source };
    let raw: SceneFile = toml::from_str(source).map_err(|e| ctx.toml_error(&e))?;
    let settings = output(&ctx, &raw.output)?;
    let camera = camera(&ctx, &raw.camera, settings.width as f32 / settings.height as f32)?;
    let lighting = lighting(&ctx, &raw.lights)?;
    let mut meshes = MeshCache::default();
    let objects = raw.objects.iter().map(|o| object(&ctx, o, &mut meshes)).collect::<Result<Vec<_>, _>>()?;
    let (objects, order) = link_parents(&ctx, &raw.objects, objects)?;
    let animation = raw.animation.as_ref().map(|a| animation(&ctx, a, &objects)).transpose()?;
    if let (Some(spec), Some(animation)) = (&raw.animation, &animation) {
        check_every_frame(
            &ctx,
            spec.get_ref(),
            animation,
            &camera,
            settings.width as f32 / settings.height as f32,
        )?;
    }
    let frame_count = animation.as_ref().map_or(1, |a| a.frames);
    let golden = raw.golden.as_ref().map(|g| golden(&ctx, g, frame_count)).transpose()?.unwrap_or_default();
    Ok(Scene {
        golden,
        path: path.to_path_buf(),
        settings,
        camera,
        lighting,
        objects,
        order,
        animation,
        meshes: meshes.meshes,
    })
}

/// The file being read, to turn byte spans into line:column.
struct Ctx<'a> {
    file: &'a Path,
    source: &'a str,
}

impl Ctx<'_> {
    /// The place of `span`; the empty span at 0 marks a default value, which
    /// has no place in the file, so the error names the file alone.
    fn at(&self, span: Range<usize>) -> Location {
        if span == (0..0) {
            return Location::file(self.file);
        }
        Location::at(self.file, self.source, span.start)
    }

    fn error(&self, span: Range<usize>, message: impl Into<String>) -> SceneError {
        SceneError::invalid(self.at(span), message)
    }

    fn toml_error(&self, error: &toml::de::Error) -> SceneError {
        let location = error.span().map_or_else(|| Location::file(self.file), |span| self.at(span));
        SceneError::invalid(location, error.message().trim_end().to_string())
    }

    /// A finite vector, or an error naming it.
    fn vec3(&self, value: &Spanned<[f32; 3]>, what: &str) -> Result<Vec3, SceneError> {
        let v = Vec3::from_array(*value.get_ref());
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.error(value.span(), format!("{what} must be finite, got {v}")))
        }
    }

    /// A finite number, or an error naming it.
    fn number(&self, value: &Spanned<f32>, what: &str) -> Result<f32, SceneError> {
        let x = *value.get_ref();
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.error(value.span(), format!("{what} must be finite, got {x}")))
        }
    }

    fn color(&self, value: &Spanned<String>) -> Result<LinearRgba, SceneError> {
        LinearRgba::parse_hex(value.get_ref()).map_err(|e| self.error(value.span(), e.to_string()))
    }

    fn angle(&self, value: &Spanned<String>) -> Result<f32, SceneError> {
        parse_angle(value.get_ref()).map_err(|e| self.error(value.span(), e))
    }
}

/// `", did you mean `x`?"` when a candidate is close to `word`, else nothing.
fn suggestion<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(word, c), c))
        .filter(|&(distance, c)| distance <= (c.len() / 3).max(2))
        .min()
        .map_or_else(String::new, |(_, c)| format!(", did you mean `{c}`?"))
}

fn output(ctx: &Ctx, spec: &OutputSpec) -> Result<Settings, SceneError> {
    let [width, height] = *spec.size.get_ref();
    if !(1..=MAX_SIDE).contains(&width) || !(1..=MAX_SIDE).contains(&height) {
        let message =
            format!("image size {width}×{height} is not supported: each side must be 1..={MAX_SIDE}");
        return Err(ctx.error(spec.size.span(), message));
    }
    let ssaa = match spec.ssaa.as_ref().map(|s| (*s.get_ref(), s.span())) {
        None | Some((4, _)) => Ssaa::X4,
        Some((1, _)) => Ssaa::X1,
        Some((16, _)) => Ssaa::X16,
        Some((n, span)) => {
            return Err(ctx.error(span, format!("ssaa must be 1, 4 or 16 samples per pixel, got {n}")));
        }
    };
    let background = match &spec.background {
        None => Background::Transparent,
        Some(text) if text.get_ref() == "transparent" => Background::Transparent,
        Some(text) => Background::Color(LinearRgba::parse_hex(text.get_ref()).map_err(|_| {
            let message = format!(
                "background must be \"transparent\", \"#rrggbb\" or \"#rrggbbaa\", got `{}`",
                text.get_ref()
            );
            ctx.error(text.span(), message)
        })?),
    };
    let cull = match spec.cull {
        CullSpec::Back => Cull::Back,
        CullSpec::Front => Cull::Front,
        CullSpec::None => Cull::None,
    };
    Ok(Settings { width, height, ssaa, background, cull })
}

fn camera(ctx: &Ctx, spec: &CameraSpec, aspect: f32) -> Result<Camera, SceneError> {
    let eye = ctx.vec3(&spec.eye, "the camera eye")?;
    let target = ctx.vec3(&spec.target, "the camera target")?;
    let up = ctx.vec3(&spec.up, "the camera up vector")?;
    let near = ctx.number(&spec.near, "near")?;
    let far = ctx.number(&spec.far, "far")?;
    if eye == target {
        return Err(ctx.error(
            spec.eye.span(),
            "the camera eye and target are the same point: there is no view direction",
        ));
    }
    if up.cross(target - eye).length_squared() == 0.0 {
        return Err(ctx.error(
            spec.up.span(),
            "the camera up vector is zero or parallel to the view direction (target − eye)",
        ));
    }
    if let Err(e) = crate::transform::frame::look_at(eye, target, up) {
        return Err(ctx.error(spec.up.span(), format!("the camera: {e}")));
    }
    let projection = match (&spec.fov, &spec.ortho) {
        (Some(_), Some(ortho)) => {
            return Err(ctx
                .error(ortho.span(), "give either `fov` (perspective) or `ortho` (orthographic), not both"));
        }
        (Some(fov), None) => {
            let fovy = ctx.angle(fov)?;
            if !(fovy > 0.0 && fovy < std::f32::consts::PI) {
                return Err(ctx.error(fov.span(), "fov must be between 0deg and 180deg (exclusive)"));
            }
            Projection::Perspective { fovy }
        }
        (None, Some(ortho)) => {
            let height = ctx.number(ortho, "ortho")?;
            if height <= 0.0 {
                return Err(ctx.error(
                    ortho.span(),
                    format!("ortho is the view height and must be positive, got {height}"),
                ));
            }
            Projection::Orthographic { height }
        }
        (None, None) => Projection::Perspective { fovy: crate::transform::trig::radians(40.0) },
    };
    if matches!(projection, Projection::Perspective { .. }) && near <= 0.0 {
        return Err(ctx
            .error(spec.near.span(), format!("near must be positive for a perspective camera, got {near}")));
    }
    if far <= near {
        return Err(ctx.error(spec.far.span(), format!("far ({far}) must be greater than near ({near})")));
    }
    let camera = Camera { eye, target, up, projection, near, far };
    if let Err(e) = camera.projection(aspect) {
        return Err(ctx.error(spec.far.span(), format!("the camera projection: {e}")));
    }
    Ok(camera)
}

fn lighting(ctx: &Ctx, specs: &[Spanned<LightSpec>]) -> Result<Lighting, SceneError> {
    if specs.is_empty() {
        return Ok(Lighting::default());
    }
    let mut lighting = Lighting { ambient: Vec3::ZERO, lights: Vec::new() };
    for spec in specs {
        let span = spec.span();
        let spec = spec.get_ref();
        let color = spec.color.as_ref().map(|c| ctx.color(c)).transpose()?.map_or(Vec3::ONE, |c| c.rgb);
        let intensity =
            spec.intensity.as_ref().map(|i| ctx.number(i, "intensity")).transpose()?.unwrap_or(1.0);
        if intensity < 0.0 {
            let at = spec.intensity.as_ref().map_or(span.clone(), |i| i.span());
            return Err(ctx.error(at, format!("intensity must not be negative, got {intensity}")));
        }
        let color = color * intensity;
        let unwanted = |field: &Option<Spanned<[f32; 3]>>, name: &str, kind: &str| match field {
            Some(f) => Err(ctx.error(f.span(), format!("a {kind} light takes no `{name}`"))),
            None => Ok(()),
        };
        match spec.kind {
            LightKind::Directional => {
                unwanted(&spec.position, "position", "directional")?;
                let direction = spec.direction.as_ref().ok_or_else(|| {
                    ctx.error(
                        span.clone(),
                        "a directional light needs `direction = [x, y, z]`, the way its light travels",
                    )
                })?;
                let vector = ctx.vec3(direction, "the light direction")?;
                if vector == Vec3::ZERO {
                    return Err(ctx.error(direction.span(), "the light direction has zero length"));
                }
                lighting.lights.push(Light::Directional { direction: vector, color });
            }
            LightKind::Point => {
                unwanted(&spec.direction, "direction", "point")?;
                let position = spec
                    .position
                    .as_ref()
                    .ok_or_else(|| ctx.error(span.clone(), "a point light needs `position = [x, y, z]`"))?;
                lighting
                    .lights
                    .push(Light::Point { position: ctx.vec3(position, "the light position")?, color });
            }
            LightKind::Ambient => {
                unwanted(&spec.direction, "direction", "ambient")?;
                unwanted(&spec.position, "position", "ambient")?;
                lighting.ambient += color;
            }
        }
    }
    Ok(lighting)
}

/// Meshes loaded so far, each once: files by resolved path, primitives by name.
#[derive(Default)]
struct MeshCache {
    meshes: Vec<Mesh>,
    by_key: HashMap<String, usize>,
}

impl MeshCache {
    fn get_or_load(
        &mut self,
        key: String,
        load: impl FnOnce() -> Result<Mesh, String>,
    ) -> Result<usize, String> {
        if let Some(&index) = self.by_key.get(&key) {
            return Ok(index);
        }
        self.meshes.push(load()?);
        self.by_key.insert(key, self.meshes.len() - 1);
        Ok(self.meshes.len() - 1)
    }
}

/// The folder mesh paths are relative to.
fn scene_folder(file: &Path) -> PathBuf {
    match file.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn object(ctx: &Ctx, spec: &Spanned<ObjectSpec>, meshes: &mut MeshCache) -> Result<SceneObject, SceneError> {
    let object = spec.get_ref();
    let name = object.name.get_ref().clone();
    if name.is_empty() || name == "camera" {
        let message = if name.is_empty() {
            "an object name must not be empty"
        } else {
            "`camera` is reserved for animation tracks of the camera; pick another object name"
        };
        return Err(ctx.error(object.name.span(), message));
    }
    let mesh = match (&object.mesh, &object.primitive) {
        (Some(_), Some(primitive)) => {
            return Err(ctx.error(
                primitive.span(),
                format!("object `{name}` has both `mesh` and `primitive`: give one"),
            ));
        }
        (Some(path), None) => Some(mesh_file(ctx, &name, path, meshes)?),
        (None, Some(primitive)) => Some(mesh_primitive(ctx, &name, primitive, meshes)?),
        (None, None) => None,
    };
    let color = object.color.as_ref().map(|c| ctx.color(c)).transpose()?.map(|c| c.rgb);
    let local = transform(ctx, &name, &object.transform)?;
    Ok(SceneObject {
        name,
        mesh,
        local,
        parent: None,
        color,
        shading: shading(object.shading),
        wireframe: object.wireframe,
    })
}

fn mesh_file(
    ctx: &Ctx,
    name: &str,
    path: &Spanned<String>,
    meshes: &mut MeshCache,
) -> Result<usize, SceneError> {
    let written = path.get_ref();
    let resolved = scene_folder(ctx.file).join(written);
    if !resolved.is_file() {
        let message = format!(
            "object `{name}`: mesh `{written}` does not exist (mesh paths are relative to the scene file's folder, so this is {})",
            resolved.display()
        );
        return Err(ctx.error(path.span(), message));
    }
    let key =
        format!("file:{}", std::fs::canonicalize(&resolved).unwrap_or_else(|_| resolved.clone()).display());
    meshes
        .get_or_load(key, || Mesh::load_obj(&resolved).map_err(|e| e.to_string()))
        .map_err(|e| ctx.error(path.span(), format!("object `{name}`: {e}")))
}

fn mesh_primitive(
    ctx: &Ctx,
    name: &str,
    primitive: &Spanned<String>,
    meshes: &mut MeshCache,
) -> Result<usize, SceneError> {
    let which = primitive.get_ref();
    let unknown = || {
        let hint = suggestion(which, PRIMITIVE_NAMES.iter().copied());
        let known = PRIMITIVE_NAMES.join(", ");
        format!("object `{name}`: unknown primitive `{which}`{hint} (known: {known})")
    };
    meshes
        .get_or_load(format!("primitive:{which}"), || primitive::primitive(which).ok_or_else(unknown))
        .map_err(|message| ctx.error(primitive.span(), message))
}

fn shading(spec: ShadingSpec) -> Shading {
    match spec {
        ShadingSpec::Unlit => Shading::Unlit,
        ShadingSpec::Flat => Shading::Flat,
        ShadingSpec::Gouraud => Shading::Gouraud,
        ShadingSpec::Phong => Shading::Phong,
        ShadingSpec::Normals => Shading::Normals,
    }
}

/// The object's ops composed in the listed order (`[A, B, C]` → `C·B·A`), each
/// error pointing at its own op string.
fn transform(ctx: &Ctx, name: &str, ops: &[Spanned<String>]) -> Result<Mat4, SceneError> {
    let mut composed = Mat4::IDENTITY;
    for text in ops {
        let op: Op =
            text.get_ref().parse().map_err(|e| ctx.error(text.span(), format!("object `{name}`: {e}")))?;
        let matrix = op
            .matrix()
            .map_err(|e| ctx.error(text.span(), format!("object `{name}`: in `{}`: {e}", text.get_ref())))?;
        composed = matrix * composed;
    }
    let determinant = composed.determinant();
    if !composed.is_finite() || !determinant.is_finite() || determinant == 0.0 {
        let at = ops.first().map_or(0..0, |op| op.span());
        let message = format!(
            "object `{name}`: its transform is singular (determinant {determinant}): the object would be flattened or lost"
        );
        return Err(ctx.error(at, message));
    }
    Ok(composed)
}

/// Resolves `parent` names to indices and orders the hierarchy.
fn link_parents(
    ctx: &Ctx,
    specs: &[Spanned<ObjectSpec>],
    mut objects: Vec<SceneObject>,
) -> Result<(Vec<SceneObject>, Vec<usize>), SceneError> {
    let mut by_name: HashMap<&str, usize> = HashMap::new();
    for (i, spec) in specs.iter().enumerate() {
        let name = spec.get_ref().name.get_ref().as_str();
        if let Some(&first) = by_name.get(name) {
            let line = ctx.at(specs[first].get_ref().name.span()).line;
            return Err(ctx.error(
                spec.get_ref().name.span(),
                format!("duplicate object name `{name}` (first used on line {line})"),
            ));
        }
        by_name.insert(name, i);
    }
    for (i, spec) in specs.iter().enumerate() {
        let Some(parent) = &spec.get_ref().parent else { continue };
        let wanted = parent.get_ref().as_str();
        let index = *by_name.get(wanted).ok_or_else(|| {
            let hint = suggestion(wanted, by_name.keys().copied());
            ctx.error(
                parent.span(),
                format!("object `{}`: no object named `{wanted}` to be its parent{hint}", objects[i].name),
            )
        })?;
        objects[i].parent = Some(index);
    }
    let parents: Vec<Option<usize>> = objects.iter().map(|o| o.parent).collect();
    let order = evaluation_order(&parents).map_err(|cycle| {
        let names: Vec<&str> = cycle.iter().map(|&i| objects[i].name.as_str()).collect();
        let span = specs[cycle[0]].get_ref().parent.as_ref().map_or(0..0, |p| p.span());
        ctx.error(span, format!("parent cycle: {} (each object's parent is the next)", names.join(" → ")))
    })?;
    Ok((objects, order))
}

fn animation(
    ctx: &Ctx,
    spec: &Spanned<AnimationSpec>,
    objects: &[SceneObject],
) -> Result<Animation, SceneError> {
    let animation = spec.get_ref();
    let frames = *animation.frames.get_ref();
    if !(1..=MAX_FRAMES).contains(&frames) {
        return Err(
            ctx.error(animation.frames.span(), format!("frames must be 1..={MAX_FRAMES}, got {frames}"))
        );
    }
    let fps = ctx.number(&animation.fps, "fps")?;
    if !(fps > 0.0 && fps <= 1000.0) {
        return Err(ctx.error(animation.fps.span(), format!("fps must be in (0, 1000], got {fps}")));
    }
    let mut tracks: Vec<Track> = Vec::with_capacity(animation.tracks.len());
    let mut seen: HashMap<(Target, u8), usize> = HashMap::new();
    for track_spec in &animation.tracks {
        let track = track(ctx, track_spec, frames, objects)?;
        let property = track_spec.get_ref().property as u8;
        if let Some(line) = seen.insert((track.target, property), ctx.at(track_spec.span()).line) {
            let spec = track_spec.get_ref();
            let message = format!(
                "a second {} track for `{}` (the first is on line {line})",
                property_name(spec.property),
                spec.target.get_ref()
            );
            return Err(ctx.error(spec.target.span(), message));
        }
        tracks.push(track);
    }
    Ok(Animation { frames, fps, tracks })
}

/// Samples every track at every frame, so that what only goes wrong between
/// keys (LERP through zero between opposite quaternions, a camera orbiting
/// onto its up vector) is caught by `gimbal check`, not half way through a render.
fn check_every_frame(
    ctx: &Ctx,
    spec: &AnimationSpec,
    animation: &Animation,
    camera: &Camera,
    aspect: f32,
) -> Result<(), SceneError> {
    for (track, track_spec) in animation.tracks.iter().zip(&spec.tracks) {
        let at = track_spec.get_ref().target.span();
        for frame in 0..animation.frames {
            track.sample(frame).map_err(|e| ctx.error(at.clone(), format!("at frame {frame}: {e}")))?;
        }
    }
    // The camera's tracks together: the orbit applies to the animated eye.
    let Some(first) = spec.tracks.iter().find(|t| t.get_ref().target.get_ref() == "camera") else {
        return Ok(());
    };
    for frame in 0..animation.frames {
        let pose =
            animation.pose(Target::Camera, frame).map_err(|e| ctx.error(first.span(), e.to_string()))?;
        let moved = camera.posed(&pose);
        moved.view().and_then(|_| moved.projection(aspect)).map_err(|e| {
            let message = format!("at frame {frame} the animated camera fails: {e}");
            ctx.error(first.get_ref().target.span(), message)
        })?;
    }
    Ok(())
}

fn golden(ctx: &Ctx, spec: &Spanned<GoldenSpec>, frame_count: u32) -> Result<GoldenSettings, SceneError> {
    let table = spec.get_ref();
    let frame = match &table.frame {
        Some(f) if *f.get_ref() >= frame_count => {
            let message =
                format!("golden frame {} is outside the scene's frames 0..{frame_count}", f.get_ref());
            return Err(ctx.error(f.span(), message));
        }
        Some(f) => *f.get_ref(),
        None => 0,
    };
    if let Some(ratio) = &table.max_diff_ratio {
        if table.max_diff_pixels.is_some() {
            return Err(ctx.error(ratio.span(), "give `max_diff_pixels` or `max_diff_ratio`, not both"));
        }
        let r = *ratio.get_ref();
        if !(r.is_finite() && (0.0..=1.0).contains(&r)) {
            return Err(ctx.error(ratio.span(), format!("max_diff_ratio must be in 0..=1, got {r}")));
        }
    }
    let settings = GoldenSettings {
        frame,
        threshold: table.threshold.unwrap_or(0),
        max_diff_pixels: table.max_diff_pixels,
        max_diff_ratio: table.max_diff_ratio.as_ref().map(|r| *r.get_ref()),
        aa: table.aa,
        reason: table.reason.clone().filter(|r| !r.trim().is_empty()),
    };
    if !settings.is_exact() && settings.reason.is_none() {
        let message = "a golden tolerance needs `reason = \"...\"` saying why the image may differ";
        return Err(ctx.error(spec.span(), message));
    }
    Ok(settings)
}

/// The key word of a property, as written in the file.
fn property_name(property: PropertySpec) -> &'static str {
    match property {
        PropertySpec::Translation => "translation",
        PropertySpec::Rotation => "rotation",
        PropertySpec::Scale => "scale",
    }
}

fn track(
    ctx: &Ctx,
    spec: &Spanned<TrackSpec>,
    frames: u32,
    objects: &[SceneObject],
) -> Result<Track, SceneError> {
    let track = spec.get_ref();
    let wanted = track.target.get_ref().as_str();
    let target = if wanted == "camera" {
        Target::Camera
    } else {
        let index = objects.iter().position(|o| o.name == wanted).ok_or_else(|| {
            let hint = suggestion(wanted, objects.iter().map(|o| o.name.as_str()).chain(["camera"]));
            ctx.error(track.target.span(), format!("no object named `{wanted}` to animate{hint}"))
        })?;
        Target::Object(index)
    };
    if target == Target::Camera && track.property == PropertySpec::Scale {
        return Err(ctx.error(track.target.span(), "the camera has no scale: animate its translation (the eye) or rotation (an orbit about the target)"));
    }
    if let (Some(interpolation), false) = (&track.interpolation, track.property == PropertySpec::Rotation) {
        return Err(ctx.error(interpolation.span(), "`interpolation` applies to rotation tracks only"));
    }
    if track.keys.is_empty() {
        return Err(ctx.error(spec.span(), "a track needs at least one key"));
    }
    let mut previous: Option<u32> = None;
    for key in &track.keys {
        let frame = *key.get_ref().frame.get_ref();
        let span = key.get_ref().frame.span();
        if frame >= frames {
            return Err(
                ctx.error(span, format!("key frame {frame} is outside the animation's frames 0..{frames}"))
            );
        }
        if previous.is_some_and(|p| frame <= p) {
            return Err(ctx.error(
                span,
                format!("key frames must increase: {frame} comes after {}", previous.unwrap_or(0)),
            ));
        }
        previous = Some(frame);
    }
    let timing = match track.timing {
        TimingSpec::Linear => Timing::Linear,
        TimingSpec::EaseInOut => Timing::EaseInOut,
    };
    let channel = match track.property {
        PropertySpec::Translation => Channel::Translation(vector_keys(ctx, &track.keys, false)?),
        PropertySpec::Scale => Channel::Scale(vector_keys(ctx, &track.keys, true)?),
        PropertySpec::Rotation => {
            let interpolation = match track.interpolation.as_ref().map(|i| *i.get_ref()).unwrap_or_default() {
                InterpolationSpec::Slerp => Interpolation::Slerp,
                InterpolationSpec::Nlerp => Interpolation::Nlerp,
                InterpolationSpec::Lerp => Interpolation::Lerp,
                InterpolationSpec::Euler => Interpolation::Euler,
            };
            let keys = rotation_keys(ctx, &track.keys)?;
            if interpolation == Interpolation::Euler {
                check_euler_keys(ctx, &track.keys, &keys)?;
            }
            Channel::Rotation(keys, interpolation)
        }
    };
    Ok(Track { target, channel, timing })
}

/// The names of the value fields a key sets, with their spans.
fn key_fields(key: &KeySpec) -> Vec<(&'static str, Range<usize>)> {
    let mut fields = Vec::new();
    let mut add = |name, span: Option<Range<usize>>| {
        if let Some(span) = span {
            fields.push((name, span));
        }
    };
    add("value", key.value.as_ref().map(Spanned::span));
    add("uniform", key.uniform.as_ref().map(Spanned::span));
    add("quat", key.quat.as_ref().map(Spanned::span));
    add("axis", key.axis.as_ref().map(Spanned::span));
    add("angle", key.angle.as_ref().map(Spanned::span));
    add("euler", key.euler.as_ref().map(Spanned::span));
    fields
}

/// Rejects value fields outside `allowed`, naming what the track takes instead.
fn only_fields(ctx: &Ctx, key: &Spanned<KeySpec>, allowed: &[&str], takes: &str) -> Result<(), SceneError> {
    let fields = key_fields(key.get_ref());
    if let Some((name, span)) = fields.iter().find(|(name, _)| !allowed.contains(name)) {
        return Err(ctx.error(span.clone(), format!("`{name}` does not belong in this key: {takes}")));
    }
    if fields.is_empty() {
        return Err(ctx.error(key.span(), format!("the key has no value: {takes}")));
    }
    Ok(())
}

fn vector_keys(ctx: &Ctx, keys: &[Spanned<KeySpec>], scale: bool) -> Result<Vec<Key<Vec3>>, SceneError> {
    let (allowed, takes): (&[&str], &str) = if scale {
        (&["value", "uniform"], "a scale key takes `value = [x, y, z]` or `uniform = s`")
    } else {
        (&["value"], "a translation key takes `value = [x, y, z]`")
    };
    keys.iter()
        .map(|key| {
            only_fields(ctx, key, allowed, takes)?;
            let spec = key.get_ref();
            let value = match (&spec.value, &spec.uniform) {
                (Some(_), Some(uniform)) => {
                    return Err(
                        ctx.error(uniform.span(), format!("give `value` or `uniform`, not both: {takes}"))
                    );
                }
                (Some(value), None) => ctx.vec3(value, "the key value")?,
                (None, Some(uniform)) => Vec3::splat(ctx.number(uniform, "the uniform scale")?),
                (None, None) => return Err(ctx.error(key.span(), format!("the key has no value: {takes}"))),
            };
            Ok(Key { frame: *spec.frame.get_ref(), value })
        })
        .collect()
}

const ROTATION_TAKES: &str = "a rotation key takes one of `quat = [x, y, z, w]`, `axis = [x, y, z]` with `angle = \"30deg\"`, or `euler = \"zyx 10deg 20deg 30deg [extrinsic|intrinsic]\"`";

fn rotation_keys(ctx: &Ctx, keys: &[Spanned<KeySpec>]) -> Result<Vec<Key<RotationKey>>, SceneError> {
    keys.iter()
        .map(|key| {
            only_fields(ctx, key, &["quat", "axis", "angle", "euler"], ROTATION_TAKES)?;
            let spec = key.get_ref();
            let value = match (&spec.quat, &spec.axis, &spec.angle, &spec.euler) {
                (Some(quat), None, None, None) => RotationKey::Quaternion(
                    unit_quaternion(*quat.get_ref())
                        .map_err(|e| ctx.error(quat.span(), format!("in the rotation key: {e}")))?,
                ),
                (None, Some(axis), Some(angle), None) => {
                    let direction = ctx.vec3(axis, "the rotation axis")?;
                    let radians = ctx.angle(angle)?;
                    RotationKey::Quaternion(
                        Quaternion::from_axis_angle(direction, radians)
                            .map_err(|e| ctx.error(axis.span(), format!("in the rotation key: {e}")))?,
                    )
                }
                (None, None, None, Some(euler)) => {
                    let angles = parse_euler(euler.get_ref()).map_err(|e| ctx.error(euler.span(), e))?;
                    let quaternion = Quaternion::from_mat3(angles.to_mat3())
                        .map_err(|e| ctx.error(euler.span(), format!("in the rotation key: {e}")))?;
                    RotationKey::Euler(angles, quaternion)
                }
                _ => return Err(ctx.error(key.span(), ROTATION_TAKES)),
            };
            Ok(Key { frame: *spec.frame.get_ref(), value })
        })
        .collect()
}

/// `[x, y, z, w]` that must be a unit quaternion (within the rotation tolerance).
fn unit_quaternion([x, y, z, w]: [f32; 4]) -> Result<Quaternion, TransformError> {
    let q = Quaternion::new(x, y, z, w);
    let norm = q.norm();
    if !norm.is_finite() {
        return Err(TransformError::NotFinite { what: "the quaternion" });
    }
    if norm == 0.0 {
        return Err(TransformError::ZeroQuaternion);
    }
    if (norm - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(TransformError::NonUnitQuaternion { norm });
    }
    q.normalize()
}

/// `"ORDER A1 A2 A3 [extrinsic|intrinsic]"`, the arguments of the `euler` op.
fn parse_euler(text: &str) -> Result<Euler, String> {
    let words: Vec<&str> = text.split_whitespace().collect();
    let expected = "expected `ORDER A1 A2 A3 [extrinsic|intrinsic]`, as `zyx 30deg 0deg 10deg`";
    if !(4..=5).contains(&words.len()) {
        return Err(format!("in `{text}`: {expected}"));
    }
    let order: Order = words[0].parse().map_err(|e| format!("in `{text}`: {e}"))?;
    let mut angles = [0.0; 3];
    for (angle, word) in angles.iter_mut().zip(&words[1..4]) {
        *angle = parse_angle(word).map_err(|e| format!("in `{text}`: {e}"))?;
    }
    let frame: Frame =
        words.get(4).map_or(Ok(Frame::Extrinsic), |w| w.parse()).map_err(|e| format!("in `{text}`: {e}"))?;
    Euler::new(order, frame, angles).map_err(|e| format!("in `{text}`: {e}"))
}

/// Per-angle interpolation needs every key to be Euler angles of one order and frame.
fn check_euler_keys(
    ctx: &Ctx,
    specs: &[Spanned<KeySpec>],
    keys: &[Key<RotationKey>],
) -> Result<(), SceneError> {
    let mut first: Option<&Euler> = None;
    for (spec, key) in specs.iter().zip(keys) {
        let RotationKey::Euler(euler, _) = &key.value else {
            return Err(
                ctx.error(spec.span(), "interpolation = \"euler\" needs every key to be an `euler` triple")
            );
        };
        match first {
            None => first = Some(euler),
            Some(f) if f.order != euler.order || f.frame != euler.frame => {
                let at = spec.get_ref().euler.as_ref().map_or(spec.span(), |e| e.span());
                return Err(
                    ctx.error(at, "interpolation = \"euler\" needs every key in the same order and frame")
                );
            }
            Some(_) => {}
        }
    }
    Ok(())
}
