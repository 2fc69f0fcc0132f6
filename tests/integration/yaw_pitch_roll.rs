//! The yaw-pitch-roll the docs teach turns the airplane about +Y, gimbal's up.
//!
//! docs/scene-format.md documents yaw-pitch-roll as an `euler` op; this test
//! takes that op from the docs, puts 90° in the yaw slot and renders the
//! airplane from straight above. Yaw about +Y keeps the wings level (both stay
//! visible from above) and, by `Ry(90°)`, sends the starboard (+X, green) wing to
//! −Z and the port (−X, red) wing to +Z. A `zyx` reading would turn it about Z
//! and stand the wings on edge.

use gimbal::scene::Scene;

/// The op the docs give for yaw-pitch-roll, as written there (`euler ORDER YAW PITCH ROLL FRAME`).
fn documented_yaw_pitch_roll() -> String {
    let docs = include_str!("../../docs/scene-format.md");
    let line = docs.lines().find(|l| l.contains("is yaw-pitch-roll")).expect("the docs name yaw-pitch-roll");
    let before = &line[..line.find("is yaw-pitch-roll").unwrap_or(0)];
    let start = before.rfind("`euler ").expect("as an euler op") + 1;
    let end = start + line[start..].find('`').expect("closing backtick");
    line[start..end].to_string()
}

/// A 100×100 orthographic view from +Y: image right is +X, image down is +Z,
/// 50 pixels per unit, world (x, z) at pixel (50 + 50x, 50 + 50z).
fn top_view(transform: &str) -> tiny_skia::Pixmap {
    let source = format!(
        r##"
[output]
size = [100, 100]
background = "#ffffff"
ssaa = 1
[camera]
eye = [0.0, 5.0, 0.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
ortho = 2.0
[[object]]
name = "plane"
primitive = "airplane"
shading = "unlit"
transform = ["{transform}"]
"##
    );
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/yaw_test.toml");
    Scene::parse(&path, &source).unwrap_or_else(|e| panic!("{transform}: {e}")).render(0).unwrap().color
}

fn is_green(image: &tiny_skia::Pixmap, x: u32, y: u32) -> bool {
    let p = image.pixel(x, y).unwrap();
    u32::from(p.green()) > 2 * u32::from(p.red()) && u32::from(p.green()) > 2 * u32::from(p.blue())
}

fn is_red(image: &tiny_skia::Pixmap, x: u32, y: u32) -> bool {
    let p = image.pixel(x, y).unwrap();
    u32::from(p.red()) > 2 * u32::from(p.green()) && u32::from(p.red()) > 2 * u32::from(p.blue())
}

#[test]
fn the_documented_yaw_turns_the_airplane_about_plus_y() {
    let op = documented_yaw_pitch_roll();
    let words: Vec<&str> = op.split_whitespace().collect();
    assert_eq!(words.len(), 6, "`{op}`: euler ORDER YAW PITCH ROLL FRAME");
    assert_eq!((words[2], words[3], words[4]), ("YAW", "PITCH", "ROLL"), "`{op}`");
    let yawed = top_view(&format!("euler {} 90deg 0deg 0deg {}", words[1], words[5]));
    let level = top_view("translate 0 0 0");
    // Mid-wing at x = ±0.8, z = 0.04 (between the leading edge at z ≈ −0.06 and the trailing one at 0.14).
    assert!(is_green(&level, 90, 52) && is_red(&level, 10, 52), "the unturned airplane's wings");
    // Ry(90°): (x, z) → (z, −x), so the starboard point goes to (0.04, −0.8) and the port one to (0.04, 0.8).
    assert!(is_green(&yawed, 52, 10), "the starboard wing did not turn to −Z");
    assert!(is_red(&yawed, 52, 90), "the port wing did not turn to +Z");
    assert!(!is_green(&yawed, 90, 52) && !is_red(&yawed, 10, 52), "the wings are still along X");
}

#[test]
fn the_library_yaw_pitch_roll_is_the_documented_order() {
    let op = documented_yaw_pitch_roll();
    let (yaw, pitch, roll) = (0.5f32, 0.25f32, 0.125f32);
    let written = op
        .replace("YAW", &format!("{}rad", yaw))
        .replace("PITCH", &format!("{}rad", pitch))
        .replace("ROLL", &format!("{}rad", roll));
    let from_docs = written.parse::<gimbal::transform::op::Op>().unwrap().matrix().unwrap();
    let library = gimbal::transform::euler::yaw_pitch_roll(yaw, pitch, roll).unwrap().to_matrix();
    assert!(from_docs.abs_diff_eq(library, 1e-6), "{from_docs} vs {library}");
}
