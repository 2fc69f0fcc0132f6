//! Setting parsed notation: glyphs and rules placed as TeX places them.
//!
//! Positions are in pixels from the start of the baseline, y up (TeX's sense;
//! the rasterizer flips it). Where TeX looks up a font parameter this reads the
//! math face's OpenType MATH constants: script sizes, superscript and subscript
//! shifts, the fraction bar on the math axis, the radical's gap and rule
//! (The TeXbook, appendix G, rules 11–18, as the OpenType MATH table restates them).

use ttf_parser::GlyphId;

use super::constants::Constants;
use super::error::TextError;
use super::fonts::{FaceId, Fonts, fonts};
use super::math::Node;
use super::symbols::Class;

/// The largest text size, in pixels per em.
pub const MAX_SIZE: f32 = 2048.0;
/// The deepest script level that still shrinks (TeX's scriptscript style).
const MAX_LEVEL: u8 = 2;
/// One mu: 1/18 em, TeX's unit of math spacing.
const MU: f32 = 1.0 / 18.0;
/// Space on each side of a fraction's bar (TeX's `\nulldelimiterspace`, 1.2 pt of 10 pt).
const FRACTION_PAD: f32 = 0.12;

/// One glyph, placed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedGlyph {
    /// The face it comes from.
    pub face: FaceId,
    /// Glyph index in that face.
    pub glyph: u16,
    /// Size in pixels per em.
    pub size: f32,
    /// Pen position: x from the start, y of its baseline (up).
    pub x: f32,
    /// Baseline height above the label's baseline.
    pub y: f32,
}

/// A filled rectangle: a fraction bar, a radical's rule, a bar accent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rule {
    /// Left edge.
    pub x: f32,
    /// Bottom edge, above the baseline.
    pub y: f32,
    /// Width, > 0.
    pub width: f32,
    /// Thickness, > 0.
    pub height: f32,
}

/// A set piece of text: what to draw and how much room it takes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TextLayout {
    /// The glyphs.
    pub glyphs: Vec<PlacedGlyph>,
    /// The rules.
    pub rules: Vec<Rule>,
    /// Advance width in pixels.
    pub width: f32,
    /// Ink height above the baseline (≥ 0).
    pub ascent: f32,
    /// Ink depth below the baseline (≥ 0).
    pub descent: f32,
}

/// Sets `nodes` ([`super::parse`]) at `size` pixels per em.
///
/// ```
/// let plain = gimbal::text::layout(&gimbal::text::parse("x").unwrap(), 20.0).unwrap();
/// let script = gimbal::text::layout(&gimbal::text::parse("$x^2$").unwrap(), 20.0).unwrap();
/// // The superscript sits higher than any lower-case letter reaches.
/// assert!(script.ascent > plain.ascent);
/// assert!(gimbal::text::layout(&[], f32::NAN).is_err());
/// ```
pub fn layout(nodes: &[Node], size: f32) -> Result<TextLayout, TextError> {
    if !(size.is_finite() && size > 0.0 && size <= MAX_SIZE) {
        return Err(TextError::BadSize { size, max: MAX_SIZE });
    }
    let fonts = fonts()?;
    let setter = Setter { fonts, constants: Constants::read(&fonts.math), size };
    let set = setter.list(nodes, 0)?;
    Ok(TextLayout {
        glyphs: set.glyphs,
        rules: set.rules,
        width: set.width,
        ascent: set.ascent,
        descent: set.descent,
    })
}

/// A box under construction: [`TextLayout`] plus what its neighbours need to know.
#[derive(Debug, Clone, Default)]
struct Set {
    glyphs: Vec<PlacedGlyph>,
    rules: Vec<Rule>,
    width: f32,
    ascent: f32,
    descent: f32,
    /// Italic correction of a lone glyph (px), added before a superscript.
    italic: f32,
    /// Top-accent attachment x of a lone glyph (px), where `\vec` centres its arrow.
    accent_x: Option<f32>,
}

