//! The HTML report of `gimbal golden check`, opened in a real browser
//! (headless Chromium, Debian's `chromium` package, installed by
//! `.ci/deps/metrics.sh`): every image decodes, and the slider, the toggle,
//! the zoom and the "failed only" filter change what they should. The bless
//! command the report shows for a case is run and blesses exactly that case.
//!
//! Without Chromium the test skips with a message; under CI (`CI=true`) it fails.

use std::path::{Path, PathBuf};
use std::process::Command;

use gimbal::golden::{encode_png, load_png};
use image::{Rgba, RgbaImage};

fn chromium() -> Option<PathBuf> {
    let found = ["chromium", "chromium-browser"]
        .into_iter()
        .find(|name| Command::new(name).arg("--version").output().is_ok_and(|o| o.status.success()));
    match found {
        Some(name) => Some(PathBuf::from(name)),
        None if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("CI=true but chromium is missing; run .ci/deps/metrics.sh")
        }
        None => {
            say_skipped(
                "SKIPPED metrics_report: no `chromium` on PATH (Debian: apt-get install chromium, or .ci/deps/metrics.sh)",
            );
            None
        }
    }
}

fn save(path: &Path, image: &RgbaImage) {
    std::fs::write(path, encode_png(image).unwrap()).unwrap();
}

/// A disc on a gradient; `dx` moves the disc.
fn picture(dx: u32) -> RgbaImage {
    RgbaImage::from_fn(48, 32, |x, y| {
        let (cx, cy) = (x as i32 - 20 - dx as i32, y as i32 - 16);
        if cx * cx + cy * cy < 80 {
            Rgba([230, 60, 40, 255])
        } else {
            Rgba([(x * 5) as u8, (y * 7) as u8, 140, 255])
        }
    })
}

/// Runs in the page after it loads, drives the controls and writes what it
/// saw as JSON into `<pre id="check-results">`.
const CHECK_SCRIPT: &str = r#"<script>
window.addEventListener('load', () => {
  // After `load` every image has been fetched and decoded, or has failed.
  const r = { broken: [] };
  const images = [...document.images];
  r.images = images.length;
  r.decoded = 0;
  for (const i of images) {
    if (i.complete && i.naturalWidth > 0) r.decoded++; else r.broken.push(i.getAttribute('src'));
  }
  const c = document.querySelector('.case.failed[data-name="moved"]');
  const range = c.querySelector('.flip input'), top = c.querySelector('.flip .top');
  r.clipBefore = top.style.clipPath;
  range.value = 20; range.dispatchEvent(new Event('input'));
  r.clipAfter = top.style.clipPath;
  const toggle = c.querySelector('.toggle'), shown = toggle.querySelector('img');
  r.toggle = [shown.getAttribute('src')];
  toggle.querySelector('button').click();
  r.toggle.push(shown.getAttribute('src'), toggle.querySelector('.which').textContent);
  toggle.querySelector('button').click();
  r.toggle.push(shown.getAttribute('src'));
  const zoom = c.querySelector('.zoom'), first = c.querySelector('figure img');
  r.fitWidth = first.width;
  zoom.value = '4'; zoom.dispatchEvent(new Event('change'));
  r.zoomWidth = first.width; r.naturalWidth = first.naturalWidth;
  const only = document.getElementById('failed-only');
  const display = (s) => [...document.querySelectorAll(s)].map(e => getComputedStyle(e).display);
  r.before = { passed: display('.passed-list'), other: display('.case:not(.failed)') };
  only.checked = true; only.dispatchEvent(new Event('change'));
  r.after = { passed: display('.passed-list'), other: display('.case:not(.failed)'), failed: display('.case.failed') };
  r.figures = c.querySelector('.figures').textContent;
  r.bless = c.querySelector('code.bless').textContent;
  r.captions = [...c.querySelectorAll('figcaption')].map(f => f.textContent);
  const pre = document.createElement('pre');
  pre.id = 'check-results';
  pre.textContent = JSON.stringify(r);
  document.body.appendChild(pre);
});
</script>"#;

