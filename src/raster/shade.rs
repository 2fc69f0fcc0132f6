//! Shading a visible sample: unlit, flat, Gouraud, Phong (Blinn-Phong) and normals.
//!
//! Shading is deferred: the visibility pass leaves one triangle id per sample, and
//! each visible sample is shaded once, so overdraw costs no shading. Everything is
//! linear RGB. Lit modes are two-sided: a triangle seen from behind is lit with
//! its normal flipped. The material's opacity `d` and texture alpha are ignored:
//! surfaces are opaque, alpha is coverage only. `map_Kd` multiplies `Kd` (as the
//! MTL format says) and is sampled only when the mesh has texture coordinates.
//! A mesh's vertex colors are the diffuse color of triangles whose part has no
//! material of its own when the draw item sets no color, interpolated like every
//! attribute (perspective-correct, linear light). Where the diffuse color comes from
//! is chosen once per triangle, in `load`: triangles of one color keep their
//! constant-color and four-wide Phong paths. Normals mode shows `(n + 1) / 2` of the unit world normal as a linear color.

use glam::{Mat4, Vec2, Vec3, Vec4};
use tiny_skia::PremultipliedColorU8;

use super::Shading;
use super::corner_lanes::{self, CornerWeights};
use super::lane_pair::Pair;
use super::lanes::{Channels, Grey, Lanes, Vec3s, Vec3x4, is_grey};
#[cfg(target_arch = "x86_64")]
use super::lanes::{F8, edge_difference8, edge_difference8_i32, transpose8};
use super::lights::{LaneReflectance, LightTerms, Reflectance};
use super::prepare::{PreparedFrame, SurfaceMaterial};
use super::setup::Corners;
use super::texture_sample::sample_bilinear;

#[cfg(test)]
#[path = "shade_equivalence.rs"]
mod equivalence;

/// Per-triangle data, reloaded when the sample's triangle changes. `load` writes
/// only what the triangle's mode and diffuse source read; the other fields keep
/// whatever the slot's previous triangle left (see `shade`).
#[derive(Debug, Clone, Copy)]
struct TriangleCache<'a> {
    /// 1/area, 1/w, the corner normals and positions and the fixed-point edges,
    /// in the layout the lane paths transpose (see [`LaneRecord`]). The weights and
    /// edges are always written, the normals for Phong and normals mode, the
    /// positions for Phong.
    record: LaneRecord,
    shading: Shading,
    /// The final color when it is the same over the whole triangle.
    constant: Option<Vec3>,
    /// The material, in the draw item's list (not a copy: a dense mesh loads a
    /// triangle every pixel or two).
    material: &'a SurfaceMaterial<'a>,
    /// Where the diffuse color comes from, chosen once per triangle.
    diffuse: DiffuseSource,
    /// Linear vertex colors at the corners, for [`DiffuseSource::Vertex`] only.
    colors: [Vec3; 3],
    /// Texture coordinates at the corners, for [`DiffuseSource::Texture`] only.
    uvs: [Vec2; 3],
    /// Flat only: the face's terms.
    face_terms: LightTerms,
    /// Gouraud only: the corners' terms.
    corner_terms: [LightTerms; 3],
    /// The draw item and material index: triangles with the same key have the same
    /// material, so they can share a four-pixel group.
    material_key: u64,
    /// `Some(material_key)` when [`Shader::span_kind`] says [`SpanKind::Phong`]:
    /// what a Phong run's end checks of each new id, in one compare.
    phong_run_key: Option<u64>,
    /// The doubled area fits i32, and so do the edge functions at the samples the
    /// triangle covers: each is `≥ 0` there (the tiles' exact test) and the three
    /// sum to the doubled area. The eight-lane Phong computes them in i32 then
    /// ([`edge_difference8_i32`]).
    edges_fit_i32: bool,
}

/// A triangle's per-sample values in four rows of eight: `1/area, 1/w₀, 1/w₁, 1/w₂`,
/// the corner normals and positions (the three corners' x, then their y, then
/// their z, as the load computes them in lanes; see [`super::corner_lanes`]), two
/// unused, then
/// the fixed-point edge data as `i32` bit patterns: `x₀, y₀, x₂, y₂, x₀ − x₂,
/// y₀ − y₂, x₁ − x₀, y₁ − y₀` (from [`LaneRecord::EDGES`] on). One record serves
/// every path: eight triangles' rows transpose (8×8) into one vector per value
/// (AVX2); its first 24 values, read as six rows of four, transpose four triangles'
/// (4×4) the same way (the baseline); the scalar paths read single values.
#[derive(Debug, Clone, Copy, Default)]
struct LaneRecord([[f32; 8]; 4]);

impl LaneRecord {
    /// Index of the first corner normal's x.
    const NORMALS: usize = 4;
    /// Index of the first corner position's x.
    const POSITIONS: usize = 13;
    /// Index of the first of the eight edge values (row 3).
    const EDGES: usize = 24;

    /// The 32 values in order.
    #[inline(always)]
    fn values(&self) -> &[f32] {
        self.0.as_flattened()
    }

    /// Values `4k .. 4k + 4`: row `k` of the four-lane layout.
    #[inline(always)]
    fn row4(&self, k: usize) -> Vec4 {
        Vec4::from_slice(&self.values()[4 * k..4 * k + 4])
    }

    /// `1/area`.
    #[inline(always)]
    fn inv_area(&self) -> f32 {
        self.0[0][0]
    }

    /// `1/w` of the corners.
    #[inline(always)]
    fn inv_w(&self) -> [f32; 3] {
        [self.0[0][1], self.0[0][2], self.0[0][3]]
    }

