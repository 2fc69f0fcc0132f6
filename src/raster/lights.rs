//! Blinn-Phong lighting in linear RGB: ambient, directional and point lights.
//!
//! For a surface point `p` with unit normal `n`, material `Ka, Kd, Ks, Ns`:
//! `color = ambient·Ka + Σ_lights light·(Kd·max(n·l, 0) + Ks·max(n·h, 0)^Ns)`, the
//! specular term only where `n·l > 0`, with `l` towards the light, `v` towards the
//! viewer and `h = normalize(l + v)`. Point lights have no distance falloff.
//! The result is split into a diffuse and a specular factor so a texture can
//! modulate `Kd` per sample after lighting was computed elsewhere (flat, Gouraud).

use glam::{Mat4, Vec3, Vec4};

use super::lanes::{Channels, Lanes, Vec3s, is_grey};
use crate::light::{Light, Lighting};

/// Where the viewer is, for the half vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Viewer {
    /// A perspective eye at a world position.
    Point(Vec3),
    /// An orthographic camera: the unit direction towards the viewer.
    Direction(Vec3),
}

impl Viewer {
    /// The viewer of a camera: the world point the projection's rays meet (the eye),
    /// or their direction when it is at infinity (orthographic).
    pub fn of_camera(view: Mat4, projection: Mat4) -> Self {
        let to_world = view.inverse();
        // The projection's bottom row is (0, 0, 0, 1) only for parallel projections.
        if projection.row(3) == Vec4::new(0.0, 0.0, 0.0, 1.0) {
            Viewer::Direction(to_world.transform_vector3(Vec3::Z).normalize_or_zero())
        } else {
            Viewer::Point(to_world.transform_point3(Vec3::ZERO))
        }
    }

    #[inline]
    fn towards_viewer(&self, position: Vec3) -> Vec3 {
        match *self {
            Viewer::Point(eye) => (eye - position).normalize_or_zero(),
            Viewer::Direction(direction) => direction,
        }
    }
}

/// A light with its direction pre-normalised.
#[derive(Debug, Clone, Copy, PartialEq)]
enum PreparedLight {
    Directional { to_light: Vec3, color: Vec3 },
    Point { position: Vec3, color: Vec3 },
}

/// The material terms lighting needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Reflectance {
    /// `Ks`.
    pub specular: Vec3,
    /// `Ns`.
    pub shininess: f32,
}

/// [`Reflectance`] with its exponent's [`integer_exponent`] found once (per
/// triangle, in the shader's cache) rather than once per lane group.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct LaneReflectance {
    /// `Ks`.
    pub specular: Vec3,
    /// `Ns`.
    pub shininess: f32,
    /// `integer_exponent(shininess)`.
    whole: Option<u32>,
}

impl LaneReflectance {
    /// `reflectance` with its exponent classified.
    pub fn new(reflectance: &Reflectance) -> Self {
        let Reflectance { specular, shininess } = *reflectance;
        Self { specular, shininess, whole: integer_exponent(shininess) }
    }
}

/// Light arriving at a point, before multiplying by `Kd`: `color = ambient·Ka + Kd·diffuse + specular`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct LightTerms {
    /// Σ light · max(n·l, 0).
    pub diffuse: Vec3,
    /// Σ light · Ks · max(n·h, 0)^Ns.
    pub specular: Vec3,
}

/// The frame's lights, ready for shading.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LightSet {
    /// Ambient radiance.
    pub ambient: Vec3,
    lights: Vec<PreparedLight>,
    /// Every light's color is grey ([`is_grey`]), found once per frame.
    grey: bool,
    viewer: Viewer,
}

impl LightSet {
    /// Prepares `lighting` for a camera.
    pub fn new(lighting: &Lighting, viewer: Viewer) -> Self {
        let mut set = Self { ambient: Vec3::ZERO, lights: Vec::new(), grey: true, viewer };
        set.prepare(lighting, viewer);
        set
    }

    /// Prepares `lighting` for a camera in place, reusing the list's buffer (a
    /// renderer's steady frames allocate nothing for their lights).
    pub fn prepare(&mut self, lighting: &Lighting, viewer: Viewer) {
        self.ambient = lighting.ambient;
        self.viewer = viewer;
        self.lights.clear();
        self.lights.extend(lighting.lights.iter().map(|light| match *light {
            Light::Directional { direction, color } => {
                PreparedLight::Directional { to_light: -direction.normalize_or_zero(), color }
            }
            Light::Point { position, color } => PreparedLight::Point { position, color },
        }));
        self.grey = self.lights.iter().all(|light| match *light {
            PreparedLight::Directional { color, .. } | PreparedLight::Point { color, .. } => is_grey(color),
        });
    }