#[test]
fn report_images_decode_and_controls_work_in_chromium() {
    let Some(browser) = chromium() else { return };
    let dir = tempfile::tempdir().unwrap();
    let (out, golden, report) =
        (dir.path().join("out"), dir.path().join("golden"), dir.path().join("report"));
    std::fs::create_dir_all(&out).unwrap();
    std::fs::create_dir_all(&golden).unwrap();
    save(&golden.join("moved.png"), &picture(0));
    save(&out.join("moved.png"), &picture(3));
    save(&golden.join("noisy.png"), &picture(0));
    let mut noisy = picture(0);
    noisy.pixels_mut().step_by(7).for_each(|p| p.0[1] = p.0[1].wrapping_add(90));
    save(&out.join("noisy.png"), &noisy);
    save(&golden.join("same.png"), &picture(1));
    save(&out.join("same.png"), &picture(1));
    save(&out.join("extra.png"), &picture(2)); // no golden: an "extra" case, not failed

    let check = Command::new(env!("CARGO_BIN_EXE_gimbal"))
        .args(["golden", "check"])
        .args([&out, &golden])
        .args(["--metric", "flip", "--threshold", "0.01", "--report"])
        .arg(&report)
        .env_remove("CI")
        .output()
        .unwrap();
    assert_eq!(check.status.code(), Some(1), "{}", String::from_utf8_lossy(&check.stderr));
    assert!(report.join("diff/moved.png").is_file(), "the FLIP map of a failed case is written");

    let index = std::fs::read_to_string(report.join("index.html")).unwrap();
    let page = report.join("check.html");
    std::fs::write(&page, index.replace("</body>", &format!("{CHECK_SCRIPT}\n</body>"))).unwrap();
    let dumped = Command::new(&browser)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=10000", "--dump-dom"])
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&dumped.stdout);
    let start = dom.find("<pre id=\"check-results\">").unwrap_or_else(|| {
        panic!("the check script did not finish; chromium said:\n{}", String::from_utf8_lossy(&dumped.stderr))
    });
    let json = &dom[start + "<pre id=\"check-results\">".len()..];
    let json = json[..json.find("</pre>").unwrap()].replace("&quot;", "\"").replace("&amp;", "&");
    let r: serde_json::Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));
    eprintln!("chromium saw: {r}");

    // Two failed cases × (expected, actual, FLIP map, slider pair, toggle) + the extra's image.
    assert_eq!(r["broken"], serde_json::json!([]), "images that did not decode");
    assert_eq!(r["images"], 2 * 6 + 1);
    assert_eq!(r["decoded"], r["images"]);
    assert_eq!(r["clipBefore"], "inset(0px 0px 0px 50%)");
    assert_eq!(r["clipAfter"], "inset(0px 0px 0px 20%)");
    assert_eq!(
        r["toggle"],
        serde_json::json!(["expected/moved.png", "actual/moved.png", "actual", "expected/moved.png"])
    );
    assert_eq!(r["naturalWidth"], 48);
    assert_eq!(r["zoomWidth"], 4 * 48);
    assert_ne!(r["fitWidth"], r["zoomWidth"]);
    assert_eq!(r["before"]["passed"], serde_json::json!(["block"]));
    assert_eq!(r["before"]["other"], serde_json::json!(["block"]));
    assert_eq!(r["after"]["passed"], serde_json::json!(["none"]));
    assert_eq!(r["after"]["other"], serde_json::json!(["none"]));
    assert_eq!(r["after"]["failed"], serde_json::json!(["block", "block"]));
    let figures = r["figures"].as_str().unwrap();
    assert!(figures.contains("FLIP mean") && figures.contains("FLIP weighted median"), "{figures}");
    let captions = r["captions"].to_string();
    assert!(captions.contains("FLIP error map"), "{captions}");

    // The shown command blesses that one case and nothing else.
    let bless = r["bless"].as_str().unwrap();
    assert!(bless.starts_with("gimbal golden bless --from ") && bless.ends_with(" moved"), "{bless}");
    let words: Vec<&str> = bless.split_whitespace().collect();
    let blessed =
        Command::new(env!("CARGO_BIN_EXE_gimbal")).args(&words[1..]).env_remove("CI").output().unwrap();
    assert!(blessed.status.success(), "{}", String::from_utf8_lossy(&blessed.stderr));
    assert_eq!(load_png(&golden.join("moved.png")).unwrap(), picture(3));
    assert_eq!(load_png(&golden.join("noisy.png")).unwrap(), picture(0));
}

/// Prints straight to the process's stderr: the test harness captures
/// `eprintln!`, and a skip must be seen even when the test "passes".
fn say_skipped(message: &str) {
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr(), "{message}");
}
