//! The camera, shading and image flags shared by `gimbal render` and `gimbal bench`.

use anyhow::{Context, bail};
use glam::{Mat4, Vec3};

use gimbal::camera::{Camera, Projection};
use gimbal::light::{Light, Lighting};
use gimbal::mesh::{Bounds, Mesh};
use gimbal::raster::{Background, Cull, DrawItem, Frame, Settings, Shading, Ssaa};
use gimbal::transform::trig;

use super::values;

/// How a mesh is looked at and lit. A scene file says all of this itself, so
/// `gimbal render SCENE.toml` refuses every one of these flags
/// ([`MeshLookArgs::ids`]).
#[derive(Debug, Clone, clap::Args)]
pub struct MeshLookArgs {
    /// Camera position (world units). Without it the camera frames the mesh.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = values::vec3)]
    pub eye: Option<Vec3>,

    /// The point the camera looks at [default: the origin with --eye, the mesh's centre otherwise].
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = values::vec3)]
    pub target: Option<Vec3>,

    /// Which way is up on screen.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = values::vec3, default_value = "0,1,0")]
    pub up: Vec3,

    /// Camera on a sphere around the target: azimuth from +Z towards +X, elevation, distance (degrees, degrees, units).
    #[arg(long, value_name = "AZ,EL,DIST", allow_hyphen_values = true, value_parser = values::vec3, conflicts_with = "eye")]
    pub orbit: Option<Vec3>,

    /// Vertical field of view, degrees.
    #[arg(long, value_name = "DEG", default_value_t = Camera::DEFAULT_FOVY_DEGREES, value_parser = values::fov)]
    pub fov: f32,

    /// Orthographic projection showing HEIGHT world units vertically, instead of perspective.
    #[arg(long, value_name = "HEIGHT", value_parser = values::positive, conflicts_with = "fov")]
    pub ortho: Option<f32>,

    /// Near plane distance [default: 0.1 with an explicit camera, fitted to the mesh otherwise].
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::number)]
    pub near: Option<f32>,

    /// Far plane distance [default: 100 with an explicit camera, fitted to the mesh otherwise].
    #[arg(long, value_name = "F", value_parser = values::positive)]
    pub far: Option<f32>,

    /// Surface shading: unlit, flat, gouraud, phong or normals.
    #[arg(long, value_name = "MODE", default_value = "phong")]
    pub shading: Shading,

    /// Surface color, replacing the materials' diffuse color.
    #[arg(long, value_name = "#RRGGBB", value_parser = values::color)]
    pub color: Option<gimbal::color::LinearRgba>,

    /// Direction TOWARDS a directional key light, replacing the default lights.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, value_parser = values::direction)]
    pub light: Option<Vec3>,
}

impl MeshLookArgs {
    /// The clap ids of these flags, read from the type itself so the refusal
    /// cannot drift from the fields.
    pub fn ids() -> Vec<String> {
        use clap::Args;
        Self::augment_args(clap::Command::new("look"))
            .get_arguments()
            .map(|a| a.get_id().to_string())
            .collect()
    }
}

/// How a mesh is looked at and shaded.
#[derive(Debug, Clone, clap::Args)]
pub struct ViewArgs {
    /// Image size in pixels.
    #[arg(long, value_name = "WxH", default_value = "960x720", value_parser = values::size)]
    pub size: (u32, u32),

    #[command(flatten)]
    pub look: MeshLookArgs,

    /// Meshes: scale and move the mesh into the unit box centred at the origin first.
    /// Scenes: move the camera so every object and overlay fits (as `[camera] fit = true`).
    #[arg(long)]
    pub fit: bool,

    /// Background: `transparent` or a color.
    #[arg(long, value_name = "transparent|#RRGGBB", default_value = "transparent", value_parser = values::background)]
    pub background: Background,

    /// Samples per pixel: 1, 4 or 16.
    #[arg(long, value_name = "N", default_value = "4")]
    pub ssaa: Ssaa,

    /// Which faces to discard: back, front or none.
    #[arg(long, value_name = "FACES", default_value = "back")]
    pub cull: Cull,

    /// Worker threads, 1..=256 [default: one per core].
    #[arg(long, value_name = "N", value_parser = values::threads)]
    pub threads: Option<usize>,
}

impl ViewArgs {
    /// The object → world matrix: the identity, or the unit-box fit with `--fit`.
    pub fn model(&self, mesh: &Mesh) -> Mat4 {
        if self.fit { mesh.fit_to_unit_box() } else { Mat4::IDENTITY }
    }