impl Set {
    /// Appends `other` at pen position `x`, raised by `dy`.
    fn place(&mut self, other: Set, x: f32, dy: f32) {
        let moved = other.glyphs.into_iter().map(|g| PlacedGlyph { x: g.x + x, y: g.y + dy, ..g });
        self.glyphs.extend(moved);
        self.rules.extend(other.rules.into_iter().map(|r| Rule { x: r.x + x, y: r.y + dy, ..r }));
        self.ascent = self.ascent.max(other.ascent + dy);
        self.descent = self.descent.max(other.descent - dy);
    }

    /// Appends `other` at the end of the line.
    fn push(&mut self, other: Set) {
        let x = self.width;
        self.width += other.width;
        self.place(other, x, 0.0);
        self.italic = 0.0;
        self.accent_x = None;
    }

    fn rule(&mut self, rule: Rule) {
        self.ascent = self.ascent.max(rule.y + rule.height);
        self.descent = self.descent.max(-rule.y);
        self.rules.push(rule);
    }
}

struct Setter<'f> {
    fonts: &'f Fonts,
    constants: Constants,
    /// Pixels per em of the text style.
    size: f32,
}

impl Setter<'_> {
    /// Pixels per em at a script level.
    fn size_at(&self, level: u8) -> f32 {
        match level {
            0 => self.size,
            1 => self.size * self.constants.script_scale,
            _ => self.size * self.constants.script_script_scale,
        }
    }

    /// A list of atoms with TeX's inter-atom spacing (rules 5 and 20 of appendix G).
    fn list(&self, nodes: &[Node], level: u8) -> Result<Set, TextError> {
        let size = self.size_at(level);
        let mut out = Set::default();
        let mut previous: Option<Class> = None;
        for node in nodes {
            if let Node::Space(em) = node {
                out.width += em * size;
                continue;
            }
            let mut class = class_of(node);
            // A binary operator with nothing to its left is unary: −1, (−x).
            if class == Class::Bin
                && previous.is_none_or(|p| {
                    matches!(p, Class::Bin | Class::Op | Class::Rel | Class::Open | Class::Punct)
                })
            {
                class = Class::Ord;
            }
            if let Some(previous) = previous {
                out.width += spacing(previous, class, level) * MU * size;
            }
            let set = self.node(node, level)?;
            let (italic, accent_x) = (set.italic, set.accent_x);
            let lone = out.glyphs.is_empty() && nodes.len() == 1;
            out.push(set);
            if lone {
                (out.italic, out.accent_x) = (italic, accent_x);
            }
            previous = Some(class);
        }
        Ok(out)
    }

    fn node(&self, node: &Node, level: u8) -> Result<Set, TextError> {
        let size = self.size_at(level);
        match node {
            Node::Symbol { ch, position, .. } => self.glyph(FaceId::Math, *ch, *position, size),
            Node::Text { text, position } => self.words(text, *position, size),
            Node::Operator { name, position } => self.words(name, *position, size),
            Node::Group(nodes) => self.list(nodes, level),
            Node::Scripts { base, sub, sup } => self.scripts(base, sub.as_deref(), sup.as_deref(), level),
            Node::Fraction { numerator, denominator } => self.fraction(numerator, denominator, level),
            Node::Root(body) => self.root(body, level),
            Node::VecAccent(body) => self.arrow_accent(body, level),
            Node::Bar(body) => self.bar(body, level),
            Node::Space(em) => Ok(Set { width: em * size, ..Set::default() }),
        }
    }

    /// One character in `face` (falling back to the other face), or a missing-glyph error.
    fn glyph(&self, face: FaceId, ch: char, position: usize, size: f32) -> Result<Set, TextError> {
        let other = if face == FaceId::Math { FaceId::Text } else { FaceId::Math };
        for id in [face, other] {
            if let Some(glyph) = self.fonts.get(id).face.glyph_index(ch) {
                return Ok(self.glyph_box(id, glyph, size));
            }
        }
        Err(TextError::MissingGlyph { character: ch, code: ch as u32, position })
    }

    /// A glyph's box: its advance, its ink above and below the baseline, its italic correction.
    fn glyph_box(&self, id: FaceId, glyph: GlyphId, size: f32) -> Set {
        let loaded = self.fonts.get(id);
        let scale = size / loaded.units_per_em;
        let advance = f32::from(loaded.face.glyph_hor_advance(glyph).unwrap_or(0)) * scale;
        let (ascent, descent) = loaded.face.glyph_bounding_box(glyph).map_or((0.0, 0.0), |b| {
            ((f32::from(b.y_max) * scale).max(0.0), (-f32::from(b.y_min) * scale).max(0.0))
        });
        let info = loaded.face.tables().math.and_then(|m| m.glyph_info);
        let italic = info
            .and_then(|i| i.italic_corrections)
            .and_then(|c| c.get(glyph))
            .map_or(0.0, |v| f32::from(v.value) * scale);
        let accent_x = info
            .and_then(|i| i.top_accent_attachments)
            .and_then(|c| c.get(glyph))
            .map(|v| f32::from(v.value) * scale);
        let placed = PlacedGlyph { face: id, glyph: glyph.0, size, x: 0.0, y: 0.0 };
        Set { glyphs: vec![placed], rules: Vec::new(), width: advance, ascent, descent, italic, accent_x }
    }

    /// Upright words in the text face, glyph after glyph (no kerning or ligatures).
    fn words(&self, text: &str, position: usize, size: f32) -> Result<Set, TextError> {
        let mut out = Set::default();
        for (i, ch) in text.char_indices() {
            out.push(self.glyph(FaceId::Text, ch, position + i, size)?);
        }
        Ok(out)
    }

    /// Rule 18: scripts raised and lowered by the MATH shifts, the superscript past the italic correction.
    fn scripts(
        &self,
        base: &Node,
        sub: Option<&[Node]>,
        sup: Option<&[Node]>,
        level: u8,
    ) -> Result<Set, TextError> {
        let c = &self.constants;
        let size = self.size_at(level);
        let script_level = (level + 1).min(MAX_LEVEL);
        let single_glyph = matches!(base, Node::Symbol { .. });
        let mut base = self.node(base, level)?;
        // TeX reads p'_x as p^{\prime}_x: both scripts belong to the base, so the
        // subscript sits under the prime, at the base's own right edge.
        let sub_x = base.width;
        // A prime is a raised glyph already: it follows the base at full size, and a superscript follows it.
        let primes = sup.map_or(0, |s| s.iter().take_while(|n| is_prime(n)).count());
        if primes > 0 {
            let (italic, mut primed) = (base.italic, Set::default());
            primed.push(base);
            primed.width += italic;
            for prime in sup.unwrap_or_default().iter().take(primes) {
                primed.push(self.node(prime, level)?);
            }
            base = primed;
        }
        let sup = sup.map(|s| &s[primes..]).filter(|s| !s.is_empty());
        let sup = sup.map(|s| self.list(s, script_level)).transpose()?;
        let sub = sub.map(|s| self.list(s, script_level)).transpose()?;
        if sup.is_none() && sub.is_none() {
            return Ok(base);
        }
        // Rule 18a: the baseline drops apply to a compound base only, not to a single character.
        let (base_ascent, base_descent) =
            if single_glyph && primes == 0 { (0.0, 0.0) } else { (base.ascent, base.descent) };
        let mut up = sup.as_ref().map(|s| {
            (c.sup_shift_up * size)
                .max(base_ascent - c.sup_baseline_drop_max * size)
                .max(s.descent + c.sup_bottom_min * size)
        });
        let mut down = sub.as_ref().map(|s| {
            (c.sub_shift_down * size)
                .max(base_descent + c.sub_baseline_drop_min * size)
                .max(s.ascent - c.sub_top_max * size)
        });
        if let (Some(u), Some(d), Some(sp), Some(sb)) = (up.as_mut(), down.as_mut(), &sup, &sub) {
            let gap = (*u - sp.descent) - (sb.ascent - *d);
            if gap < c.sub_sup_gap_min * size {
                *d += c.sub_sup_gap_min * size - gap;
            }
        }
        let (italic, width) = (base.italic, base.width);
        let mut out = Set::default();
        out.push(base);
        let mut right = width;
        if let (Some(s), Some(u)) = (sup, up) {
            right = right.max(width + italic + s.width);
            out.place(s, width + italic, u);
        }
        if let (Some(s), Some(d)) = (sub, down) {
            right = right.max(sub_x + s.width);
            out.place(s, sub_x, -d);
        }
        out.width = right + c.space_after_script * size;
        Ok(out)
    }

    /// Rule 15, text style: numerator and denominator one level smaller, the bar on the math axis.
    fn fraction(&self, numerator: &[Node], denominator: &[Node], level: u8) -> Result<Set, TextError> {
        let c = &self.constants;
        let size = self.size_at(level);
        let inner = (level + 1).min(MAX_LEVEL);
        let (top, bottom) = (self.list(numerator, inner)?, self.list(denominator, inner)?);
        let (axis, rule) = (c.axis_height * size, c.fraction_rule * size);
        let up =
            (c.numerator_shift_up * size).max(axis + rule / 2.0 + c.numerator_gap_min * size + top.descent);
        let down = (c.denominator_shift_down * size)
            .max(bottom.ascent + c.denominator_gap_min * size - (axis - rule / 2.0));
        let pad = FRACTION_PAD * size;
        let inner_width = top.width.max(bottom.width);
        let mut out = Set { width: inner_width + 2.0 * pad, ..Set::default() };
        let (top_x, bottom_x) =
            (pad + (inner_width - top.width) / 2.0, pad + (inner_width - bottom.width) / 2.0);
        out.place(top, top_x, up);
        out.place(bottom, bottom_x, -down);
        out.rule(Rule { x: pad, y: axis - rule / 2.0, width: inner_width.max(rule), height: rule });
        Ok(out)
    }

    /// Rule 11: the radical sign tall enough for its body (a larger MATH variant when needed), a rule over the body.
    fn root(&self, body: &[Node], level: u8) -> Result<Set, TextError> {
        let c = &self.constants;
        let size = self.size_at(level);
        let body = self.list(body, level)?;
        let (rule, mut gap) = (c.radical_rule * size, c.radical_gap * size);
        let needed = body.ascent + body.descent + gap + rule;
        let sign = self.tall_enough(FaceId::Math, '√', needed, size)?;
        let sign_height = sign.ascent + sign.descent;
        gap += (sign_height - needed).max(0.0) / 2.0;
        let top = body.ascent + gap + rule;
        let sign_width = sign.width;
        let mut out = Set::default();
        // Raise the sign so its top meets the rule's top.
        let raise = top - sign.ascent;
        out.place(sign, 0.0, raise);
        out.width = sign_width;
        out.rule(Rule { x: sign_width, y: top - rule, width: body.width.max(rule), height: rule });
        out.ascent = out.ascent.max(top + c.radical_extra_ascender * size);
        let body_width = body.width;
        out.place(body, sign_width, 0.0);
        out.width = sign_width + body_width;
        Ok(out)
    }

    /// The glyph of `ch` or its first vertical MATH variant at least `height` pixels tall (the largest if none is).
    fn tall_enough(&self, id: FaceId, ch: char, height: f32, size: f32) -> Result<Set, TextError> {
        let loaded = self.fonts.get(id);
        let Some(base) = loaded.face.glyph_index(ch) else {
            return Err(TextError::MissingGlyph { character: ch, code: ch as u32, position: 0 });
        };
        let mut best = self.glyph_box(id, base, size);
        let variants = loaded.face.tables().math.and_then(|m| m.variants);
        if let Some(construction) = variants.and_then(|v| v.vertical_constructions.get(base)) {
            for variant in construction.variants {
                if best.ascent + best.descent >= height {
                    break;
                }
                best = self.glyph_box(id, variant.variant_glyph, size);
            }
        }
        Ok(best)
    }

    /// The glyph of `ch` or its first horizontal MATH variant at least `width` pixels wide.
    fn wide_enough(&self, ch: char, width: f32, size: f32) -> Result<Set, TextError> {
        let loaded = &self.fonts.math;
        let Some(base) = loaded.face.glyph_index(ch) else {
            return Err(TextError::MissingGlyph { character: ch, code: ch as u32, position: 0 });
        };
        let ink = |g: GlyphId| {
            loaded
                .face
                .glyph_bounding_box(g)
                .map_or(0.0, |b| f32::from(b.x_max - b.x_min) * size / loaded.units_per_em)
        };
        let mut best = base;
        let variants = loaded.face.tables().math.and_then(|m| m.variants);
        if let Some(construction) = variants.and_then(|v| v.horizontal_constructions.get(base)) {
            for variant in construction.variants {
                if ink(best) >= width {
                    break;
                }
                best = variant.variant_glyph;
            }
        }
        Ok(self.glyph_box(FaceId::Math, best, size))
    }

    /// `\vec`: the combining arrow above (U+20D7), centred on the base's accent point, raised over tall bases.
    fn arrow_accent(&self, body: &[Node], level: u8) -> Result<Set, TextError> {
        let size = self.size_at(level);
        let base = self.list(body, level)?;
        let arrow = self.wide_enough('\u{20D7}', base.width * 0.8, size)?;
        let loaded = &self.fonts.math;
        let (ink_left, ink_right) = arrow
            .glyphs
            .first()
            .and_then(|g| loaded.face.glyph_bounding_box(GlyphId(g.glyph)))
            .map_or((0.0, arrow.width), |b| {
                let scale = size / loaded.units_per_em;
                (f32::from(b.x_min) * scale, f32::from(b.x_max) * scale)
            });
        let arrow_centre = arrow.accent_x.unwrap_or((ink_left + ink_right) / 2.0);
        let base_centre = base.accent_x.unwrap_or(base.width / 2.0);
        let raise = (base.ascent - self.constants.accent_base_height * size).max(0.0);
        let (width, italic) = (base.width, base.italic);
        let mut out = Set::default();
        out.push(base);
        out.place(Set { width: 0.0, ..arrow }, base_centre - arrow_centre, raise);
        out.width = width;
        out.italic = italic;
        Ok(out)
    }

    /// `\bar`: a rule above the base (the MATH overbar gap and thickness).
    fn bar(&self, body: &[Node], level: u8) -> Result<Set, TextError> {
        let c = &self.constants;
        let size = self.size_at(level);
        let base = self.list(body, level)?;
        let bottom = base.ascent + c.overbar_gap * size;
        let thickness = c.overbar_rule * size;
        let width = base.width;
        let mut out = Set::default();
        out.push(base);
        out.rule(Rule { x: 0.0, y: bottom, width: width.max(thickness), height: thickness });
        out.ascent += c.overbar_extra * size;
        Ok(out)
    }
}

