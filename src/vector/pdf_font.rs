//! The fonts a PDF figure embeds: for each face its text uses, a subset of that
//! very face (NewCM10 or NewCMMath, the PNG's own), holding only the glyphs drawn.
//!
//! Each face is embedded as a composite font (`/Type0`, `/Identity-H`) over a
//! `/CIDFontType0` whose program is the subset's CFF table (`/FontFile3`,
//! `/CIDFontType0C`, PDF 1.3): `subsetter` cuts the OpenType face down to the
//! glyphs used and makes its CFF CID-keyed with CID = the glyph's new index, so
//! a shown two-byte code is that index. Widths (`/W`) are the face's own
//! advances, so a viewer's pen moves as the layout's did; a `/ToUnicode` CMap
//! maps each glyph back to the character it sets, for text extraction.
//! Everything is derived from the glyph set alone, the six-letter subset tag
//! too (a hash, not a random draw), so the same figure gives the same bytes.

use std::collections::{BTreeMap, BTreeSet};

use pdf_writer::types::{CidFontType, FontFlags, SystemInfo, UnicodeCmap};
use pdf_writer::{Name, Pdf, Rect, Ref, Str};
use ttf_parser::{Face, GlyphId, RawFace, Tag};

use super::figure::{FontGlyph, Shape};
use crate::text::{FaceId, fonts};

/// Every face text can use, in the order their resources are named (`/F0`, `/F1`).
const FACES: [FaceId; 2] = [FaceId::Math, FaceId::Text];

/// How many objects [`PdfFonts::write`] writes per font.
pub(crate) const OBJECTS_PER_FONT: i32 = 5;

/// One face's subset, ready to write.
pub(crate) struct EmbeddedFont {
    /// The page resource name the content shows it by.
    pub(crate) resource: String,
    /// `ABCDEF+PostScriptName`: the subset tag and the face's name.
    base_font: String,
    /// Each original glyph index drawn, with its index (and CID) in the subset.
    codes: BTreeMap<u16, u16>,
    /// Advance of each subset glyph, by new index, in thousandths of an em.
    widths: Vec<f32>,
    /// The subset's CFF table: the font program.
    program: Vec<u8>,
    /// The `/ToUnicode` CMap.
    to_unicode: Vec<u8>,
    /// Font-wide metrics for the descriptor, in thousandths of an em.
    metrics: Metrics,
}

/// What a font descriptor says about a face, in thousandths of an em.
struct Metrics {
    bbox: Rect,
    italic_angle: f32,
    ascent: f32,
    descent: f32,
    cap_height: f32,
}

impl EmbeddedFont {
    /// The two-byte code that shows `glyph` (its index in the subset).
    pub(crate) fn code(&self, glyph: u16) -> Option<u16> {
        self.codes.get(&glyph).copied()
    }

    /// The advance of the glyph shown by `code`, in thousandths of an em, as `/W` says.
    pub(crate) fn width(&self, code: u16) -> f32 {
        self.widths.get(usize::from(code)).copied().unwrap_or(0.0)
    }
}

/// The embedded fonts of one PDF.
pub(crate) struct PdfFonts {
    fonts: Vec<(FaceId, EmbeddedFont)>,
}

impl PdfFonts {
    /// A subset of each face `shapes` show text in. A face that cannot be
    /// subset (never the case for the bundled faces) is left out, and its
    /// texts stay outlines.
    pub(crate) fn for_shapes(shapes: &[Shape]) -> Self {
        let mut used: BTreeMap<usize, BTreeSet<u16>> = BTreeMap::new();
        collect_glyphs(shapes, &mut used);
        let fonts = used
            .iter()
            .filter_map(|(&index, glyphs)| {
                let face = FACES[index];
                Some((face, embed(face, glyphs, format!("F{index}"))?))
            })
            .collect();
        Self { fonts }
    }

    /// The embedded font of `face`, if it is embedded.
    pub(crate) fn get(&self, face: FaceId) -> Option<&EmbeddedFont> {
        self.fonts.iter().find(|(f, _)| *f == face).map(|(_, font)| font)
    }

    /// Whether every glyph of `glyphs` can be shown as font text.
    pub(crate) fn shows_all(&self, glyphs: &[FontGlyph]) -> bool {
        glyphs.iter().all(|g| self.get(g.face).and_then(|font| font.code(g.glyph)).is_some())
    }

    /// The fonts with the first object number of each: [`OBJECTS_PER_FONT`] in a row from `first`.
    pub(crate) fn numbered(&self, first: i32) -> Vec<(&EmbeddedFont, Ref)> {
        let step = |i: usize| Ref::new(first + i as i32 * OBJECTS_PER_FONT);
        self.fonts.iter().enumerate().map(|(i, (_, font))| (font, step(i))).collect()
    }

