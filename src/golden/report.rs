//! The HTML report a person opens in a browser after a failing comparison.
//!
//! Layout of the report folder:
//!
//! ```text
//! index.html           every case; failing ones with expected, actual, diff
//!                      side by side and a slider between expected and actual
//! expected/NAME.png    the images as compared (straight RGBA8, re-encoded)
//! actual/NAME.png      ← `gimbal golden bless --from REPORT/actual …` accepts these
//! diff/NAME.png
//! ```
//!
//! Images are written only for cases that did not pass. The page is plain
//! HTML with a few lines of inline CSS and JavaScript and no external
//! resources, so it works from a CI artifact or an offline machine. Links are
//! relative and percent-encoded, so the folder can be moved as a whole.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use image::RgbaImage;

use super::image_io::{WritePngError, write_png};
use crate::atomic_write::{WriteError, write_atomically};

/// How a case ended, as the report shows it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum CaseStatus {
    /// Within tolerance.
    Passed,
    /// Compared and outside the tolerance (or of another size).
    Failed,
    /// One side is missing: no golden yet, or no actual image for a golden.
    Missing,
    /// An actual image without a golden (`gimbal golden check` only).
    Extra,
    /// A golden was written in this run.
    Blessed,
    /// Something could not be read or rendered.
    Trouble,
}

impl CaseStatus {
    /// The word the report and the console print.
    pub fn label(self) -> &'static str {
        match self {
            Self::Passed => "passed",
            Self::Failed => "FAILED",
            Self::Missing => "MISSING",
            Self::Extra => "extra",
            Self::Blessed => "BLESSED",
            Self::Trouble => "TROUBLE",
        }
    }
}

/// One case to put in the report.
#[derive(Debug, Clone)]
pub struct ReportCase<'a> {
    /// The case name; `/` makes sub-folders. No segment may be empty, `.` or `..`.
    pub name: &'a str,
    /// How it ended.
    pub status: CaseStatus,
    /// One line for a person: counts, sizes, or what went wrong.
    pub detail: String,
    /// The expected image, if there is one.
    pub expected: Option<&'a RgbaImage>,
    /// The actual image, if there is one.
    pub actual: Option<&'a RgbaImage>,
    /// The diff image, if one could be drawn.
    pub diff: Option<&'a RgbaImage>,
}