    /// The three corner vectors from value `first` on (x of the three, y, z).
    #[inline(always)]
    fn corners(&self, first: usize) -> [Vec3; 3] {
        let v = &self.values()[first..first + 9];
        [Vec3::new(v[0], v[3], v[6]), Vec3::new(v[1], v[4], v[7]), Vec3::new(v[2], v[5], v[8])]
    }

    /// The unit corner normals (Phong and normals mode).
    #[inline(always)]
    fn normals(&self) -> [Vec3; 3] {
        self.corners(Self::NORMALS)
    }

    /// The world corner positions (Phong).
    #[inline(always)]
    fn positions(&self) -> [Vec3; 3] {
        self.corners(Self::POSITIONS)
    }

    /// Edge value `k` (see the layout) as the i64 the scalar edge functions take.
    #[inline(always)]
    fn edge(&self, k: usize) -> i64 {
        i64::from(self.0[3][k].to_bits() as i32)
    }

    /// Writes 1/area and 1/w.
    #[inline(always)]
    fn set_weights(&mut self, inv_area: f32, inv_w: [f32; 3]) {
        self.0[0][..4].copy_from_slice(&[inv_area, inv_w[0], inv_w[1], inv_w[2]]);
    }

    /// Writes three corner vectors, corner k in lane k, from value `first` on.
    #[inline(always)]
    fn set_corners(&mut self, first: usize, corners: Vec3x4) {
        let values = &mut self.0.as_flattened_mut()[first..first + 10];
        // Four at a time: lane 3 of x and of y lands where the next store writes.
        values[0..4].copy_from_slice(&corners.x.to_array());
        values[3..7].copy_from_slice(&corners.y.to_array());
        values[6..9].copy_from_slice(&corners.z.to_array()[..3]);
    }

    /// Writes the fixed-point edge data of corners `(x, y)`.
    #[inline(always)]
    fn set_edges(&mut self, x: [i32; 3], y: [i32; 3]) {
        let [x0, x1, x2] = x.map(i64::from);
        let [y0, y1, y2] = y.map(i64::from);
        // Invariant: the guard band keeps fixed-point coordinates and their
        // differences within ±2²⁴, so they fit i32 exactly.
        let bits = |v: i64| f32::from_bits(v as i32 as u32);
        self.0[3] = [x0, y0, x2, y2, x0 - x2, y0 - y2, x1 - x0, y1 - y0].map(bits);
    }
}

/// What the lane paths' Phong needs of a run's material, found once per run (all
/// the lanes of a run share its material key, so its material): `Ks` and `Ns`
/// with the exponent classified, `ambient·Ka` and `Kd`. Per triangle it cost more
/// than it saved on dense meshes, which load a triangle every pixel or two.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PhongMaterial {
    reflectance: LaneReflectance,
    /// `ambient·Ka`, the lit color's first term.
    ambient_term: Vec3,
    /// `Kd` (untextured).
    diffuse: Vec3,
    /// Every color that enters the lit color is grey (`ambient·Ka`, `Kd`, `Ks`
    /// and the lights'), so one channel is lit for all three ([`Grey`]).
    grey: bool,
}

/// What [`Shader::phong_shade`] needs of a lane vector's samples, gathered from
/// their triangles: the screen weights over w, and the corners' unit normals and
/// world positions, each lane its own triangle's.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PhongSamples<L> {
    p: [L; 3],
    normals: [Vec3s<L>; 3],
    positions: [Vec3s<L>; 3],
}

impl<L: Lanes> PhongSamples<L> {
    /// Two groups' samples shaded side by side (see [`Pair`]), `a` in the first half.
    #[inline(always)]
    pub fn pair(a: Self, b: Self) -> PhongSamples<Pair<L>> {
        // Written out, not mapped: an array map here was an out-of-line call.
        let ([p0, p1, p2], [q0, q1, q2]) = (a.p, b.p);
        let ([n0, n1, n2], [m0, m1, m2]) = (a.normals, b.normals);
        let ([x0, x1, x2], [y0, y1, y2]) = (a.positions, b.positions);
        PhongSamples {
            p: [Pair { a: p0, b: q0 }, Pair { a: p1, b: q1 }, Pair { a: p2, b: q2 }],
            normals: [Vec3s::pair(n0, m0), Vec3s::pair(n1, m1), Vec3s::pair(n2, m2)],
            positions: [Vec3s::pair(x0, y0), Vec3s::pair(x1, y1), Vec3s::pair(x2, y2)],
        }
    }
}

/// Block `b` of eight lanes' records, lane `j`'s in row `j`. Written out, not
/// mapped: an array map of these was an out-of-line call.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn record_block(records: [&LaneRecord; 8], b: usize) -> [std::arch::x86_64::__m256; 8] {
    let [r0, r1, r2, r3, r4, r5, r6, r7] = records;
    let row = |r: &LaneRecord| bytemuck::cast::<[f32; 8], std::arch::x86_64::__m256>(r.0[b]);
    [row(r0), row(r1), row(r2), row(r3), row(r4), row(r5), row(r6), row(r7)]
}

/// The diffuse color of a triangle's samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum DiffuseSource {
    /// The material's `Kd` (or the draw item's color).
    Material,
    /// `Kd` times the `map_Kd` texture.
    Texture,
    /// The mesh's vertex colors, interpolated perspective-correctly in linear light.
    Vertex,
}

/// How [`resolve`](super::resolve) shades a triangle's samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SpanKind {
    /// One sample at a time through [`Shader::shade`] (constant, flat, Gouraud, textured).
    Scalar,
    /// Four at a time through [`Shader::normals4`], a span of one triangle.
    Normals,
    /// Four at a time through [`Shader::phong_group`], a run of one material over
    /// any number of triangles.
    Phong,
}