    /// Writes every font's objects, numbered from `first` (see [`PdfFonts::numbered`]).
    pub(crate) fn write(&self, pdf: &mut Pdf, first: i32) {
        for (font, id) in self.numbered(first) {
            write_font(pdf, font, id);
        }
    }
}

/// Every glyph of every text among `shapes`, by face index in [`FACES`].
fn collect_glyphs(shapes: &[Shape], out: &mut BTreeMap<usize, BTreeSet<u16>>) {
    for shape in shapes {
        match shape {
            Shape::Text { glyphs, .. } => {
                for g in glyphs {
                    let index = FACES.iter().position(|f| *f == g.face).unwrap_or(0);
                    out.entry(index).or_default().insert(g.glyph);
                }
            }
            Shape::Layer { shapes, .. } => collect_glyphs(shapes, out),
            Shape::Fill { .. } | Shape::Surfaces { .. } | Shape::Stroke { .. } => {}
        }
    }
}

/// The subset of `face` holding `glyphs`, or `None` when the face cannot be subset.
fn embed(face: FaceId, glyphs: &BTreeSet<u16>, resource: String) -> Option<EmbeddedFont> {
    let loaded = fonts().ok()?.get(face);
    let face = &loaded.face;
    let data = face.raw_face().data;
    let mut remapper = subsetter::GlyphRemapper::new();
    // In ascending order: the new indices, and so the bytes, depend only on the set.
    let codes: BTreeMap<u16, u16> = glyphs.iter().map(|&g| (g, remapper.remap(g))).collect();
    let subset = subsetter::subset(data, 0, &remapper).ok()?;
    let program = RawFace::parse(&subset, 0).ok()?.table(Tag::from_bytes(b"CFF "))?.to_vec();
    let per_mille = 1000.0 / loaded.units_per_em;
    // The remapper numbers glyphs 0 (.notdef), 1, 2, ...: its order is the new index order.
    let mut widths = vec![0.0; usize::from(remapper.num_gids())];
    for old in remapper.remapped_gids() {
        if let (Some(new), Some(advance)) = (remapper.get(old), face.glyph_hor_advance(GlyphId(old))) {
            widths[usize::from(new)] = f32::from(advance) * per_mille;
        }
    }
    let name = postscript_name(face)?;
    let base_font = format!("{}+{name}", subset_tag(&name, glyphs));
    let to_unicode = to_unicode(face, &codes);
    Some(EmbeddedFont {
        resource,
        base_font,
        codes,
        widths,
        program,
        to_unicode,
        metrics: metrics(face, per_mille),
    })
}

fn metrics(face: &Face, per_mille: f32) -> Metrics {
    let b = face.global_bounding_box();
    let scale = |v: i16| f32::from(v) * per_mille;
    Metrics {
        bbox: Rect::new(scale(b.x_min), scale(b.y_min), scale(b.x_max), scale(b.y_max)),
        italic_angle: face.italic_angle(),
        ascent: scale(face.ascender()),
        descent: scale(face.descender()),
        cap_height: scale(face.capital_height().unwrap_or(face.ascender())),
    }
}

fn postscript_name(face: &Face) -> Option<String> {
    face.names()
        .into_iter()
        .filter(|n| n.name_id == ttf_parser::name_id::POST_SCRIPT_NAME)
        .find_map(|n| n.to_string())
}

/// Six capital letters from a hash of the face's name and the glyph set
/// (FNV-1a, 64 bits): the same subset always gets the same tag, and two
/// different subsets of one face almost never share one.
fn subset_tag(name: &str, glyphs: &BTreeSet<u16>) -> String {
    let bytes = name.bytes().chain(glyphs.iter().flat_map(|g| g.to_be_bytes()));
    let mut hash =
        bytes.fold(0xcbf2_9ce4_8422_2325_u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3));
    (0..6)
        .map(|_| {
            let letter = b'A' + (hash % 26) as u8;
            hash /= 26;
            char::from(letter)
        })
        .collect()
}

/// Each glyph's character: the one the face's character map sends to it,
/// else, for a variant (`uni1D45D.ssty1`, `parenleft.v2`), its base glyph's.
fn characters(face: &Face, glyphs: impl Iterator<Item = u16>) -> BTreeMap<u16, char> {
    let mut by_glyph: BTreeMap<u16, char> = BTreeMap::new();
    for subtable in face.tables().cmap.into_iter().flat_map(|c| c.subtables).filter(|s| s.is_unicode()) {
        subtable.codepoints(|code| {
            let (Some(c), Some(g)) = (char::from_u32(code), subtable.glyph_index(code)) else { return };
            // The smallest character for a glyph several map to: deterministic.
            by_glyph.entry(g.0).and_modify(|e| *e = (*e).min(c)).or_insert(c);
        });
    }
    glyphs
        .filter_map(|g| {
            let found = by_glyph.get(&g).copied().or_else(|| {
                let base = face.glyph_name(GlyphId(g))?.split('.').next()?;
                let base_glyph = face.glyph_index_by_name(base)?;
                by_glyph.get(&base_glyph.0).copied()
            });
            Some((g, found?))
        })
        .collect()
}