/// The report could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The case name would not make a safe relative path.
    #[error("cannot put case `{0}` in the report: a path segment is empty, `.` or `..`")]
    BadName(String),
    /// An image could not be written.
    #[error(transparent)]
    Image(#[from] WritePngError),
    /// `index.html` could not be written.
    #[error(transparent)]
    Index(#[from] WriteError),
}

/// A written image, as `index.html` links it.
#[derive(Debug, Clone)]
struct Linked {
    href: String,
    width: u32,
    height: u32,
}

#[derive(Debug, Clone)]
struct Entry {
    name: String,
    status: CaseStatus,
    detail: String,
    expected: Option<Linked>,
    actual: Option<Linked>,
    diff: Option<Linked>,
}

/// A report being built in a folder: add cases, then [`Report::write_index`].
///
/// ```
/// use gimbal::golden::{CaseStatus, Report, ReportCase};
/// let dir = tempfile::tempdir().unwrap();
/// let image = image::RgbaImage::new(2, 2);
/// let mut report = Report::new(dir.path());
/// report.add(&ReportCase {
///     name: "shear",
///     status: CaseStatus::Failed,
///     detail: "4 differing pixels".into(),
///     expected: Some(&image),
///     actual: Some(&image),
///     diff: None,
/// }).unwrap();
/// let index = report.write_index("demo").unwrap();
/// assert!(dir.path().join("actual/shear.png").exists());
/// assert!(std::fs::read_to_string(index).unwrap().contains("src=\"actual/shear.png\""));
/// ```
#[derive(Debug, Clone)]
pub struct Report {
    dir: PathBuf,
    entries: Vec<Entry>,
}

impl Report {
    /// A report in `dir` (created when something is written).
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self { dir: dir.into(), entries: Vec::new() }
    }

    /// The report folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Where `index.html` is (or will be) written.
    pub fn index_path(&self) -> PathBuf {
        self.dir.join("index.html")
    }

    /// Whether any case so far did not pass (extra files do not count as failures).
    pub fn has_failures(&self) -> bool {
        self.entries.iter().any(|e| !matches!(e.status, CaseStatus::Passed | CaseStatus::Extra))
    }

    /// Adds a case; for a case that did not pass, writes its images now.
    pub fn add(&mut self, case: &ReportCase<'_>) -> Result<(), ReportError> {
        let mut entry = Entry {
            name: case.name.to_string(),
            status: case.status,
            detail: case.detail.clone(),
            expected: None,
            actual: None,
            diff: None,
        };
        if case.status != CaseStatus::Passed {
            check_name(case.name)?;
            entry.expected = self.write_image("expected", case.name, case.expected)?;
            entry.actual = self.write_image("actual", case.name, case.actual)?;
            entry.diff = self.write_image("diff", case.name, case.diff)?;
        }
        self.entries.push(entry);
        Ok(())
    }

    fn write_image(
        &self,
        folder: &str,
        name: &str,
        image: Option<&RgbaImage>,
    ) -> Result<Option<Linked>, ReportError> {
        let Some(image) = image else { return Ok(None) };
        let relative = format!("{folder}/{name}.png");
        write_png(&self.dir.join(&relative), image)?;
        Ok(Some(Linked {
            href: percent_encode_path(&relative),
            width: image.width(),
            height: image.height(),
        }))
    }

    /// Writes `index.html` (atomically) and returns its path.
    pub fn write_index(&self, title: &str) -> Result<PathBuf, ReportError> {
        let path = self.index_path();
        std::fs::create_dir_all(&self.dir).map_err(|source| WriteError { path: self.dir.clone(), source })?;
        write_atomically(&path, self.render_html(title).as_bytes())?;
        Ok(path)
    }

    /// The page: a summary, the cases that need a look (in the order added), then the passing names.
    fn render_html(&self, title: &str) -> String {
        let mut html = String::new();
        let title = escape(title);
        let _ = write!(html, "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        let _ = write!(
            html,
            "<title>{title}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{title}</h1>\n"
        );
        let _ = writeln!(html, "<p class=\"summary\">{}</p>", escape(&self.summary_line()));
        for entry in self.entries.iter().filter(|e| e.status != CaseStatus::Passed) {
            render_entry(&mut html, entry);
        }
        let passed: Vec<&Entry> = self.entries.iter().filter(|e| e.status == CaseStatus::Passed).collect();
        if !passed.is_empty() {
            let _ = writeln!(html, "<h2>Passed ({})</h2>\n<ul class=\"passed\">", passed.len());
            for entry in passed {
                let _ = writeln!(
                    html,
                    "<li>{} <small>{}</small></li>",
                    escape(&entry.name),
                    escape(&entry.detail)
                );
            }
            html.push_str("</ul>\n");
        }
        let _ = write!(html, "<script>{SCRIPT}</script>\n</body>\n</html>\n");
        html
    }

    /// "12 cases: 10 passed, 1 FAILED, 1 MISSING".
    pub fn summary_line(&self) -> String {
        let mut counts: Vec<(CaseStatus, usize)> = Vec::new();
        for entry in &self.entries {
            match counts.iter_mut().find(|(s, _)| *s == entry.status) {
                Some((_, n)) => *n += 1,
                None => counts.push((entry.status, 1)),
            }
        }
        counts.sort();
        let parts: Vec<String> = counts.iter().map(|(s, n)| format!("{n} {}", s.label())).collect();
        format!(
            "{} cases: {}",
            self.entries.len(),
            if parts.is_empty() { "none".into() } else { parts.join(", ") }
        )
    }
}

