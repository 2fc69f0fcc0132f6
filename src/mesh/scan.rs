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
    /// Triangles the faces will make once fanned.
    pub triangles: usize,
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

/// Checks `bytes` is UTF-8, naming the first line that is not.
pub(crate) fn utf8(bytes: &[u8]) -> Result<&str, LineError> {
    std::str::from_utf8(bytes).map_err(|error| {
        let line = bytes[..error.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1;
        (line, LineProblem::NotUtf8)
    })
}

/// Scans OBJ text, returning what the loader needs or the first bad line.
pub(crate) fn scan_obj(text: &str) -> Result<ObjScan, LineError> {
    let mut scan = ObjScan::default();
    let mut counts = ObjCounts::default();
    for (number, line) in numbered_lines(text) {
        scan_obj_line(number, line, &mut scan, &mut counts).map_err(|problem| (number, problem))?;
    }
    Ok(scan)
}

fn scan_obj_line(number: usize, line: &str, scan: &mut ObjScan, counts: &mut ObjCounts) -> Result<(), LineProblem> {
    let mut words = line.split_whitespace();
    let Some(keyword) = words.next() else { return Ok(()) };
    let values: Vec<&str> = words.collect();
    match keyword {
        "v" => {
            check_position(&values)?;
            counts.positions += 1;
        }
        "vt" => {
            check_floats(keyword, &values, &[2, 3], "2 or 3")?;
            counts.uvs += 1;
        }
        "vn" => {
            check_floats(keyword, &values, &[3], "3")?;
            counts.normals += 1;
        }
        "f" => scan.triangles += check_face(number, &values, counts)?,
        "mtllib" => scan.mtllibs.push((number, tobj_rest_of_line(line, keyword)?)),
        "usemtl" => scan.usemtls.push((number, tobj_rest_of_line(line, keyword)?)),
        _ => {}
    }
    Ok(())
}

/// The text after the first space, trimmed: how tobj reads `mtllib` and `usemtl` names.
fn tobj_rest_of_line(line: &str, keyword: &str) -> Result<String, LineProblem> {
    let name = line.split_once(' ').map(|(_, rest)| rest.trim()).unwrap_or_default();
    if name.is_empty() {
        return Err(LineProblem::MissingName { keyword: keyword.to_string() });
    }
    Ok(name.to_string())
}

/// `v x y z`, `v x y z w` (w ≠ 0; tobj divides by it) or `v x y z r g b` (colors ignored).
fn check_position(values: &[&str]) -> Result<(), LineProblem> {
    let numbers = check_floats("v", values, &[3, 4, 6], "3, 4 (with w) or 6 (with a color)")?;
    if let [x, y, z, w] = numbers[..] {
        if w == 0.0 {
            return Err(LineProblem::ZeroW);
        }
        for (value, text) in [(x / w, values[0]), (y / w, values[1]), (z / w, values[2])] {
            if !value.is_finite() {
                return Err(LineProblem::NotFinite { keyword: "v".into(), text: format!("{text} / {}", values[3]) });
            }
        }
    }
    Ok(())
}

/// Parses every value as a finite `f32`, with one of the allowed counts.
pub(crate) fn check_floats(
    keyword: &str,
    values: &[&str],
    counts: &[usize],
    expected: &'static str,
) -> Result<Vec<f32>, LineProblem> {
    if values.last().is_some_and(|text| text.ends_with('\\')) {
        return Err(LineProblem::LineContinuation);
    }
    if !counts.contains(&values.len()) {
        return Err(LineProblem::WrongCount { keyword: keyword.to_string(), expected, found: values.len() });
    }
    values.iter().map(|text| finite_float(keyword, text)).collect()
}

/// One finite `f32`, parsed exactly as tobj parses it (`f32::from_str`).
pub(crate) fn finite_float(keyword: &str, text: &str) -> Result<f32, LineProblem> {
    let value: f32 = text
        .parse()
        .map_err(|_| LineProblem::NotANumber { keyword: keyword.to_string(), text: text.to_string() })?;
    if !value.is_finite() {
        return Err(LineProblem::NotFinite { keyword: keyword.to_string(), text: text.to_string() });
    }
    Ok(value)
}

/// Checks an `f` line and returns how many triangles it fans into.
fn check_face(number: usize, values: &[&str], counts: &mut ObjCounts) -> Result<usize, LineProblem> {
    if values.last().is_some_and(|text| text.ends_with('\\')) {
        return Err(LineProblem::LineContinuation);
    }
    if values.len() < 3 {
        return Err(LineProblem::TooFewFaceVertices { found: values.len() });
    }
    for text in values {
        check_face_vertex(number, text, counts)?;
    }
    Ok(values.len() - 2)
}

/// Checks one `v`, `v/vt`, `v//vn` or `v/vt/vn` against the elements defined so far.
fn check_face_vertex(number: usize, text: &str, counts: &mut ObjCounts) -> Result<(), LineProblem> {
    let bad = || LineProblem::BadFaceVertex { text: text.to_string() };
    let parts: Vec<&str> = text.split('/').collect();
    if parts.len() > 3 || parts[0].is_empty() {
        return Err(bad());
    }
    let slot = |i: usize| parts.get(i).copied().filter(|part| !part.is_empty());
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
    let index: i64 = text.parse().map_err(|_| bad())?;
    let defined_i64 = i64::try_from(defined).unwrap_or(i64::MAX);
    match index {
        0 => Err(LineProblem::ZeroIndex { element }),
        i if (1..=defined_i64).contains(&i) || (-defined_i64..=-1).contains(&i) => Ok(()),
        _ => Err(LineProblem::IndexOutOfRange { element, index, defined }),
    }
}

/// The text tobj should parse: without a byte-order mark, with `l` (polyline) lines
/// blanked (tobj would otherwise fan a 3-point polyline into a triangle), and `v`
/// colors dropped (gimbal does not use them, and a file where only some vertices have
/// one makes tobj fail). Line numbers are preserved.
pub(crate) fn text_for_tobj(text: &str) -> Cow<'_, str> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let needs_rewrite = |line: &str| {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("l") => true,
            Some("v") => words.count() == 6,
            _ => false,
        }
    };
    if !numbered_lines(text).any(|(_, line)| needs_rewrite(line)) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    for (_, line) in numbered_lines(text) {
        if needs_rewrite(line) {
            let words: Vec<&str> = line.split_whitespace().collect();
            if words[0] == "v" {
                out.push_str(&words[..4].join(" "));
            }
        } else {
            out.push_str(line);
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
    let trimmed = line.trim();
    let mut words = trimmed.split_whitespace();
    let Some(keyword) = words.next() else { return Ok(()) };
    let values: Vec<&str> = words.collect();
    let named = |keyword: &str| {
        if values.is_empty() { Err(LineProblem::MissingName { keyword: keyword.to_string() }) } else { Ok(()) }
    };
    match keyword {
        "newmtl" | "map_Ka" | "map_Kd" | "map_Ks" | "map_Bump" | "map_bump" | "map_Ns" | "map_ns" | "map_NS"
        | "bump" | "map_d" => named(keyword)?,
        "Ka" | "Kd" | "Ks" | "Ke" => {
            for value in check_floats(keyword, &values, &[3], "3")? {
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
            let text = values.first().copied().unwrap_or_default();
            if text.parse::<u8>().is_err() {
                return Err(LineProblem::NotANumber { keyword: keyword.into(), text: text.into() });
            }
        }
        _ => {}
    }
    Ok(())
}

fn single_float(keyword: &str, values: &[&str]) -> Result<f32, LineProblem> {
    Ok(check_floats(keyword, values, &[1], "1")?[0])
}

fn at_least_zero(keyword: &str, value: f32) -> Result<(), LineProblem> {
    if value < 0.0 {
        return Err(LineProblem::OutOfRange { keyword: keyword.into(), value, allowed: "at least 0" });
    }
    Ok(())
}