    /// Diffuse and specular light at `position` with unit `normal`.
    #[inline]
    pub fn terms(&self, position: Vec3, normal: Vec3, reflectance: &Reflectance) -> LightTerms {
        let to_viewer = self.viewer.towards_viewer(position);
        let mut terms = LightTerms::default();
        for light in &self.lights {
            let (to_light, color) = match *light {
                PreparedLight::Directional { to_light, color } => (to_light, color),
                PreparedLight::Point { position: at, color } => ((at - position).normalize_or_zero(), color),
            };
            let n_dot_l = normal.dot(to_light);
            if n_dot_l > 0.0 {
                terms.diffuse += color * n_dot_l;
                let half = (to_light + to_viewer).normalize_or_zero();
                let n_dot_h = normal.dot(half).max(0.0);
                terms.specular += color * reflectance.specular * power(n_dot_h, reflectance.shininess);
            }
        }
        terms
    }
}

/// [`LightTerms`] of several pixels, one per lane, in channels `C` ([`Channels`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LightTermsN<C> {
    /// Σ light · max(n·l, 0).
    pub diffuse: C,
    /// Σ light · Ks · max(n·h, 0)^Ns.
    pub specular: C,
}

impl LightSet {
    /// [`LightSet::terms`] of a lane vector's pixels, lane by lane bit-identical:
    /// the same operations in the same order, a light's contribution added only in
    /// the lanes where `n·l > 0` (computed in all, kept by a select).
    #[cfg(test)]
    pub fn terms_lanes<L: Lanes>(
        &self,
        position: Vec3s<L>,
        normal: Vec3s<L>,
        reflectance: &LaneReflectance,
    ) -> LightTermsN<Vec3s<L>> {
        self.terms_channels(position, normal, reflectance)
    }

    /// Whether every light's color is grey ([`is_grey`]): with a grey material,
    /// [`LightSet::terms_channels`] may then light one channel for all three.
    pub fn grey(&self) -> bool {
        self.grey
    }

    /// [`LightSet::terms_lanes`] in channels `C`: [`Grey`](super::lanes::Grey)
    /// only where [`LightSet::grey`] and the reflectance's `Ks` is grey, so that
    /// every color entering its sums is.
    #[inline(always)]
    pub fn terms_channels<L: Lanes, C: Channels<L>>(
        &self,
        position: Vec3s<L>,
        normal: Vec3s<L>,
        reflectance: &LaneReflectance,
    ) -> LightTermsN<C> {
        let set = position.x.set();
        let splat = |v: Vec3| Vec3s::<L>::splat_in(set, v);
        let to_viewer = match self.viewer {
            Viewer::Point(eye) => splat(eye).sub(position).normalize_or_zero(),
            Viewer::Direction(direction) => splat(direction),
        };
        let zero = C::color(set, Vec3::ZERO);
        let mut terms = LightTermsN { diffuse: zero, specular: zero };
        let whole = reflectance.whole;
        for light in &self.lights {
            let (to_light, color) = match *light {
                PreparedLight::Directional { to_light, color } => (splat(to_light), color),
                PreparedLight::Point { position: at, color } => {
                    (splat(at).sub(position).normalize_or_zero(), color)
                }
            };
            let n_dot_l = normal.dot(to_light);
            let lit = n_dot_l.gt(L::splat(set, 0.0));
            if !L::any(lit) {
                // No lane faces this light: the selects below would keep every lane's
                // terms as they are, so skipping the half vector and the lobe changes
                // no bit (on the Phong sphere the fill light misses most groups).
                continue;
            }
            let diffuse = terms.diffuse.add(C::color(set, color).scale(n_dot_l));
            let half = to_light.add(to_viewer).normalize_or_zero();
            // `f32::max(x, 0)` and `maxps(x, 0)` agree, NaN included (both give 0);
            // they may differ only in the sign of a zero, which `power` keeps and
            // the +0-started sums below erase.
            let n_dot_h = normal.dot(half).max(L::splat(set, 0.0));
            let lobe = power_lanes(n_dot_h, whole, reflectance.shininess);
            // `color * Ks * p` is `(color * Ks) * p`.
            let specular = terms.specular.add(C::color(set, color * reflectance.specular).scale(lobe));
            terms.diffuse = C::select_unless_all(lit, diffuse, terms.diffuse);
            terms.specular = C::select_unless_all(lit, specular, terms.specular);
        }
        terms
    }
}

