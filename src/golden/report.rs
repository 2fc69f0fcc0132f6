//! The HTML report a person opens in a browser after a failing comparison.
//!
//! Layout of the report folder:
//!
//! ```text
//! index.html           every case; failing ones with expected, actual, diff
//!                      (for FLIP its magma error map) side by side, a slider
//!                      and a toggle between expected and actual, a zoom to
//!                      whole pixels, the metric's figures and the command
//!                      that blesses that one case; a "failed only" filter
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

use super::diff::DiffStats;
use super::image_io::{WritePngError, write_png};
use super::metric::MetricName;
use super::tolerance::Tolerance;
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
    figures: Option<CaseFigures>,
}

/// The metric's own figures for one compared case, shown as a table.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseFigures {
    /// Which metric compared the case (names the diff image: FLIP's is its error map).
    pub metric: MetricName,
    /// `(label, value)` rows, in order.
    pub rows: Vec<(String, String)>,
}

impl CaseFigures {
    /// The figures of `stats` under `tolerance`: the count and ratio, the raw
    /// channel statistics, and FLIP's pooled errors when FLIP compared.
    ///
    /// ```
    /// use gimbal::golden::{compare, CaseFigures, Tolerance};
    /// let a = image::RgbaImage::new(2, 2);
    /// let figures = CaseFigures::of(&compare(&a, &a, &Tolerance::exact()).unwrap(), &Tolerance::exact());
    /// assert_eq!(figures.rows[0], ("metric".to_string(), "exact".to_string()));
    /// ```
    pub fn of(stats: &DiffStats, tolerance: &Tolerance) -> Self {
        let mut rows = vec![
            ("metric".to_string(), tolerance.metric.to_string()),
            (
                "differing pixels".to_string(),
                format!("{} ({:.4} %)", stats.differing_pixels, stats.ratio * 100.0),
            ),
        ];
        if tolerance.ignore_anti_aliasing {
            rows.push(("anti-aliased pixels ignored".into(), stats.anti_aliased_pixels.to_string()));
        }
        if let Some(flip) = &stats.flip {
            for (label, value) in [
                ("FLIP mean", flip.mean),
                ("FLIP weighted median", flip.weighted_median),
                ("FLIP weighted 1st quartile", flip.first_quartile),
                ("FLIP weighted 3rd quartile", flip.third_quartile),
                ("FLIP max", flip.max),
            ] {
                rows.push((label.to_string(), format!("{value:.6}")));
            }
        }
        rows.push(("max channel delta".into(), stats.max_delta.to_string()));
        rows.push(("PSNR".into(), stats.psnr.map_or("inf".into(), |p| format!("{p:.2} dB"))));
        rows.push(("passes when".into(), tolerance.to_string()));
        Self { metric: tolerance.metric.name(), rows }
    }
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
    bless_command: Option<String>,
}

