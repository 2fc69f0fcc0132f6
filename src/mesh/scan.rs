//! A line-by-line check of OBJ and MTL text *before* tobj sees it.
//!
//! tobj's `LoadError` carries no line number, silently treats index 0 of `vt`/`vn` as
//! "absent", and panics on an MTL color with fewer than three values. So every line
//! tobj would reject, misread or choke on is found here first and reported with its
//! 1-based line number; tobj then only ever sees text it handles correctly.
//!
//! Lines are split exactly as tobj splits them (`BufRead::lines`: on `\n`, dropping one
//! trailing `\r`, so CRLF files work) and words as tobj splits them (`split_whitespace`).

use std::borrow::Cow;

use super::error::LineProblem;

/// A problem and the 1-based line it is on.
pub(crate) type LineError = (usize, LineProblem);

/// What the OBJ scan learned, for the loader.
#[derive(Debug, Default)]
pub(crate) struct ObjScan {
    /// `(line, library name as tobj reads it)` for each `mtllib`.
    pub mtllibs: Vec<(usize, String)>,
    /// `(line, material name as tobj reads it)` for each `usemtl`.
    pub usemtls: Vec<(usize, String)>,
    /// Lines of `usemtl` statements without a name: the default material follows.
    pub unnamed_usemtls: Vec<usize>,
    /// How many `v` statements there are.
    pub positions: usize,
    /// How many of them carry a color (`v x y z r g b`).
    pub colored_positions: usize,
    /// Every `l` polyline and `p` point statement, in file order.
    pub elements: Vec<Element>,
    /// Triangles the faces will make once fanned.
    pub triangles: usize,
    /// The line of the first `f`.
    pub first_face_line: Option<usize>,
    /// `(first line, keyword, lines)` of each keyword the OBJ format does not have.
    pub unknown_keywords: Vec<(usize, String, usize)>,
}

/// Every statement keyword of the OBJ format, including the free-form and
/// display ones gimbal ignores; anything else is unknown and warned about.
const OBJ_KEYWORDS: &[&str] = &[
    "v",
    "vt",
    "vn",
    "vp",
    "f",
    "l",
    "p",
    "o",
    "g",
    "s",
    "mg",
    "mtllib",
    "usemtl",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "bevel",
    "c_interp",
    "d_interp",
    "lod",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "maplib",
    "usemap",
    "call",
    "csh",
];

/// An `l` or `p` statement: 0-based position indices, resolved (negative ones counted back).
#[derive(Debug)]
pub(crate) struct Element {
    /// `true` for `l` (consecutive vertices joined), `false` for `p` (separate dots).
    pub polyline: bool,
    /// Position indices, in order.
    pub vertices: Vec<u32>,
}

/// Which attribute indices the face vertices of this file carry, set by the first one.
#[derive(Debug, Clone, Copy)]
struct FaceLayout {
    line: usize,
    has_uv: bool,
    has_normal: bool,
}

/// Running counts and state of the OBJ scan.
#[derive(Debug, Default)]
struct ObjCounts {
    positions: usize,
    uvs: usize,
    normals: usize,
    layout: Option<FaceLayout>,
}

/// The lines of `text` as `BufRead::lines` yields them, numbered from 1.
pub(crate) fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let body = text.strip_suffix('\n').unwrap_or(text);
    let lines = if text.is_empty() { None } else { Some(body.split('\n')) };
    lines.into_iter().flatten().enumerate().map(|(i, line)| (i + 1, line.strip_suffix('\r').unwrap_or(line)))
}

/// Scans OBJ text, returning what the loader needs or the first bad line.
pub(crate) fn scan_obj(text: &str) -> Result<ObjScan, LineError> {
    let mut scan = ObjScan::default();
    let mut counts = ObjCounts::default();
    for (number, line) in numbered_lines(text) {
        scan_obj_line(number, line, &mut scan, &mut counts).map_err(|problem| (number, problem))?;
    }
    scan.positions = counts.positions;
    Ok(scan)
}

