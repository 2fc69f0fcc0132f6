//! The figure gallery in a real browser: `gimbal figure all -o DIR` writes
//! DIR/index.html, headless Chromium opens it, and every image on the page
//! must have decoded (`naturalWidth > 0`).
//!
//! A copy of the page with a small script beside it records each image's
//! `naturalWidth` into the DOM once the page has loaded; `chromium --dump-dom`
//! prints that DOM. Chromium is Debian's `chromium` package, installed by
//! `.ci/deps/chromium.sh`. Without it the test is skipped with a message on a
//! developer's machine, and fails under CI (`CI=true`).

use std::path::Path;
use std::process::Command;

/// The script appended to the copy of the page: one `<li>` per image, in page order.
const PROBE: &str = r#"<script>
window.addEventListener("load", () => {
  const list = document.createElement("ol");
  list.id = "gimbal-probe";
  for (const img of document.images) {
    const item = document.createElement("li");
    item.textContent = img.getAttribute("src") + " " + img.naturalWidth + "x" + img.naturalHeight + (img.complete ? " complete" : " pending");
    list.appendChild(item);
  }
  document.body.appendChild(list);
});
</script>
"#;

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser"]
        .into_iter()
        .find(|name| Command::new(name).arg("--version").output().is_ok_and(|output| output.status.success()))
}

/// `(src, naturalWidth, complete)` of every image, read from the probe's list in the dumped DOM.
fn probe_results(dom: &str) -> Vec<(String, u32, bool)> {
    let Some(start) = dom.find("id=\"gimbal-probe\"") else { return Vec::new() };
    dom[start..]
        .split("<li>")
        .skip(1)
        .filter_map(|item| {
            let text = item.split("</li>").next()?;
            let mut words = text.split(' ');
            let src = words.next()?.to_string();
            let width = words.next()?.split('x').next()?.parse().ok()?;
            Some((src, width, words.next() == Some("complete")))
        })
        .collect()
}

#[test]
fn every_gallery_image_decodes_in_headless_chromium() {
    let Some(browser) = chromium() else {
        if std::env::var("CI").is_ok_and(|value| value == "true") {
            panic!("chromium is missing under CI: .ci/deps/chromium.sh should have installed it");
        }
        eprintln!("skipped: no chromium on this machine (install it with `bash .ci/deps/chromium.sh`)");
        return;
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    let gallery = dir.path().join("gallery");
    let output = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["figure", "all", "-o", gallery.to_str().unwrap(), "--size", "160x90"])
        .current_dir(root)
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));

    let page = std::fs::read_to_string(gallery.join("index.html")).unwrap();
    let expected = page.matches("<img ").count();
    assert!(expected >= 19, "the gallery has only {expected} images");
    let probed = page.replace("</body>", &format!("{PROBE}</body>"));
    let probe_page = gallery.join("probe.html");
    std::fs::write(&probe_page, probed).unwrap();

    let profile = dir.path().join("profile");
    let output = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--allow-file-access-from-files",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(["--virtual-time-budget=10000", "--dump-dom"])
        .arg(format!("file://{}", probe_page.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&output.stdout);
    let results = probe_results(&dom);
    assert_eq!(
        results.len(),
        expected,
        "the probe saw {} of {expected} images; chromium said: {}",
        results.len(),
        String::from_utf8_lossy(&output.stderr)
    );
    for (src, width, complete) in &results {
        assert!(*width > 0 && *complete, "{src} did not decode in chromium (naturalWidth {width})");
        assert!(gallery.join(src).is_file(), "{src} is not in the gallery folder");
    }
}