/// One failing case: heading, detail, the three images and the slider.
fn render_entry(html: &mut String, entry: &Entry) {
    let status = entry.status.label();
    let _ = writeln!(html, "<section class=\"case {}\">", status.to_ascii_lowercase());
    let _ = writeln!(html, "<h2>{} <span class=\"status\">{status}</span></h2>", escape(&entry.name));
    let _ = writeln!(html, "<p>{}</p>\n<div class=\"row\">", escape(&entry.detail));
    for (caption, image) in [("expected", &entry.expected), ("actual", &entry.actual), ("diff", &entry.diff)]
    {
        if let Some(image) = image {
            let _ =
                writeln!(html, "<figure><figcaption>{caption}</figcaption>{}</figure>", img_tag(image, ""));
        }
    }
    let same_size = |e: &Linked, a: &Linked| (e.width, e.height) == (a.width, a.height);
    if let (Some(expected), Some(actual)) = (&entry.expected, &entry.actual)
        && same_size(expected, actual)
    {
        let _ = writeln!(
            html,
            "<figure class=\"flip\"><figcaption>slide: expected left of the line, actual right of it</figcaption>\
             <div class=\"stack\">{}{}</div>\
             <input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"expected or actual\"></figure>",
            img_tag(expected, ""),
            img_tag(actual, "top"),
        );
    }
    html.push_str("</div>\n</section>\n");
}

/// An `<img>` scaled up by a whole factor so small goldens are visible, pixels kept sharp.
fn img_tag(image: &Linked, class: &str) -> String {
    let longest = image.width.max(image.height).max(1);
    let zoom = (320 / longest).clamp(1, 8);
    let class = if class.is_empty() { String::new() } else { format!(" class=\"{class}\"") };
    format!(
        "<img{class} src=\"{}\" width=\"{}\" height=\"{}\" alt=\"\">",
        image.href,
        image.width * zoom,
        image.height * zoom
    )
}

/// Refuses names whose segments would leave the report folder.
fn check_name(name: &str) -> Result<(), ReportError> {
    let bad = name.is_empty()
        || name.contains('\\')
        || name.contains('\0')
        || name.split('/').any(|s| s.is_empty() || s == "." || s == "..");
    if bad { Err(ReportError::BadName(name.to_string())) } else { Ok(()) }
}

/// Percent-encodes everything but unreserved characters and `/` (RFC 3986).
fn percent_encode_path(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    for byte in path.bytes() {
        if byte.is_ascii_alphanumeric() || matches!(byte, b'-' | b'.' | b'_' | b'~' | b'/') {
            out.push(char::from(byte));
        } else {
            let _ = write!(out, "%{byte:02X}");
        }
    }
    out
}

/// Escapes text for HTML element content and attribute values.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;margin:1.5em;background:#fafafa;color:#222}\
.case{border-left:.4em solid #c33;padding:.2em 1em;margin:1.5em 0;background:#fff}\
.case.missing,.case.extra{border-color:#d90}.case.blessed{border-color:#36c}\
.status{font-size:.7em;color:#c33}.row{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}\
figure{margin:0}figcaption{font-size:.85em;color:#555}\
img{image-rendering:pixelated;background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px;\
border:1px solid #ccc;display:block}.stack{position:relative}\
.stack .top{position:absolute;left:0;top:0}.flip input{width:100%}";

/// The slider uncovers the actual image over the expected one from the left.
const SCRIPT: &str = "for(const f of document.querySelectorAll('.flip')){\
const r=f.querySelector('input'),t=f.querySelector('.top');\
const u=()=>{t.style.clipPath='inset(0 0 0 '+r.value+'%)';};\
r.addEventListener('input',u);u();}";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hrefs_are_percent_encoded() {
        assert_eq!(percent_encode_path("actual/a b#1.png"), "actual/a%20b%231.png");
        assert_eq!(percent_encode_path("diff/é.png"), "diff/%C3%A9.png");
    }

    #[test]
    fn text_is_escaped() {
        assert_eq!(escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
    }

    #[test]
    fn names_that_escape_the_folder_are_refused() {
        for bad in ["", "..", "a/../b", "/abs", "a//b", "a\\b"] {
            assert!(check_name(bad).is_err(), "{bad}");
        }
        assert!(check_name("euler/xyz").is_ok());
    }

    #[test]
    fn summary_counts_each_status() {
        let mut report = Report::new("unused");
        for (name, status) in [("a", CaseStatus::Passed), ("b", CaseStatus::Passed)] {
            let case =
                ReportCase { name, status, detail: String::new(), expected: None, actual: None, diff: None };
            report.add(&case).unwrap();
        }
        assert_eq!(report.summary_line(), "2 cases: 2 passed");
        assert!(!report.has_failures());
    }
}