fn scan_obj_line(
    number: usize,
    line: &str,
    scan: &mut ObjScan,
    counts: &mut ObjCounts,
) -> Result<(), LineProblem> {
    let line = without_comment(line);
    let mut words = line.split_whitespace();
    let Some(keyword) = words.next() else { return Ok(()) };
    match keyword {
        "v" => {
            let values = Values::gather(words);
            check_position(&values)?;
            counts.positions += 1;
            scan.colored_positions += usize::from(values.total == 6);
        }
        "vt" => {
            check_floats(keyword, &Values::gather(words), &[2, 3], "2 or 3")?;
            counts.uvs += 1;
        }
        "vn" => {
            check_floats(keyword, &Values::gather(words), &[3], "3")?;
            counts.normals += 1;
        }
        "f" => {
            scan.triangles += check_face(number, words, counts)?;
            scan.first_face_line.get_or_insert(number);
        }
        "l" | "p" => scan.elements.push(check_element(keyword, words, counts.positions)?),
        "mtllib" => scan.mtllibs.push((number, required_name(line, keyword)?)),
        "usemtl" => match name_after(line, keyword) {
            "" => scan.unnamed_usemtls.push(number),
            name => scan.usemtls.push((number, name.to_string())),
        },
        known if OBJ_KEYWORDS.contains(&known) => {}
        unknown => match scan.unknown_keywords.iter_mut().find(|(_, k, _)| k == unknown) {
            Some((_, _, lines)) => *lines += 1,
            None => scan.unknown_keywords.push((number, unknown.to_string(), 1)),
        },
    }
    Ok(())
}

/// The name after a `mtllib`, `usemtl`, `o` or `g` keyword: the rest of the statement,
/// trimmed, spaces inside kept (file and material names may contain them).
fn name_after<'a>(statement: &'a str, keyword: &str) -> &'a str {
    statement.trim_start().get(keyword.len()..).unwrap_or_default().trim()
}

/// [`name_after`], which must not be empty.
fn required_name(statement: &str, keyword: &str) -> Result<String, LineProblem> {
    let name = name_after(statement, keyword);
    if name.is_empty() {
        return Err(LineProblem::MissingName { keyword: keyword.to_string() });
    }
    Ok(name.to_string())
}

/// The first [`Values::CAPACITY`] values of a statement and how many it has in all,
/// gathered without allocating (this runs once per line of files with millions of lines).
pub(crate) struct Values<'a> {
    items: [&'a str; Values::CAPACITY],
    total: usize,
}

impl<'a> Values<'a> {
    /// More than any statement checked here takes.
    const CAPACITY: usize = 8;

    /// Gathers the words after a keyword.
    pub fn gather(words: impl Iterator<Item = &'a str>) -> Self {
        let mut values = Values { items: [""; Values::CAPACITY], total: 0 };
        for word in words {
            if let Some(slot) = values.items.get_mut(values.total) {
                *slot = word;
            }
            values.total += 1;
        }
        values
    }

    /// The values kept (all of them when there are at most [`Values::CAPACITY`]).
    pub fn kept(&self) -> &[&'a str] {
        &self.items[..self.total.min(Values::CAPACITY)]
    }
}

/// `v x y z`, `v x y z w` (w ≠ 0; tobj divides by it) or `v x y z r g b` (colors ignored).
fn check_position(values: &Values<'_>) -> Result<(), LineProblem> {
    let numbers = check_floats("v", values, &[3, 4, 6], "3, 4 (with w) or 6 (with a color)")?;
    if values.total == 4 {
        let (text, w) = (values.kept(), numbers[3]);
        if w == 0.0 {
            return Err(LineProblem::ZeroW);
        }
        for k in 0..3 {
            if !(numbers[k] / w).is_finite() {
                return Err(LineProblem::NotFinite {
                    keyword: "v".into(),
                    text: format!("{} / {}", text[k], text[3]),
                });
            }
        }
    }
    Ok(())
}

/// Parses every value as a finite `f32`, with one of the allowed counts (each at most
/// [`Values::CAPACITY`]). Returns them in the first slots of an array.
pub(crate) fn check_floats(
    keyword: &str,
    values: &Values<'_>,
    counts: &[usize],
    expected: &'static str,
) -> Result<[f32; Values::CAPACITY], LineProblem> {
    let kept = values.kept();
    if values.total == kept.len() && kept.last().is_some_and(|text| text.ends_with('\\')) {
        return Err(LineProblem::LineContinuation);
    }
    if !counts.contains(&values.total) {
        return Err(LineProblem::WrongCount { keyword: keyword.to_string(), expected, found: values.total });
    }
    let mut numbers = [0.0; Values::CAPACITY];
    for (number, text) in numbers.iter_mut().zip(kept) {
        *number = finite_float(keyword, text)?;
    }
    Ok(numbers)
}

/// One finite `f32`, parsed exactly as tobj parses it (`f32::from_str`).
pub(crate) fn finite_float(keyword: &str, text: &str) -> Result<f32, LineProblem> {
    let value: f32 = text
        .parse()
        .map_err(|_| LineProblem::NotANumber { keyword: keyword.to_string(), text: text.to_string() })?;
    if !value.is_finite() {
        if crate::number::non_finite_problem(text) == crate::number::NumberProblem::OutOfRange {
            return Err(LineProblem::OutOfF32Range { keyword: keyword.to_string(), text: text.to_string() });
        }
        return Err(LineProblem::NotFinite { keyword: keyword.to_string(), text: text.to_string() });
    }
    Ok(value)
}