/// The exponent as a whole number when [`power`] takes it by repeated squaring:
/// an integer in `0..=65536`. `exponent as u32` truncates, and every whole number
/// up to 2²⁴ is an f32, so the round trip is exact precisely for integers; the
/// same test as `exponent == exponent.trunc()`, without the `truncf` call that
/// baseline x86-64 (no SSE4.1 `roundss`) makes for `trunc` once per four pixels.
#[inline]
fn integer_exponent(exponent: f32) -> Option<u32> {
    let whole = exponent as u32;
    ((0.0..=65536.0).contains(&exponent) && whole as f32 == exponent).then_some(whole)
}

/// [`power`] of each lane; `whole` is `integer_exponent(exponent)`.
///
/// The same products as `power`'s loop in the same order, arranged so that the
/// exponent's trailing zero bits cost one multiply each and no test: `power`
/// squares `base` that often before its first `result *= square`, which is
/// `1 · square`, `square` bit for bit (a product with 1 is exact, and a NaN
/// operand comes back unchanged: `square` is an arithmetic result, never a
/// signalling NaN). Then the remaining bits as `power` takes them, without its
/// last, unused squaring.
#[inline(always)]
fn power_lanes<L: Lanes>(base: L, whole: Option<u32>, exponent: f32) -> L {
    if let Some(n) = whole {
        if n == 0 {
            return L::splat(base.set(), 1.0);
        }
        let mut square = base;
        for _ in 0..n.trailing_zeros() {
            square = square * square;
        }
        let mut result = square;
        let mut rest = n >> n.trailing_zeros() >> 1;
        while rest > 0 {
            square = square * square;
            if rest & 1 == 1 {
                result = result * square;
            }
            rest >>= 1;
        }
        result
    } else {
        base.map(|b| libm::powf(b, exponent))
    }
}

/// `base^exponent` for the specular lobe. Integer exponents (the usual `Ns`) use
/// exact repeated squaring, deterministic and far cheaper than `powf`; others go
/// through `libm::powf`.
#[inline]
pub(crate) fn power(base: f32, exponent: f32) -> f32 {
    if let Some(mut n) = integer_exponent(exponent) {
        let mut result = 1.0f32;
        let mut square = base;
        while n > 0 {
            if n & 1 == 1 {
                result *= square;
            }
            square *= square;
            n >>= 1;
        }
        result
    } else {
        libm::powf(base, exponent)
    }
}

#[cfg(test)]
mod tests {
    use super::super::lanes::Vec3x4;
    use super::*;

    /// Four vectors as lanes, vector `i` in lane `i`.
    fn pack(a: [Vec3; 4]) -> Vec3x4 {
        Vec3x4 {
            x: Vec4::new(a[0].x, a[1].x, a[2].x, a[3].x),
            y: Vec4::new(a[0].y, a[1].y, a[2].y, a[3].y),
            z: Vec4::new(a[0].z, a[1].z, a[2].z, a[3].z),
        }
    }

    #[test]
    fn integer_powers_match_libm_closely() {
        for exponent in [0.0f32, 1.0, 2.0, 5.0, 32.0, 100.0] {
            for base in [0.0f32, 0.3, 0.9, 0.999, 1.0] {
                let expected = libm::powf(base, exponent);
                assert!(
                    (power(base, exponent) - expected).abs() <= 1e-5 * expected.max(1e-30),
                    "{base}^{exponent}"
                );
            }
        }
        assert_eq!(power(0.5, 2.5), libm::powf(0.5, 2.5));
    }

