//! The gallery page: plain HTML, no scripts, every text escaped.

use super::gallery::GalleryEntry;

/// Escapes text for HTML element content and attribute values.
pub fn escape_html(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => escaped.push_str("&amp;"),
            '<' => escaped.push_str("&lt;"),
            '>' => escaped.push_str("&gt;"),
            '"' => escaped.push_str("&quot;"),
            '\'' => escaped.push_str("&#39;"),
            _ => escaped.push(c),
        }
    }
    escaped
}

/// Relative links are percent-encoded where a name could hold a space or a `#`.
fn escape_href(path: &str) -> String {
    escape_html(&path.replace('%', "%25").replace(' ', "%20").replace('#', "%23").replace('?', "%3F"))
}

const HEAD: &str = r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>gimbal figures</title>
<style>
body { font-family: sans-serif; margin: 2em; background: #fafafa; color: #222; }
.figure { margin: 0 0 2.5em; }
.figure img { max-width: 100%; border: 1px solid #ccc; background: #fff; }
.figure h2 { margin: 0.2em 0; font-size: 1.2em; }
.figure code { display: block; background: #eee; padding: 0.4em; margin: 0.3em 0; }
</style>
</head>
<body>
<h1>gimbal figures</h1>
<p>One figure for each figure of the lecture. Every image was made by the command under it; the scene file is the preset to copy and edit.</p>
"#;

/// One figure's section.
fn entry_html(entry: &GalleryEntry) -> String {
    let name = escape_html(&entry.name);
    format!(
        "<section class=\"figure\" id=\"{name}\">\n<h2>{name}</h2>\n<p class=\"description\">{}</p>\n\
         <img src=\"{}\" alt=\"{}\">\n<code>{}</code>\n<p><a href=\"{}\">scene file</a></p>\n</section>\n",
        escape_html(&entry.description),
        escape_href(&entry.image),
        escape_html(&entry.description),
        escape_html(&entry.command),
        escape_href(&entry.scene),
    )
}

/// The whole page for `entries`, in their order.
///
/// ```
/// use gimbal::figure::{GalleryEntry, gallery_html};
/// let entry = GalleryEntry {
///     name: "shear".into(),
///     description: "a cube <sheared>".into(),
///     image: "shear.png".into(),
///     scene: "scenes/shear.toml".into(),
///     command: "gimbal figure shear -o shear.png".into(),
/// };
/// let page = gallery_html(&[entry]);
/// assert!(page.contains(r#"<img src="shear.png""#));
/// assert!(page.contains("a cube &lt;sheared&gt;"));
/// ```
pub fn gallery_html(entries: &[GalleryEntry]) -> String {
    let mut page = String::from(HEAD);
    for entry in entries {
        page.push_str(&entry_html(entry));
    }
    page.push_str("</body>\n</html>\n");
    page
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_in_text_is_escaped() {
        assert_eq!(escape_html(r#"<a href="x">&'"#), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
        assert_eq!(escape_href("my fig#1.png"), "my%20fig%231.png");
    }
}