/// Checks an `f` line and returns how many triangles it fans into.
fn check_face<'a>(
    number: usize,
    words: impl Iterator<Item = &'a str>,
    counts: &mut ObjCounts,
) -> Result<usize, LineProblem> {
    let mut found = 0;
    for text in words {
        if text.ends_with('\\') {
            return Err(LineProblem::LineContinuation);
        }
        check_face_vertex(number, text, counts)?;
        found += 1;
    }
    if found < 3 {
        return Err(LineProblem::TooFewFaceVertices { found });
    }
    Ok(found - 2)
}

/// Checks an `l` (at least two vertices) or `p` (at least one) statement. Only the
/// position index of each `v/vt` is used; texture coordinates of lines mean nothing here.
fn check_element<'a>(
    keyword: &str,
    words: impl Iterator<Item = &'a str>,
    positions: usize,
) -> Result<Element, LineProblem> {
    let mut vertices = Vec::new();
    for text in words {
        if text.ends_with('\\') {
            return Err(LineProblem::LineContinuation);
        }
        let bad = || LineProblem::BadFaceVertex { text: text.to_string() };
        let position = text.split('/').next().filter(|p| !p.is_empty()).ok_or_else(bad)?;
        check_index(Some(position), "vertex", positions, &bad)?;
        let index: i64 = position.parse().map_err(|_| bad())?;
        // In range by the check: 1..=positions or −positions..=−1.
        let zero_based = if index > 0 { index - 1 } else { positions as i64 + index };
        vertices.push(u32::try_from(zero_based).map_err(|_| bad())?);
    }
    let polyline = keyword == "l";
    let needed = if polyline { 2 } else { 1 };
    if vertices.len() < needed {
        let keyword = keyword.to_string();
        return Err(LineProblem::TooFewElementVertices { keyword, needed, found: vertices.len() });
    }
    Ok(Element { polyline, vertices })
}

/// Checks one `v`, `v/vt`, `v//vn` or `v/vt/vn` against the elements defined so far.
fn check_face_vertex(number: usize, text: &str, counts: &mut ObjCounts) -> Result<(), LineProblem> {
    let bad = || LineProblem::BadFaceVertex { text: text.to_string() };
    let mut parts = text.split('/');
    let slots = [parts.next(), parts.next(), parts.next()];
    if parts.next().is_some() || slots[0].is_none_or(str::is_empty) {
        return Err(bad());
    }
    let slot = |i: usize| slots[i].filter(|part| !part.is_empty());
    check_index(slot(0), "vertex", counts.positions, &bad)?;
    check_index(slot(1), "texture coordinate", counts.uvs, &bad)?;
    check_index(slot(2), "normal", counts.normals, &bad)?;
    let (has_uv, has_normal) = (slot(1).is_some(), slot(2).is_some());
    let layout = *counts.layout.get_or_insert(FaceLayout { line: number, has_uv, has_normal });
    if layout.has_uv != has_uv {
        return Err(LineProblem::MixedAttributes { element: "texture coordinate", first_line: layout.line });
    }
    if layout.has_normal != has_normal {
        return Err(LineProblem::MixedAttributes { element: "normal", first_line: layout.line });
    }
    Ok(())
}

/// An OBJ index names an element defined *before* its line: `1..=defined`, or
/// `-defined..=-1` counting back from the last one.
fn check_index(
    text: Option<&str>,
    element: &'static str,
    defined: usize,
    bad: &dyn Fn() -> LineProblem,
) -> Result<(), LineProblem> {
    let Some(text) = text else { return Ok(()) };
    let digits = text.strip_prefix('-').unwrap_or(text);
    if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) && digits.parse::<u32>().is_err() {
        return Err(LineProblem::IndexTooLarge { element, text: text.to_string() });
    }
    let index: i64 = text.parse().map_err(|_| bad())?;
    let defined_i64 = i64::try_from(defined).unwrap_or(i64::MAX);
    match index {
        0 => Err(LineProblem::ZeroIndex { element }),
        i if (1..=defined_i64).contains(&i) || (-defined_i64..=-1).contains(&i) => Ok(()),
        _ => Err(LineProblem::IndexOutOfRange { element, index, defined }),
    }
}

/// `line` up to its first `#`: OBJ and MTL comments run to the end of the line.
pub(crate) fn without_comment(line: &str) -> &str {
    line.split_once('#').map_or(line, |(before, _)| before)
}

/// Whether the line has a comment after a statement (`v 1 2 3 # note`), which tobj would
/// read as more values.
fn has_inline_comment(line: &str) -> bool {
    line.find('#').is_some_and(|at| !line[..at].trim().is_empty())
}

/// What a `usemtl` without a name becomes for tobj (which rejects an empty name): a
/// name no MTL defines (it holds a NUL), so the faces after it get the default material.
pub(crate) const UNNAMED_MATERIAL: &str = "\u{0}unnamed";