/// Shades the samples of one tile; owns its cache, so one per task.
pub(crate) struct Shader<'a> {
    frame: &'a PreparedFrame<'a>,
    /// `cached[s]`: the id whose data `cache[s]` holds, `EMPTY` for none; triangle
    /// `id` lives in slot `slot(id)`. A row of a tile crosses several
    /// triangles and comes back to them on the next row: one slot reloaded each time.
    cached: [u32; CACHE_SLOTS],
    cache: [TriangleCache<'a>; CACHE_SLOTS],
    /// Direct-mapped memo of encoded pixels of constant-colored triangles, by id:
    /// rows of a tile cross the same triangles again and again.
    constant_pixels: [(u32, PremultipliedColorU8); CONSTANT_SLOTS],
    /// Direct-mapped memo of the pixels of unlit constant-colored triangles by their
    /// [`material_key`]: what decides such a pixel is the draw item and the material
    /// alone (see `load`), so a dense unlit mesh loads a triangle's data only for its
    /// first triangle of each material, not for every one it shows.
    unlit_pixels: [(u64, PremultipliedColorU8); UNLIT_SLOTS],
    /// Some item of the frame is unlit: otherwise [`Shader::memo`] never looks there.
    any_unlit: bool,
}

/// Entries of the unlit memo by material (a power of two).
const UNLIT_SLOTS: usize = 16;

/// The key of triangle `t`'s draw item and material: triangles of one key share
/// their material, and unlit ones of one key their constant color.
#[inline]
fn material_key(t: &super::setup::SetupTriangle) -> u64 {
    u64::from(t.item) << 32 | u64::from(t.material)
}

/// The slot of a material key in the unlit memo.
#[inline]
fn unlit_slot(key: u64) -> usize {
    ((key >> 32).wrapping_mul(7) ^ key) as usize % UNLIT_SLOTS
}

/// Entries of the constant-pixel memo (a power of two).
const CONSTANT_SLOTS: usize = 512;
/// Triangles whose per-triangle data is kept at once (a power of two).
const CACHE_SLOTS: usize = 128;

/// The cache slot of triangle `id`: Fibonacci hashing, so that neighbouring ids and
/// ids a power of two apart (the next ring of a UV sphere or a torus, 128 or 256
/// triangles on) take different slots. `id % CACHE_SLOTS` put the two rings a row
/// crosses into one slot, and on the torus reloaded a triangle every 60 pixels.
#[inline]
fn slot(id: u32) -> usize {
    (id.wrapping_mul(0x9E37_79B9) >> (32 - CACHE_SLOTS.trailing_zeros())) as usize
}

/// Barycentric-weighted sum of three corner values.
#[inline]
fn mix<T>(w: [f32; 3], v: [T; 3]) -> T
where
    T: std::ops::Mul<f32, Output = T> + std::ops::Add<Output = T> + Copy,
{
    v[0] * w[0] + v[1] * w[1] + v[2] * w[2]
}