    #[test]
    fn four_lane_terms_are_the_scalar_terms_bit_for_bit() {
        let lighting = Lighting {
            ambient: Vec3::splat(0.1),
            lights: vec![
                Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
                Light::Point { position: Vec3::new(1.0, 2.0, 3.0), color: Vec3::new(0.3, 0.6, 0.9) },
                // At a surface point: its direction normalises to zero.
                Light::Point { position: Vec3::new(0.25, -0.5, 0.0), color: Vec3::ONE },
            ],
        };
        let positions =
            [Vec3::new(0.25, -0.5, 0.0), Vec3::new(-1.0, 0.3, 0.7), Vec3::ZERO, Vec3::new(3.0, 3.0, -3.0)];
        let normals = [Vec3::Z, Vec3::new(0.6, 0.0, -0.8), Vec3::ZERO, Vec3::new(-0.48, 0.6, 0.64)];
        let bits = |v: Vec3| v.to_array().map(f32::to_bits);
        for viewer in [Viewer::Point(Vec3::new(0.0, 1.0, 3.0)), Viewer::Direction(Vec3::Y)] {
            let set = LightSet::new(&lighting, viewer);
            for shininess in [0.0, 1.0, 32.0, 7.5] {
                let reflectance = Reflectance { specular: Vec3::new(0.5, 0.25, 1.0), shininess };
                let four =
                    set.terms_lanes(pack(positions), pack(normals), &LaneReflectance::new(&reflectance));
                let (diffuse, specular) = (four.diffuse.lanes(), four.specular.lanes());
                for i in 0..4 {
                    let one = set.terms(positions[i], normals[i], &reflectance);
                    assert_eq!(
                        bits(diffuse[i]),
                        bits(one.diffuse),
                        "diffuse, lane {i}, {viewer:?}, Ns {shininess}"
                    );
                    assert_eq!(
                        bits(specular[i]),
                        bits(one.specular),
                        "specular, lane {i}, {viewer:?}, Ns {shininess}"
                    );
                }
            }
        }
    }