    /// The camera these flags describe, framing `min..max` (world space) when none is given.
    pub fn camera(&self, min: Vec3, max: Vec3) -> anyhow::Result<Camera> {
        let aspect = self.aspect();
        let fovy = trig::radians(self.look.fov);
        if fovy >= std::f32::consts::PI {
            bail!("--fov must be below 180 degrees, got {}", self.look.fov);
        }
        let centre = (min + max) * 0.5;
        let mut camera = if let Some(eye) = self.look.eye {
            let perspective = Projection::Perspective { fovy, near: 0.1, far: 100.0 };
            Camera {
                eye,
                target: self.look.target.unwrap_or(Vec3::ZERO),
                up: self.look.up,
                projection: perspective,
            }
        } else if let Some(orbit) = self.look.orbit {
            let perspective = Projection::Perspective { fovy, near: 0.1, far: 100.0 };
            let target = self.look.target.unwrap_or(centre);
            let (azimuth, elevation) = (trig::radians(orbit.x), trig::radians(orbit.y));
            let mut camera =
                Camera::orbit(target, azimuth, elevation, orbit.z, perspective).context("--orbit")?;
            camera.up = self.look.up;
            camera
        } else {
            let mut camera = Camera::framing(min, max, fovy, aspect).context("framing the mesh")?;
            if let Some(target) = self.look.target {
                camera.eye += target - camera.target;
                camera.target = target;
            }
            camera.up = self.look.up;
            camera
        };
        let (default_near, default_far) = match camera.projection {
            Projection::Perspective { near, far, .. } | Projection::Orthographic { near, far, .. } => {
                (near, far)
            }
        };
        let near = self.look.near.unwrap_or(default_near);
        let far = self.look.far.unwrap_or(default_far);
        camera.projection = match self.look.ortho {
            Some(height) => Projection::Orthographic { height, near, far },
            None => Projection::Perspective { fovy, near, far },
        };
        Ok(camera)
    }

    /// Width / height.
    pub fn aspect(&self) -> f32 {
        self.size.0 as f32 / self.size.1 as f32
    }

    /// The default lights, or one key light from `--light` with a little ambient.
    pub fn lighting(&self) -> Lighting {
        match self.look.light {
            None => Lighting::default(),
            Some(towards) => Lighting {
                ambient: Vec3::splat(0.12),
                lights: vec![Light::Directional { direction: -towards, color: Vec3::splat(0.9) }],
            },
        }
    }

    /// The rasterizer settings.
    pub fn settings(&self) -> Settings {
        Settings {
            width: self.size.0,
            height: self.size.1,
            ssaa: self.ssaa,
            background: self.background,
            cull: self.cull,
        }
    }

    /// One frame of `mesh` as these flags describe it.
    pub fn frame<'a>(&self, mesh: &'a Mesh) -> anyhow::Result<Frame<'a>> {
        let model = self.model(mesh);
        // Load guarantees a non-empty mesh; an empty one built in code is framed as a point.
        let bounds =
            mesh.bounds().map_or(Bounds { min: Vec3::ZERO, max: Vec3::ZERO }, |b| b.transformed(&model));
        let camera =
            self.camera(bounds.min, bounds.max).map_err(|error| too_large_to_frame(error, &bounds))?;
        let view = camera.view().context("the camera")?;
        let projection = camera.projection_matrix(self.aspect()).context("the projection")?;
        let item =
            DrawItem { mesh, model, shading: self.look.shading, color: self.look.color.map(|c| c.rgb) };
        Ok(Frame {
            items: vec![item],
            view,
            projection,
            lighting: self.lighting(),
            settings: self.settings(),
        })
    }

    /// A rayon pool with `--threads` workers (or one per core).
    pub fn thread_pool(&self) -> anyhow::Result<rayon::ThreadPool> {
        let mut builder = rayon::ThreadPoolBuilder::new();
        if let Some(threads) = self.threads {
            builder = builder.num_threads(threads);
        }
        builder.build().context("starting worker threads")
    }
}

/// Coordinates so large that framing overflows f32 get that said, with the
/// largest coordinate, instead of the camera's own complaint (an infinite distance).
fn too_large_to_frame(error: anyhow::Error, bounds: &Bounds) -> anyhow::Error {
    let largest = bounds.min.abs().max(bounds.max.abs()).max_element();
    let extent = (bounds.max - bounds.min).length();
    // Framing squares distances, so past about 1e19 it leaves f32's range.
    if !extent.is_finite() || largest > 1e18 {
        return anyhow::anyhow!(
            "coordinates too large to frame: the largest |coordinate| is {largest:e} (framing works up to about 1e18); \
             scale the mesh down, or give --fit"
        );
    }
    error
}