impl<'a> Shader<'a> {
    /// A shader for `frame`.
    pub fn new(frame: &'a PreparedFrame<'a>) -> Self {
        const NO_MATERIAL: SurfaceMaterial<'static> = SurfaceMaterial {
            diffuse: Vec3::ZERO,
            ambient: Vec3::ZERO,
            specular: Vec3::ZERO,
            shininess: 0.0,
            texture: None,
        };
        let cache = TriangleCache {
            record: LaneRecord::default(),
            shading: Shading::Unlit,
            constant: None,
            material: &NO_MATERIAL,
            diffuse: DiffuseSource::Material,
            colors: [Vec3::ZERO; 3],
            uvs: [Vec2::ZERO; 3],
            face_terms: LightTerms::default(),
            corner_terms: [LightTerms::default(); 3],
            material_key: u64::MAX,
            phong_run_key: None,
            edges_fit_i32: false,
        };
        let constant_pixels = [(super::tile::EMPTY, PremultipliedColorU8::TRANSPARENT); CONSTANT_SLOTS];
        Self {
            frame,
            // Arrays, not vectors: a shader is made per rayon split of every frame.
            cached: [super::tile::EMPTY; CACHE_SLOTS],
            cache: [cache; CACHE_SLOTS],
            constant_pixels,
            unlit_pixels: [(u64::MAX, PremultipliedColorU8::TRANSPARENT); UNLIT_SLOTS],
            any_unlit: frame.items.iter().any(|item| item.shading == Shading::Unlit),
        }
    }

    /// The memoised opaque pixel of triangle `id` if it is constant-colored and it,
    /// or (unlit) a triangle of its item and material, was seen before.
    #[inline]
    pub fn memo(&self, id: u32) -> Option<PremultipliedColorU8> {
        let (key, pixel) = self.constant_pixels[id as usize % CONSTANT_SLOTS];
        if key == id {
            return Some(pixel);
        }
        if !self.any_unlit {
            return None;
        }
        // A key is only ever stored for an unlit constant-colored triangle, and
        // every triangle of its key is one too, with the same color (see `remember`).
        let key = material_key(self.frame.triangle(id).1);
        let (stored, pixel) = self.unlit_pixels[unlit_slot(key)];
        (stored == key).then_some(pixel)
    }

    /// Remembers the pixel of the last shaded triangle if it is constant-colored.
    #[inline]
    pub fn remember(&mut self, id: u32, pixel: PremultipliedColorU8) {
        // `shade(id, ..)` ran just before, so slot(id) holds `id`.
        let c = &self.cache[slot(id)];
        if c.constant.is_some() {
            self.constant_pixels[id as usize % CONSTANT_SLOTS] = (id, pixel);
            // Unlit, the color is the material's diffuse (`load`): the same for every
            // triangle of the key, which a textured or vertex-colored material never is
            // (those are not constant). `pixel` encodes that color (or one equal to
            // it: only ±0 differ, and both encode to 0).
            if c.shading == Shading::Unlit {
                self.unlit_pixels[unlit_slot(c.material_key)] = (c.material_key, pixel);
            }
        }
    }

    /// Linear RGB of triangle `id` at fixed-point sample position `(x, y)`.
    ///
    /// Always inlined into the resolve loops: returned through memory, the `Vec3`
    /// cost a store-forwarding stall per sample.
    #[inline(always)]
    pub fn shade(&mut self, id: u32, x: i64, y: i64) -> Vec3 {
        let s = slot(id);
        if self.cached[s] != id {
            self.load(id, s);
            self.cached[s] = id;
        }
        // Everything `load` writes depends on `id` alone, and each branch below
        // reads only fields `load` writes for its mode and diffuse source (the
        // others may be stale), so a cached slot gives the same result as a fresh load.
        let c = &self.cache[s];
        if let Some(color) = c.constant {
            return color;
        }
        if c.shading == Shading::Normals {
            return (Self::normal_direction(c, x, y) + Vec3::ONE) * 0.5;
        }
        let ambient = self.frame.lights.ambient;
        let w = c.perspective_weights(x, y);
        match c.shading {
            Shading::Unlit => c.diffuse_at(w),
            Shading::Flat => c.lit(ambient, c.diffuse_at(w), c.face_terms),
            Shading::Gouraud => {
                let [t0, t1, t2] = c.corner_terms;
                let terms = LightTerms {
                    diffuse: mix(w, [t0.diffuse, t1.diffuse, t2.diffuse]),
                    specular: mix(w, [t0.specular, t1.specular, t2.specular]),
                };
                c.lit(ambient, c.diffuse_at(w), terms)
            }
            Shading::Phong => {
                let normal = mix(w, c.record.normals()).normalize_or_zero();
                let position = mix(w, c.record.positions());
                let terms = self.frame.lights.terms(position, normal, &c.reflectance());
                c.lit(ambient, c.diffuse_at(w), terms)
            }
            Shading::Normals => (mix(w, c.record.normals()).normalize_or_zero() + Vec3::ONE) * 0.5,
        }
    }

    /// Which four-pixel path, if any, shades triangle `id`; loads it, so
    /// [`Shader::normals4`] or [`Shader::phong4`] may follow.
    #[inline]
    pub fn span_kind(&mut self, id: u32) -> SpanKind {
        let s = slot(id);
        if self.cached[s] != id {
            self.load(id, s);
            self.cached[s] = id;
        }
        let c = &self.cache[s];
        match c.shading {
            _ if c.constant.is_some() => SpanKind::Scalar,
            Shading::Normals => SpanKind::Normals,
            Shading::Phong if c.diffuse == DiffuseSource::Material => SpanKind::Phong,
            _ => SpanKind::Scalar,
        }
    }

    /// [`Shader::shade`] of untextured Phong triangle `id` (see [`Shader::span_kind`])
    /// at four samples of row `y`, one pixel per lane, each bit-identical to the
    /// scalar path: the same operations in the same order (see [`Vec3x4`]).
    #[inline(always)]
    pub fn phong4(&self, m: &PhongMaterial, id: u32, x: [i64; 4], y: i64) -> Vec3x4 {
        let c = &self.cache[slot(id)];
        let p = c.screen_weights_over_w4(x, y);
        let normals = c.record.normals().map(Vec3x4::splat);
        let positions = c.record.positions().map(Vec3x4::splat);
        self.phong_at(m, p, normals, positions)
    }

    /// Whether triangle `id` (not `EMPTY`) joins a Phong run of material key `key`:
    /// `span_kind(id) == SpanKind::Phong && material_key(id) == key`, in one
    /// compare of what `load` found (its `phong_run_key`). Loads it.
    #[inline(always)]
    pub fn joins_phong_run(&mut self, id: u32, key: u64) -> bool {
        let s = slot(id);
        if self.cached[s] != id {
            self.load(id, s);
            self.cached[s] = id;
        }
        self.cache[s].phong_run_key == Some(key)
    }

    /// The material of the Phong run that starts with triangle `id` (loaded by
    /// [`Shader::span_kind`] just before; see [`PhongMaterial`]).
    #[inline(always)]
    pub fn phong_material(&self, id: u32) -> PhongMaterial {
        let c = &self.cache[slot(id)];
        let (reflectance, lights) = (c.reflectance(), &self.frame.lights);
        let ambient_term = lights.ambient * c.material.ambient;
        let diffuse = c.material.diffuse;
        let grey = lights.grey() && [reflectance.specular, ambient_term, diffuse].into_iter().all(is_grey);
        PhongMaterial { reflectance: LaneReflectance::new(&reflectance), ambient_term, diffuse, grey }
    }

    /// The material key of triangle `id`, loaded by [`Shader::span_kind`] just before:
    /// Phong triangles of one key may share a [`Shader::phong_group`].
    #[inline]
    pub fn material_key(&self, id: u32) -> u64 {
        self.cache[slot(id)].material_key
    }

    /// [`Shader::phong4`] of four samples of row `y` that may lie on different
    /// triangles, `ids[i]` at `x[i]`: untextured Phong triangles of one
    /// [`Shader::material_key`], each loaded by [`Shader::span_kind`]. Lane `i` is
    /// bit for bit `shade(ids[i], x[i], y)`: every lane runs the operations of
    /// [`Shader::phong4`] on its own triangle's values, transposed into the lanes.
    /// On a dense mesh a row crosses a triangle every few pixels; one group per
    /// triangle span left most lanes idle.
    #[inline(always)]
    pub fn phong_group(&mut self, m: &PhongMaterial, ids: [u32; 4], x: [i64; 4], y: i64) -> Vec3x4 {
        let uniform = ids.iter().all(|&id| id == ids[0]);
        let cached = ids.iter().all(|&id| self.cached[slot(id)] == id);
        if uniform && cached {
            return self.phong4(m, ids[0], x, y);
        }
        if !cached {
            // Two of the ids share a cache slot (or a later triangle of the row took
            // one's slot): one lane at a time, each loaded afresh.
            let lanes: [Vec3; 4] = std::array::from_fn(|i| {
                self.span_kind(ids[i]);
                self.phong4(m, ids[i], [x[i]; 4], y).lanes()[0]
            });
            return Vec3x4::from_lanes(lanes);
        }
        let lane = |i: usize| &self.cache[slot(ids[i])];
        let lanes = [lane(0), lane(1), lane(2), lane(3)];
        let e1: [f32; 4] = std::array::from_fn(|i| lanes[i].edge_over_corners(1, x[i], y));
        let e2: [f32; 4] = std::array::from_fn(|i| lanes[i].edge_over_corners(2, x[i], y));
        // Written out, not mapped: an array map of these was an out-of-line call.
        let row = |k: usize| {
            let [a, b, c, d] = lanes;
            Mat4::from_cols(a.record.row4(k), b.record.row4(k), c.record.row4(k), d.record.row4(k))
                .transpose()
        };
        let rows = [row(0), row(1), row(2), row(3), row(4), row(5)];
        // Value k of every lane's record (see LaneRecord): 1/area, 1/w, normals, positions.
        let f = |k: usize| rows[k / 4].col(k % 4);
        let (inv_area, inv_w) = (f(0), [f(1), f(2), f(3)]);
        let b1 = Vec4::from_array(e1) * inv_area;
        let b2 = Vec4::from_array(e2) * inv_area;
        let b0 = Vec4::ONE - b1 - b2;
        let p = [b0 * inv_w[0], b1 * inv_w[1], b2 * inv_w[2]];
        // Corner j of the vectors from value `first` on: x, y, z three values apart.
        let v3 =
            |first: usize, j: usize| Vec3x4 { x: f(first + j), y: f(first + 3 + j), z: f(first + 6 + j) };
        let (n, q) = (LaneRecord::NORMALS, LaneRecord::POSITIONS);
        let normals = [v3(n, 0), v3(n, 1), v3(n, 2)];
        let positions = [v3(q, 0), v3(q, 1), v3(q, 2)];
        self.phong_at(m, p, normals, positions)
    }

    /// Phong from the screen weights over w of a lane vector's samples and their
    /// corners' normals and positions; the material is the run's, the same in
    /// every lane.
    #[inline(always)]
    fn phong_at<L: Lanes>(
        &self,
        m: &PhongMaterial,
        p: [L; 3],
        normals: [Vec3s<L>; 3],
        positions: [Vec3s<L>; 3],
    ) -> Vec3s<L> {
        let [p0, p1, p2] = p;
        let set = p0.set();
        // perspective_weights: p · 1/(p0 + p1 + p2).
        let inv_sum = L::splat(set, 1.0) / (p0 + p1 + p2);
        let w = [p0 * inv_sum, p1 * inv_sum, p2 * inv_sum];
        let normal = Vec3s::mix(w, normals).normalize_or_zero();
        let position = Vec3s::mix(w, positions);
        if m.grey {
            self.phong_lit::<L, Grey<L>>(m, position, normal).rgb()
        } else {
            self.phong_lit::<L, Vec3s<L>>(m, position, normal)
        }
    }

    /// [`Shader::phong_at`] of the samples [`Shader::phong_samples8`] gathered, or of
    /// two groups of them paired ([`PhongSamples::pair`]).
    #[inline(always)]
    pub fn phong_shade<L: Lanes>(&self, m: &PhongMaterial, samples: PhongSamples<L>) -> Vec3s<L> {
        let PhongSamples { p, normals, positions } = samples;
        self.phong_at(m, p, normals, positions)
    }

    /// The lit color of [`Shader::phong_at`]'s samples, in channels `C`.
    #[inline(always)]
    fn phong_lit<L: Lanes, C: Channels<L>>(
        &self,
        m: &PhongMaterial,
        position: Vec3s<L>,
        normal: Vec3s<L>,
    ) -> C {
        let set = position.x.set();
        let terms = self.frame.lights.terms_channels::<L, C>(position, normal, &m.reflectance);
        // lit: ambient·Ka + Kd·diffuse + specular, Kd the material's (untextured).
        let ambient = C::color(set, m.ambient_term);
        let diffuse = C::color(set, m.diffuse).mul(terms.diffuse);
        ambient.add(diffuse).add(terms.specular)
    }

    /// What [`Shader::phong_group`] shades, with eight lanes (AVX2): lane `i`
    /// shaded by [`Shader::phong_shade`] is bit for bit `shade(ids[i], x[i], y)`, `x`
    /// the samples' fixed-point x as i32 lanes and `y` the row's. The samples hold
    /// values, not references into the triangle cache, so the next group's loads
    /// may take any slot before these are shaded. One triangle in every lane (the usual case on a coarse mesh)
    /// broadcasts its record; two (the first lane's and the last lane's, a group
    /// that crosses one edge) blend their two broadcast records by lane; more
    /// transpose theirs, eight values at a time.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn phong_samples8(
        &mut self,
        simd: pulp::x86::V3,
        ids: [u32; 8],
        x: std::arch::x86_64::__m256i,
        y: i32,
    ) -> PhongSamples<F8> {
        let (avx, avx2) = (simd.avx, simd.avx2);
        let lanes: std::arch::x86_64::__m256i = bytemuck::cast(ids);
        let first = avx2._mm256_cmpeq_epi32(lanes, avx._mm256_set1_epi32(ids[0] as i32));
        let in_last = avx2._mm256_cmpeq_epi32(lanes, avx._mm256_set1_epi32(ids[7] as i32));
        let in_last = avx._mm256_castsi256_ps(in_last);
        let in_first = avx._mm256_movemask_ps(avx._mm256_castsi256_ps(first));
        let uniform = in_first == 0xFF;
        // Every lane on the first lane's triangle or the last lane's (one of them
        // when uniform).
        let pair = (in_first | avx._mm256_movemask_ps(in_last)) == 0xFF;
        // One or two triangles: one or two slots to check (the usual cases).
        let cached = if pair {
            self.cached[slot(ids[0])] == ids[0] && self.cached[slot(ids[7])] == ids[7]
        } else {
            ids.iter().all(|&id| self.cached[slot(id)] == id)
        };
        if !cached {
            // Two of the ids share a cache slot (or a later triangle of the row took
            // one's slot; on a dense mesh one group in five): each lane's triangle
            // loaded in turn, its record copied before the next load may take the
            // slot. Everything `load` writes depends on the id alone.
            let mut records = [LaneRecord::default(); 8];
            for (record, &id) in records.iter_mut().zip(&ids) {
                let s = slot(id);
                if self.cached[s] != id {
                    self.load(id, s);
                    self.cached[s] = id;
                }
                *record = self.cache[s].record;
            }
            let [r0, r1, r2, r3, r4, r5, r6, r7] = &records;
            let records = [r0, r1, r2, r3, r4, r5, r6, r7];
            let block = |b: usize| transpose8(simd, record_block(records, b));
            let blocks = [block(0), block(1), block(2), block(3)];
            return Self::samples8_from(simd, |k| blocks[k / 8][k % 8], x, y, false);
        }
        let c = &self.cache[slot(ids[0])];
        if uniform {
            let record = &c.record.0;
            let row = |k: usize| simd.avx._mm256_set1_ps(record[k / 8][k % 8]);
            Self::samples8_from(simd, row, x, y, c.edges_fit_i32)
        } else if pair {
            // Lane by lane the last lane's value where its id is the last lane's,
            // the first lane's elsewhere: the very values a transpose would give.
            let last = &self.cache[slot(ids[7])];
            let (a, b) = (&c.record.0, &last.record.0);
            let row = |k: usize| {
                let (a, b) = (avx._mm256_set1_ps(a[k / 8][k % 8]), avx._mm256_set1_ps(b[k / 8][k % 8]));
                avx._mm256_blendv_ps(a, b, in_last)
            };
            Self::samples8_from(simd, row, x, y, c.edges_fit_i32 && last.edges_fit_i32)
        } else {
            let records: [&LaneRecord; 8] = ids.map(|id| &self.cache[slot(id)].record);
            let block = |b: usize| transpose8(simd, record_block(records, b));
            let blocks = [block(0), block(1), block(2), block(3)];
            Self::samples8_from(simd, |k| blocks[k / 8][k % 8], x, y, false)
        }
    }

    /// [`Shader::phong_samples8`] from the lanes' record values: `row(k)` is value `k`
    /// of [`LaneRecord`] of every lane's triangle. `edges_fit_i32`: every lane's
    /// triangle's [`TriangleCache::edges_fit_i32`].
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn samples8_from(
        simd: pulp::x86::V3,
        row: impl Fn(usize) -> std::arch::x86_64::__m256,
        x: std::arch::x86_64::__m256i,
        y: i32,
        edges_fit_i32: bool,
    ) -> PhongSamples<F8> {
        let (avx, avx2) = (simd.avx, simd.avx2);
        let f = |k: usize| F8 { simd, v: row(k) };
        let int = |k: usize| avx._mm256_castps_si256(row(LaneRecord::EDGES + k));
        let (x0, y0, x2, y2) = (int(0), int(1), int(2), int(3));
        let (dx02, dy02, dx10, dy10) = (int(4), int(5), int(6), int(7));
        let y = avx._mm256_set1_epi32(y);
        // The edge functions of screen_weights_over_w, exactly: in i32 lanes when
        // they fit (lanes past the run wrap to some value, thrown away), in i64 lanes
        // otherwise.
        // (A branch, not a function pointer: both stay inlined in the AVX2 copy.)
        let (y_y2, x_x2) = (avx2._mm256_sub_epi32(y, y2), avx2._mm256_sub_epi32(x, x2));
        let (y_y0, x_x0) = (avx2._mm256_sub_epi32(y, y0), avx2._mm256_sub_epi32(x, x0));
        let (e1, e2) = if edges_fit_i32 {
            (
                edge_difference8_i32(simd, dx02, y_y2, dy02, x_x2),
                edge_difference8_i32(simd, dx10, y_y0, dy10, x_x0),
            )
        } else {
            (edge_difference8(simd, dx02, y_y2, dy02, x_x2), edge_difference8(simd, dx10, y_y0, dy10, x_x0))
        };
        let inv_area = f(0);
        let b1 = e1 * inv_area;
        let b2 = e2 * inv_area;
        let b0 = F8::splat(simd, 1.0) - b1 - b2;
        let p = [b0 * f(1), b1 * f(2), b2 * f(3)];
        // Corner j of the vectors from value `first` on: x, y, z three values apart.
        let v3 = |first: usize, j: usize| Vec3s { x: f(first + j), y: f(first + 3 + j), z: f(first + 6 + j) };
        let (n, q) = (LaneRecord::NORMALS, LaneRecord::POSITIONS);
        let normals = [v3(n, 0), v3(n, 1), v3(n, 2)];
        let positions = [v3(q, 0), v3(q, 1), v3(q, 2)];
        PhongSamples { p, normals, positions }
    }

    /// [`Shader::shade`] of normals-mode triangle `id` (loaded by
    /// [`Shader::span_kind`]) at four samples of row `y`, one pixel per lane.
    ///
    /// Lane by lane the very operations of the scalar path, in the same order
    /// (`mix`, glam's `dot`, `length_recip`, `normalize_or_zero`'s test, `(n + 1)·½`);
    /// SSE's packed add, multiply, divide and square root round exactly like the
    /// scalar ones, so every lane is bit-identical to `shade(id, x[i], y)`. Only
    /// the sqrt and division latencies now overlap four pixels.
    #[inline]
    pub fn normals4(&self, id: u32, x: [i64; 4], y: i64) -> [Vec3; 4] {
        let c = &self.cache[slot(id)];
        let p = c.screen_weights_over_w4(x, y);
        let [n0, n1, n2] = c.record.normals();
        let nx = p[0] * n0.x + p[1] * n1.x + p[2] * n2.x;
        let ny = p[0] * n0.y + p[1] * n1.y + p[2] * n2.y;
        let nz = p[0] * n0.z + p[1] * n1.z + p[2] * n2.z;
        let rcp = Vec4::ONE / (nx * nx + ny * ny + nz * nz).sqrt();
        let unit = rcp.is_finite_mask() & rcp.cmpgt(Vec4::ZERO);
        let color = |n: Vec4| (Vec4::select(unit, n * rcp, Vec4::ZERO) + Vec4::ONE) * 0.5;
        let (r, g, b) = (color(nx).to_array(), color(ny).to_array(), color(nz).to_array());
        [0, 1, 2, 3].map(|i| Vec3::new(r[i], g[i], b[i]))
    }

    /// Like [`Shader::shade`] for normals mode only: the direction of the perspective-
    /// correct normal does not need the division by Σ b/w (a positive scale).
    #[inline]
    fn normal_direction(c: &TriangleCache, x: i64, y: i64) -> Vec3 {
        let p = c.screen_weights_over_w(x, y);
        mix(p, c.record.normals()).normalize_or_zero()
    }

    /// Fills the cache for triangle `id`: what its mode and diffuse source read,
    /// nothing else (see [`TriangleCache`]); kept out of line so the per-sample path
    /// stays small.
    #[inline(never)]
    fn load(&mut self, id: u32, s: usize) {
        let frame = self.frame;
        let (chunk, t) = frame.triangle(id);
        let item = &frame.items[t.item as usize];
        let mesh = item.mesh;
        let c = &mut self.cache[s];
        // Invariant: `materials` always ends with the default material, so it is never empty.
        let material =
            item.materials.get(t.material as usize).or(item.materials.last()).unwrap_or(c.material);
        let base = 3 * t.triangle as usize;
        let source = [
            mesh.indices()[base] as usize,
            mesh.indices()[base + 1] as usize,
            mesh.indices()[base + 2] as usize,
        ];
        // The corners' weights of the source corners, for the lanes and (rarely:
        // textured or vertex-colored) as vectors.
        let weights = || match t.corners {
            Corners::Same => [Vec3::X, Vec3::Y, Vec3::Z],
            Corners::Swapped => [Vec3::X, Vec3::Z, Vec3::Y],
            Corners::Clipped(slot) => chunk.setup.weights[slot as usize],
        };
        let lane_weights = match t.corners {
            Corners::Same => CornerWeights::SAME,
            Corners::Swapped => CornerWeights::SWAPPED,
            Corners::Clipped(slot) => CornerWeights::of_corners(chunk.setup.weights[slot as usize]),
        };
        c.record.set_weights(1.0 / t.area2 as f32, t.inv_w);
        c.record.set_edges(t.x, t.y);
        c.edges_fit_i32 = t.area2 <= i64::from(i32::MAX);
        c.shading = item.shading;
        c.material = material;
        c.material_key = material_key(t);
        let textured = material.texture.is_some() && !mesh.uvs().is_empty();
        // Vertex colors are the diffuse color where nothing overrides them: no draw
        // color and no material of its own (the default one, last in the list).
        let vertex_colored = item.vertex_colored && t.material as usize + 1 >= item.materials.len();
        c.diffuse = match () {
            _ if textured => DiffuseSource::Texture,
            _ if vertex_colored => DiffuseSource::Vertex,
            _ => DiffuseSource::Material,
        };
        c.constant = None;
        if textured {
            let uv = source.map(|i| mesh.uvs()[i]);
            c.uvs = weights().map(|w| mix(w.to_array(), uv));
        }
        if c.diffuse == DiffuseSource::Vertex {
            let colors = source.map(|i| mesh.colors()[i]);
            c.colors = weights().map(|w| mix(w.to_array(), colors));
        }
        let constant_color = c.diffuse == DiffuseSource::Material;
        // World corners, each the glam `project_point3` of its vertex.
        let world = if item.shading.uses_positions() {
            item.vertices.world(source, mesh.positions(), &item.model)
        } else {
            [Vec4::ZERO; 3]
        };
        // The set-up corners' positions, one corner per lane: the corners' `mix`.
        let positions = lane_weights.mix(corner_lanes::from_points(world));
        // Two-sided lighting: seen from behind, light the other side.
        let side = if t.back_facing && item.shading != Shading::Normals { -1.0 } else { 1.0 };
        // The set-up corners' unit normals: each vertex normal transformed and
        // normalised, mixed, normalised again and flipped to the side seen.
        let normals = if item.shading.uses_normals() {
            let normals = item.vertices.unit_normals(source, mesh.normals(), &item.normal_matrix);
            lane_weights.mix(normals).normalize_or_zero().scale(Vec4::splat(side))
        } else {
            Vec3x4::splat(Vec3::ZERO)
        };
        let reflectance = c.reflectance();
        match item.shading {
            Shading::Unlit if constant_color => c.constant = Some(material.diffuse),
            Shading::Flat => {
                let mirror = if item.mirrored { -1.0 } else { 1.0 };
                let world = world.map(Vec4::truncate);
                let face =
                    (world[1] - world[0]).cross(world[2] - world[0]).normalize_or_zero() * (mirror * side);
                let corner = |k| corner_lanes::corner(positions, k);
                let centroid = (corner(0) + corner(1) + corner(2)) * (1.0 / 3.0);
                c.face_terms = frame.lights.terms(centroid, face, &reflectance);
                if constant_color {
                    c.constant = Some(c.lit(frame.lights.ambient, material.diffuse, c.face_terms));
                }
            }
            Shading::Gouraud => {
                for k in 0..3 {
                    let (position, normal) =
                        (corner_lanes::corner(positions, k), corner_lanes::corner(normals, k));
                    c.corner_terms[k] = frame.lights.terms(position, normal, &reflectance);
                }
            }
            Shading::Phong => {
                c.record.set_corners(LaneRecord::NORMALS, normals);
                c.record.set_corners(LaneRecord::POSITIONS, positions);
            }
            Shading::Normals => c.record.set_corners(LaneRecord::NORMALS, normals),
            Shading::Unlit => {}
        }
        // Exactly span_kind's test for SpanKind::Phong.
        let phong_lanes =
            c.constant.is_none() && item.shading == Shading::Phong && c.diffuse == DiffuseSource::Material;
        c.phong_run_key = phong_lanes.then_some(c.material_key);
    }
}