    /// [`four_lane_terms_are_the_scalar_terms_bit_for_bit`] with eight lanes (AVX2).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn eight_lane_terms_are_the_scalar_terms_bit_for_bit() {
        use super::super::lanes::F8;
        let Some(simd) = pulp::x86::V3::try_new() else { return };
        let lighting = Lighting {
            ambient: Vec3::splat(0.1),
            lights: vec![
                Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
                Light::Directional { direction: Vec3::new(0.8, -0.2, 0.4), color: Vec3::splat(0.18) },
                Light::Point { position: Vec3::new(1.0, 2.0, 3.0), color: Vec3::new(0.3, 0.6, 0.9) },
                // At a surface point: its direction normalises to zero.
                Light::Point { position: Vec3::new(0.25, -0.5, 0.0), color: Vec3::ONE },
            ],
        };
        let mut random = crate::test_random::Random(0xA5A5_5A5A_0F0F_F0F0);
        let bits = |v: Vec3| v.to_array().map(f32::to_bits);
        for round in 0..400 {
            let mut vector = |scale: f32| {
                Vec3::new(
                    random.float(-scale, scale),
                    random.float(-scale, scale),
                    random.float(-scale, scale),
                )
            };
            let mut positions: [Vec3; 8] = std::array::from_fn(|_| vector(3.0));
            let mut normals: [Vec3; 8] = std::array::from_fn(|_| vector(1.0).normalize_or_zero());
            if round % 4 == 0 {
                (positions[0], positions[3], normals[5]) =
                    (Vec3::new(0.25, -0.5, 0.0), Vec3::ZERO, Vec3::ZERO);
            }
            let pack = |a: [Vec3; 8]| Vec3s {
                x: F8::from_array(simd, a.map(|v| v.x)),
                y: F8::from_array(simd, a.map(|v| v.y)),
                z: F8::from_array(simd, a.map(|v| v.z)),
            };
            let lanes = |v: Vec3s<F8>| {
                let (x, y, z) = (v.x.to_array(), v.y.to_array(), v.z.to_array());
                std::array::from_fn::<Vec3, 8, _>(|i| Vec3::new(x[i], y[i], z[i]))
            };
            let viewer = if round % 2 == 0 {
                Viewer::Point(Vec3::new(0.0, 1.0, 3.0))
            } else {
                Viewer::Direction(Vec3::Y)
            };
            let set = LightSet::new(&lighting, viewer);
            let shininess = [0.0, 1.0, 32.0, 7.5][round % 4];
            let reflectance = Reflectance { specular: Vec3::new(0.5, 0.25, 1.0), shininess };
            let eight = set.terms_lanes(pack(positions), pack(normals), &LaneReflectance::new(&reflectance));
            let (diffuse, specular) = (lanes(eight.diffuse), lanes(eight.specular));
            for i in 0..8 {
                let one = set.terms(positions[i], normals[i], &reflectance);
                assert_eq!(bits(diffuse[i]), bits(one.diffuse), "diffuse, lane {i}, round {round}");
                assert_eq!(bits(specular[i]), bits(one.specular), "specular, lane {i}, round {round}");
            }
        }
    }

    #[test]
    fn integer_exponent_is_the_trunc_test_it_replaces() {
        let trunc_test = |e: f32| ((0.0..=65536.0).contains(&e) && e == e.trunc()).then_some(e as u32);
        let mut exponents = vec![
            -0.0,
            0.0,
            0.5,
            1.0,
            31.999998,
            32.0,
            32.000004,
            65535.5,
            65536.0,
            65536.01,
            -1.0,
            1e-45,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            4e9,
            -4e9,
        ];
        // Every f32 step near the integers where the representation gets coarse.
        for bits in (0..=65537.0f32.to_bits()).step_by(997) {
            exponents.push(f32::from_bits(bits));
        }
        for e in exponents {
            assert_eq!(integer_exponent(e), trunc_test(e), "exponent {e}");
        }
    }

    #[test]
    fn a_light_no_lane_faces_adds_nothing() {
        let lighting = Lighting {
            ambient: Vec3::ZERO,
            lights: vec![
                // Behind every normal below: no lane is lit, the lanes skip it.
                Light::Directional { direction: Vec3::Z, color: Vec3::ONE },
                Light::Directional { direction: Vec3::new(0.3, -0.2, -1.0), color: Vec3::splat(0.7) },
            ],
        };
        let set = LightSet::new(&lighting, Viewer::Point(Vec3::new(0.0, 1.0, 3.0)));
        let reflectance = Reflectance { specular: Vec3::splat(0.25), shininess: 32.0 };
        let normals: [Vec3; 8] =
            std::array::from_fn(|i| Vec3::new(i as f32 * 0.1 - 0.35, 0.2, 1.0).normalize());
        let positions: [Vec3; 8] = std::array::from_fn(|i| Vec3::new(0.1 * i as f32, -0.3, 0.5));
        let four = |a: &[Vec3]| Vec3x4 {
            x: Vec4::from_array(std::array::from_fn(|i| a[i].x)),
            y: Vec4::from_array(std::array::from_fn(|i| a[i].y)),
            z: Vec4::from_array(std::array::from_fn(|i| a[i].z)),
        };
        let bits = |v: Vec3| v.to_array().map(f32::to_bits);
        for half in [0, 4] {
            let range = half..half + 4;
            let terms4 = set.terms_lanes(
                four(&positions[range.clone()]),
                four(&normals[range]),
                &LaneReflectance::new(&reflectance),
            );
            let (diffuse4, specular4) = (terms4.diffuse.lanes(), terms4.specular.lanes());
            for lane in 0..4 {
                let i = half + lane;
                let one = set.terms(positions[i], normals[i], &reflectance);
                assert!(one.diffuse.x > 0.0, "the second light reaches lane {i}");
                assert_eq!(bits(diffuse4[lane]), bits(one.diffuse), "diffuse, 4 lanes, pixel {i}");
                assert_eq!(bits(specular4[lane]), bits(one.specular), "specular, 4 lanes, pixel {i}");
            }
        }
    }

    /// The lanes' squaring chain (trailing zero bits first) against `power`'s loop,
    /// bit for bit: every exponent up to 300 and larger ones of every bit length,
    /// on bases that are random in `[0, 1.2]` or special (0, −0, NaN, subnormal, 1).
    #[test]
    fn power_lanes_is_power_bit_for_bit() {
        let mut random = crate::test_random::Random(0x0C0F_FEE0_5EED_0001);
        let mut exponents: Vec<u32> = (0..=300).collect();
        for k in 9..=16 {
            exponents.extend([(1 << k) - 1, 1 << k, (1 << k) + 1, 3 << (k - 2), (1 << k) - 2]);
        }
        exponents.retain(|&n| n <= 65536);
        exponents.push(65536);
        let specials = [0.0, -0.0, f32::NAN, f32::from_bits(1), 1.0, 1e-20, 0.999_999_9, f32::MIN_POSITIVE];
        for n in exponents {
            let exponent = n as f32;
            let whole = integer_exponent(exponent);
            assert_eq!(whole, Some(n));
            for round in 0..8 {
                let bases: [f32; 4] = std::array::from_fn(|i| {
                    if round == 0 {
                        specials[i]
                    } else if round == 1 {
                        specials[i + 4]
                    } else {
                        random.float(0.0, 1.2)
                    }
                });
                let lanes = power_lanes(Vec4::from_array(bases), whole, exponent).to_array();
                for i in 0..4 {
                    assert_eq!(lanes[i].to_bits(), power(bases[i], exponent).to_bits(), "{}^{n}", bases[i]);
                }
                // Eight lanes (AVX2), the same bases twice over.
                #[cfg(target_arch = "x86_64")]
                if let Some(simd) = pulp::x86::V3::try_new() {
                    use super::super::lanes::F8;
                    let eight = F8::from_array(simd, std::array::from_fn(|i| bases[i % 4]));
                    let lanes = power_lanes(eight, whole, exponent).to_array();
                    for i in 0..8 {
                        let want = power(bases[i % 4], exponent).to_bits();
                        assert_eq!(lanes[i].to_bits(), want, "{}^{n}, 8 lanes", bases[i % 4]);
                    }
                }
            }
        }
    }

    #[test]
    fn head_on_light_gives_full_diffuse_and_specular() {
        let lighting = Lighting {
            ambient: Vec3::ZERO,
            lights: vec![Light::Directional { direction: Vec3::new(0.0, 0.0, -2.0), color: Vec3::ONE }],
        };
        let set = LightSet::new(&lighting, Viewer::Direction(Vec3::Z));
        let reflectance = Reflectance { specular: Vec3::splat(0.5), shininess: 8.0 };
        let terms = set.terms(Vec3::ZERO, Vec3::Z, &reflectance);
        assert_eq!(terms.diffuse, Vec3::ONE);
        assert_eq!(terms.specular, Vec3::splat(0.5));
        // Lit from behind: nothing.
        let behind = set.terms(Vec3::ZERO, -Vec3::Z, &reflectance);
        assert_eq!(behind, LightTerms::default());
    }

    #[test]
    fn grey_lights_one_channel_for_three_bit_for_bit() {
        use super::super::lanes::Grey;
        let white = Lighting {
            ambient: Vec3::splat(0.1),
            lights: vec![
                Light::Directional { direction: Vec3::new(-0.5, -1.0, -0.7), color: Vec3::splat(0.85) },
                Light::Point { position: Vec3::new(1.0, 2.0, 3.0), color: Vec3::splat(0.3) },
            ],
        };
        let viewer = Viewer::Point(Vec3::new(0.0, 1.0, 3.0));
        let set = LightSet::new(&white, viewer);
        assert!(set.grey());
        let positions = [Vec3::new(-1.0, 0.3, 0.7), Vec3::ZERO, Vec3::new(3.0, 3.0, -3.0), Vec3::X];
        let normals = [Vec3::new(0.6, 0.0, -0.8), Vec3::Z, Vec3::new(-0.48, 0.6, 0.64), -Vec3::Z];
        for shininess in [0.0, 1.0, 32.0, 7.5] {
            let reflectance = LaneReflectance::new(&Reflectance { specular: Vec3::splat(0.25), shininess });
            let three = set.terms_lanes(pack(positions), pack(normals), &reflectance);
            let one: LightTermsN<Grey<Vec4>> =
                set.terms_channels(pack(positions), pack(normals), &reflectance);
            let bits = |v: Vec4| v.to_array().map(f32::to_bits);
            for (channel, lanes) in
                [three.diffuse.x, three.diffuse.y, three.diffuse.z].into_iter().enumerate()
            {
                assert_eq!(bits(lanes), bits(one.diffuse.0), "diffuse channel {channel}, Ns {shininess}");
            }
            for (channel, lanes) in
                [three.specular.x, three.specular.y, three.specular.z].into_iter().enumerate()
            {
                assert_eq!(bits(lanes), bits(one.specular.0), "specular channel {channel}, Ns {shininess}");
            }
        }
        // One colored light, or one grey but for a component's sign of zero: not grey.
        let mut tinted = white.clone();
        tinted.lights.push(Light::Directional { direction: Vec3::Y, color: Vec3::new(0.3, 0.3, 0.31) });
        assert!(!LightSet::new(&tinted, viewer).grey());
        let mut signed = white;
        signed.lights[0] = Light::Directional { direction: Vec3::Y, color: Vec3::new(0.0, -0.0, 0.0) };
        assert!(!LightSet::new(&signed, viewer).grey());
    }
}