impl Report {
    /// A report in `dir` (created when something is written).
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self { dir: dir.into(), entries: Vec::new(), bless_command: None }
    }

    /// Shows, for every case that did not pass, the shell command that
    /// blesses it: `template` with `{name}` replaced by the case name
    /// (shell-quoted when it needs it).
    ///
    /// ```
    /// let report = gimbal::golden::Report::new("out")
    ///     .with_bless_command("gimbal golden bless --from out/actual --to golden {name}");
    /// assert_eq!(report.bless_command_for("a b").unwrap(), "gimbal golden bless --from out/actual --to golden 'a b'");
    /// ```
    pub fn with_bless_command(mut self, template: impl Into<String>) -> Self {
        self.bless_command = Some(template.into());
        self
    }

    /// The bless command for case `name`, if a template was given.
    pub fn bless_command_for(&self, name: &str) -> Option<String> {
        self.bless_command.as_ref().map(|template| template.replace("{name}", &shell_quote(name)))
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
        self.add_with_figures(case, None)
    }

    /// [`Report::add`] with the metric's figures for the case's table.
    pub fn add_with_figures(
        &mut self,
        case: &ReportCase<'_>,
        figures: Option<CaseFigures>,
    ) -> Result<(), ReportError> {
        let mut entry = Entry {
            figures,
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
        html.push_str(
            "<p><label><input type=\"checkbox\" id=\"failed-only\"> failed only</label> \
             <small>zoom, slider and toggle are per case; the bless command copies the actual image over the golden</small></p>\n",
        );
        for entry in self.entries.iter().filter(|e| e.status != CaseStatus::Passed) {
            render_entry(&mut html, entry, self.bless_command_for(&entry.name).as_deref());
        }
        let passed: Vec<&Entry> = self.entries.iter().filter(|e| e.status == CaseStatus::Passed).collect();
        if !passed.is_empty() {
            let _ = writeln!(
                html,
                "<section class=\"passed-list\"><h2>Passed ({})</h2>\n<ul class=\"passed\">",
                passed.len()
            );
            for entry in passed {
                let _ = writeln!(
                    html,
                    "<li>{} <small>{}</small></li>",
                    escape(&entry.name),
                    escape(&entry.detail)
                );
            }
            html.push_str("</ul></section>\n");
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

/// One case that did not pass: heading, detail, figures, the images, the
/// slider and toggle, the zoom, and the bless command.
fn render_entry(html: &mut String, entry: &Entry, bless: Option<&str>) {
    let status = entry.status.label();
    let _ = writeln!(
        html,
        "<section class=\"case {}\" data-name=\"{}\">",
        status.to_ascii_lowercase(),
        escape(&entry.name)
    );
    let _ = writeln!(html, "<h2>{} <span class=\"status\">{status}</span></h2>", escape(&entry.name));
    let _ = writeln!(html, "<p>{}</p>", escape(&entry.detail));
    if let Some(figures) = &entry.figures {
        html.push_str("<table class=\"figures\">");
        for (label, value) in &figures.rows {
            let _ = write!(html, "<tr><th>{}</th><td>{}</td></tr>", escape(label), escape(value));
        }
        html.push_str("</table>\n");
    }
    if let Some(command) = bless {
        let _ = writeln!(html, "<p>bless this case: <code class=\"bless\">{}</code></p>", escape(command));
    }
    html.push_str(
        "<p><label>zoom <select class=\"zoom\" aria-label=\"zoom\">\
         <option value=\"0\">fit</option><option>1</option><option>2</option><option>4</option>\
         <option>8</option><option>16</option></select></label></p>\n<div class=\"row\">",
    );
    let diff_caption = match entry.figures.as_ref().map(|f| f.metric) {
        Some(MetricName::Flip) => "FLIP error map (magma: black none, yellow most)",
        _ => "diff",
    };
    for (caption, image) in
        [("expected", &entry.expected), ("actual", &entry.actual), (diff_caption, &entry.diff)]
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
        let _ = writeln!(
            html,
            "<figure class=\"toggle\" data-expected=\"{}\" data-actual=\"{}\"><figcaption>\
             <button type=\"button\">toggle</button> showing <b class=\"which\">expected</b></figcaption>{}</figure>",
            expected.href,
            actual.href,
            img_tag(expected, "shown"),
        );
    }
    html.push_str("</div>\n</section>\n");
}

/// Quotes `text` for a POSIX shell when it holds anything but safe characters.
fn shell_quote(text: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./*,=:@%+".contains(c);
    if !text.is_empty() && text.chars().all(safe) {
        text.to_string()
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}

/// An `<img>` scaled up by a whole factor so small goldens are visible, pixels kept sharp.
fn img_tag(image: &Linked, class: &str) -> String {
    let longest = image.width.max(image.height).max(1);
    let zoom = (320 / longest).clamp(1, 8);
    let class = if class.is_empty() { String::new() } else { format!(" class=\"{class}\"") };
    format!(
        "<img{class} src=\"{}\" width=\"{}\" height=\"{}\" data-fit=\"{zoom}\" alt=\"\">",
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
.stack .top{position:absolute;left:0;top:0}.flip input{width:100%}\
.figures{border-collapse:collapse;font-size:.85em;margin:.5em 0}.figures th{text-align:left;font-weight:normal;\
color:#555;padding-right:1em}code.bless{background:#eee;padding:.1em .4em;user-select:all}\
.hidden{display:none}";

/// The controls: the slider uncovers the actual image over the expected one
/// from the left; the toggle swaps one image between expected and actual; the
/// zoom sets every image of a case to a whole number of screen pixels per
/// image pixel (`fit` is the page's own choice); "failed only" hides every
/// case that is not FAILED, and the passed list.
const SCRIPT: &str = "for(const f of document.querySelectorAll('.flip')){\
const r=f.querySelector('input'),t=f.querySelector('.top');\
const u=()=>{t.style.clipPath='inset(0 0 0 '+r.value+'%)';};\
r.addEventListener('input',u);u();}\
for(const f of document.querySelectorAll('.toggle')){\
const b=f.querySelector('button'),i=f.querySelector('img'),w=f.querySelector('.which');\
b.addEventListener('click',()=>{const a=w.textContent==='expected';\
i.setAttribute('src',a?f.dataset.actual:f.dataset.expected);w.textContent=a?'actual':'expected';});}\
for(const c of document.querySelectorAll('.case')){const z=c.querySelector('.zoom');if(!z)continue;\
z.addEventListener('change',()=>{for(const i of c.querySelectorAll('img')){\
const k=Number(z.value)||Number(i.dataset.fit);i.width=i.naturalWidth*k;i.height=i.naturalHeight*k;}});}\
const o=document.getElementById('failed-only');\
if(o)o.addEventListener('change',()=>{for(const e of document.querySelectorAll('.case:not(.failed),.passed-list'))\
e.classList.toggle('hidden',o.checked);});";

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