impl TriangleCache<'_> {
    /// Perspective-correct weights of the three corners at fixed-point `(x, y)`.
    #[inline]
    fn perspective_weights(&self, x: i64, y: i64) -> [f32; 3] {
        let p = self.screen_weights_over_w(x, y);
        let inv_sum = 1.0 / (p[0] + p[1] + p[2]);
        [p[0] * inv_sum, p[1] * inv_sum, p[2] * inv_sum]
    }

    /// [`TriangleCache::screen_weights_over_w`] of four samples of row `y`, one per lane.
    #[inline]
    fn screen_weights_over_w4(&self, x: [i64; 4], y: i64) -> [Vec4; 3] {
        let e1 = x.map(|x| self.edge_over_corners(1, x, y));
        let e2 = x.map(|x| self.edge_over_corners(2, x, y));
        let inv_area = self.record.inv_area();
        let inv_w = self.record.inv_w();
        let b1 = Vec4::from_array(e1) * inv_area;
        let b2 = Vec4::from_array(e2) * inv_area;
        let b0 = Vec4::ONE - b1 - b2;
        [b0 * inv_w[0], b1 * inv_w[1], b2 * inv_w[2]]
    }

    /// The (unbiased) edge function opposite corner `k` (1 or 2) at `(x, y)`, as f32:
    /// the numerator of screen barycentric `k`. From the record's corner and
    /// difference values, the very integers `(x₀ − x₂)(y − y₂) − (y₀ − y₂)(x − x₂)`
    /// and `(x₁ − x₀)(y − y₀) − (y₁ − y₀)(x − x₀)` of the corners.
    #[inline(always)]
    fn edge_over_corners(&self, k: usize, x: i64, y: i64) -> f32 {
        let r = &self.record;
        if k == 1 {
            let (x2, y2, dx02, dy02) = (r.edge(2), r.edge(3), r.edge(4), r.edge(5));
            (dx02 * (y - y2) - dy02 * (x - x2)) as f32
        } else {
            let (x0, y0, dx10, dy10) = (r.edge(0), r.edge(1), r.edge(6), r.edge(7));
            (dx10 * (y - y0) - dy10 * (x - x0)) as f32
        }
    }

    /// Screen-space barycentrics divided by each corner's w: proportional to the
    /// perspective-correct weights (all w > 0).
    #[inline]
    fn screen_weights_over_w(&self, x: i64, y: i64) -> [f32; 3] {
        let inv_area = self.record.inv_area();
        let inv_w = self.record.inv_w();
        // Screen-space barycentrics from the (unbiased) edge functions opposite corners 1 and 2.
        let b1 = self.edge_over_corners(1, x, y) * inv_area;
        let b2 = self.edge_over_corners(2, x, y) * inv_area;
        let b0 = 1.0 - b1 - b2;
        // b/w is linear on screen; dividing by the interpolated 1/w makes it perspective-correct.
        [b0 * inv_w[0], b1 * inv_w[1], b2 * inv_w[2]]
    }

    #[inline]
    fn diffuse_at(&self, w: [f32; 3]) -> Vec3 {
        match (self.diffuse, self.material.texture) {
            (DiffuseSource::Texture, Some(texture)) => {
                self.material.diffuse * sample_bilinear(texture, mix(w, self.uvs)).truncate()
            }
            (DiffuseSource::Vertex, _) => mix(w, self.colors),
            _ => self.material.diffuse,
        }
    }

    #[inline]
    fn reflectance(&self) -> Reflectance {
        Reflectance { specular: self.material.specular, shininess: self.material.shininess }
    }

    /// `ambient·Ka + Kd·diffuse + specular`, `ambient` the frame's ambient light.
    #[inline]
    fn lit(&self, ambient: Vec3, diffuse_color: Vec3, terms: LightTerms) -> Vec3 {
        ambient * self.material.ambient + diffuse_color * terms.diffuse + terms.specular
    }
}