fn is_prime(node: &Node) -> bool {
    matches!(node, Node::Symbol { ch: '\u{2032}', .. })
}

/// The class a node spaces as: symbols their own, function names Op, everything else Ord.
fn class_of(node: &Node) -> Class {
    match node {
        Node::Symbol { class, .. } => *class,
        Node::Operator { .. } => Class::Op,
        Node::Scripts { base, .. } => match class_of(base) {
            Class::Op => Class::Op,
            _ => Class::Ord,
        },
        _ => Class::Ord,
    }
}

/// Space between two atoms in mu (The TeXbook, ch. 18's table); medium and thick spaces vanish in scripts.
fn spacing(left: Class, right: Class, level: u8) -> f32 {
    use Class::*;
    let (mu, scripts_too) = match (left, right) {
        (Ord | Close, Op) | (Op, Ord | Op) => (3.0, true),
        (Ord | Close | Rel | Open | Punct, Bin) | (Bin, Ord | Op | Open) => (4.0, false),
        (Ord | Op | Close | Bin, Rel) | (Rel, Ord | Op | Open) => (5.0, false),
        (Bin, _) | (_, Bin) => (4.0, false),
        (Punct, _) => (3.0, false),
        _ => (0.0, true),
    };
    if level == 0 || scripts_too { mu } else { 0.0 }
}