/// The `/ToUnicode` CMap from each shown code to its glyph's character.
fn to_unicode(face: &Face, codes: &BTreeMap<u16, u16>) -> Vec<u8> {
    let info = system_info();
    let mut cmap = UnicodeCmap::new(Name(b"Custom"), info);
    for (glyph, c) in characters(face, codes.keys().copied()) {
        if let Some(&code) = codes.get(&glyph) {
            cmap.pair(code, c);
        }
    }
    cmap.finish().to_vec()
}

fn system_info() -> SystemInfo<'static> {
    SystemInfo { registry: Str(b"Adobe"), ordering: Str(b"Identity"), supplement: 0 }
}

/// The font's five objects from `id` on: Type0 font, CIDFont, descriptor, program, ToUnicode.
fn write_font(pdf: &mut Pdf, font: &EmbeddedFont, id: Ref) {
    let [cid_id, descriptor_id, program_id, cmap_id] = [1, 2, 3, 4].map(|k| Ref::new(id.get() + k));
    let name = Name(font.base_font.as_bytes());
    pdf.type0_font(id)
        .base_font(name)
        .encoding_predefined(Name(b"Identity-H"))
        .descendant_font(cid_id)
        .to_unicode(cmap_id);
    let mut cid = pdf.cid_font(cid_id);
    cid.subtype(CidFontType::Type0).base_font(name).system_info(system_info()).font_descriptor(descriptor_id);
    cid.widths().consecutive(0, font.widths.iter().copied());
    drop(cid);
    let m = &font.metrics;
    pdf.font_descriptor(descriptor_id)
        .name(name)
        .flags(FontFlags::SYMBOLIC | FontFlags::SERIF)
        .bbox(m.bbox)
        .italic_angle(m.italic_angle)
        .ascent(m.ascent)
        .descent(m.descent)
        .cap_height(m.cap_height)
        .stem_v(80.0)
        .font_file3(program_id);
    pdf.stream(program_id, &font.program).pair(Name(b"Subtype"), Name(b"CIDFontType0C"));
    pdf.cmap(cmap_id, &font.to_unicode);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_subset_tag_is_six_capitals_fixed_by_the_glyph_set() {
        let a: BTreeSet<u16> = [3, 7, 9].into();
        let b: BTreeSet<u16> = [3, 7, 10].into();
        let tag = subset_tag("NewCM10-Regular", &a);
        assert_eq!(tag.len(), 6);
        assert!(tag.bytes().all(|c| c.is_ascii_uppercase()));
        assert_eq!(tag, subset_tag("NewCM10-Regular", &a));
        assert_ne!(tag, subset_tag("NewCM10-Regular", &b));
    }

    #[test]
    fn a_math_italic_letter_and_a_script_prime_map_back_to_their_characters() {
        let face = &fonts().unwrap().math.face;
        let set = crate::text::set("$p'$", 20.0).unwrap();
        let glyphs: Vec<u16> = set.glyphs.iter().map(|g| g.glyph).collect();
        let found = characters(face, glyphs.iter().copied());
        let text: String = glyphs.iter().filter_map(|g| found.get(g)).collect();
        // Math italic p, then the prime (its script-size variant, set as a superscript).
        assert_eq!(text, "\u{1D45D}\u{2032}", "{glyphs:?}");
    }

    #[test]
    fn widths_are_the_faces_advances_in_thousandths_of_an_em() {
        let set = crate::text::set("Step 3: $x$", 20.0).unwrap();
        let glyphs: BTreeSet<u16> =
            set.glyphs.iter().filter(|g| g.face == FaceId::Text).map(|g| g.glyph).collect();
        let font = embed(FaceId::Text, &glyphs, "F1".into()).unwrap();
        let loaded = &fonts().unwrap().text;
        for &g in &glyphs {
            let advance = f32::from(loaded.face.glyph_hor_advance(GlyphId(g)).unwrap());
            assert_eq!(font.width(font.code(g).unwrap()), advance * 1000.0 / loaded.units_per_em);
        }
        // Only the glyphs drawn (and .notdef) are in the subset, numbered in order.
        assert_eq!(font.widths.len(), glyphs.len() + 1);
        assert!(font.codes.values().copied().eq(1..=glyphs.len() as u16));
    }
}