/// The text tobj should parse: inline comments cut off, names after `mtllib`, `usemtl`,
/// `o` and `g` written as `keyword name`, `l` (polyline) lines blanked
/// (tobj would otherwise fan a 3-point polyline into a triangle; the loader reads
/// them from [`ObjScan::elements`]), and `v` colors dropped unless `keep_colors` (a
/// file where only some vertices have one makes tobj fail). Line numbers are
/// preserved. Expects the byte-order mark removed.
pub(crate) fn text_for_tobj(text: &str, keep_colors: bool) -> Cow<'_, str> {
    let rewritten = |line: &str| -> Option<String> {
        let statement = without_comment(line);
        let mut words = statement.split_whitespace();
        match words.next() {
            Some("l") => Some(String::new()),
            Some("v") if !keep_colors && words.clone().count() == 6 => {
                Some(format!("v {}", words.take(3).collect::<Vec<_>>().join(" ")))
            }
            // tobj takes these names from after the line's first *space* and would
            // misread `\tusemtl red` or `usemtl\tred`: give it `keyword name`.
            Some("usemtl") if name_after(statement, "usemtl").is_empty() => {
                Some(format!("usemtl {UNNAMED_MATERIAL}"))
            }
            Some(keyword @ ("mtllib" | "usemtl" | "o" | "g")) => {
                let canonical = format!("{keyword} {}", name_after(statement, keyword));
                (canonical != line).then_some(canonical)
            }
            _ if has_inline_comment(line) => Some(statement.to_string()),
            _ => None,
        }
    };
    rewrite_lines(text, rewritten)
}

/// MTL text for tobj: inline comments cut off, line numbers preserved.
pub(crate) fn mtl_for_tobj(text: &str) -> Cow<'_, str> {
    rewrite_lines(text, |line| has_inline_comment(line).then(|| without_comment(line).to_string()))
}

/// Rewrites the lines `rewrite` returns a replacement for, copying only if there is one.
fn rewrite_lines<'a>(text: &'a str, rewrite: impl Fn(&str) -> Option<String>) -> Cow<'a, str> {
    if !numbered_lines(text).any(|(_, line)| rewrite(line).is_some()) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    for (_, line) in numbered_lines(text) {
        match rewrite(line) {
            Some(replacement) => out.push_str(&replacement),
            None => out.push_str(line),
        }
        out.push('\n');
    }
    Cow::Owned(out)
}

/// Scans MTL text for every statement tobj would reject or panic on.
pub(crate) fn scan_mtl(text: &str) -> Result<(), LineError> {
    for (number, line) in numbered_lines(text) {
        scan_mtl_line(line).map_err(|problem| (number, problem))?;
    }
    Ok(())
}

fn scan_mtl_line(line: &str) -> Result<(), LineProblem> {
    let trimmed = without_comment(line).trim();
    let mut words = trimmed.split_whitespace();
    let Some(keyword) = words.next() else { return Ok(()) };
    let values = Values::gather(words);
    let named = |keyword: &str| {
        if values.total == 0 {
            Err(LineProblem::MissingName { keyword: keyword.to_string() })
        } else {
            Ok(())
        }
    };
    match keyword {
        "newmtl" | "map_Ka" | "map_Kd" | "map_Ks" | "map_Bump" | "map_bump" | "map_Ns" | "map_ns"
        | "map_NS" | "bump" | "map_d" => named(keyword)?,
        "Ka" | "Kd" | "Ks" | "Ke" => {
            for &value in &check_floats(keyword, &values, &[3], "3")?[..3] {
                at_least_zero(keyword, value)?;
            }
        }
        "Ns" => at_least_zero(keyword, single_float(keyword, &values)?)?,
        "Ni" => drop(single_float(keyword, &values)?),
        "d" => {
            let value = single_float(keyword, &values)?;
            if !(0.0..=1.0).contains(&value) {
                return Err(LineProblem::OutOfRange { keyword: keyword.into(), value, allowed: "0..=1" });
            }
        }
        "illum" => {
            let text = values.kept().first().copied().unwrap_or_default();
            if text.parse::<u8>().is_err() {
                return Err(LineProblem::NotANumber { keyword: keyword.into(), text: text.into() });
            }
        }
        _ => {}
    }
    Ok(())
}

fn single_float(keyword: &str, values: &Values<'_>) -> Result<f32, LineProblem> {
    Ok(check_floats(keyword, values, &[1], "1")?[0])
}

fn at_least_zero(keyword: &str, value: f32) -> Result<(), LineProblem> {
    if value < 0.0 {
        return Err(LineProblem::OutOfRange { keyword: keyword.into(), value, allowed: "at least 0" });
    }
    Ok(())
}
