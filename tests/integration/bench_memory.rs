//! `gimbal bench` reports the peak resident memory of its frames (Linux `VmHWM`,
//! reset after the mesh is loaded).

use std::process::{Command, Output};

fn bench(args: &[&str]) -> Output {
    let mesh = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/meshes/icosphere.obj");
    let common = ["bench", mesh, "--frames", "2", "--size", "2048x2048", "--threads", "1"];
    Command::new(env!("CARGO_BIN_EXE_gimbal")).args(common).args(args).output().unwrap()
}

/// A 2048×2048 frame holds a 16 MiB colour buffer and a 16 MiB depth buffer, both
/// written in full: the reported peak exceeds what was resident before the frames by
/// at least those 32 MiB.
#[cfg(target_os = "linux")]
#[test]
fn bench_json_reports_a_peak_that_holds_the_frame_buffers() {
    let output = bench(&["--json"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(report["peak_resident_scope"], "frames", "{report}");
    let peak = report["peak_resident_kib"].as_u64().unwrap();
    let after_load = report["resident_after_load_kib"].as_u64().unwrap();
    let frame_buffers_kib = 2048 * 2048 * (4 + 4) / 1024;
    assert!(peak >= after_load + frame_buffers_kib, "peak {peak} KiB, {after_load} KiB after loading");
    // And not absurdly more: an icosphere's frame needs nowhere near 1 GiB.
    assert!(peak < after_load + 1024 * 1024, "peak {peak} KiB, {after_load} KiB after loading");
}

#[cfg(target_os = "linux")]
#[test]
fn bench_text_states_the_peak_in_mib() {
    let output = bench(&[]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8(output.stdout).unwrap();
    let line = text.lines().find(|l| l.starts_with("peak resident memory ")).expect(&text);
    let mib: f64 = line["peak resident memory ".len()..].split(' ').next().unwrap().parse().unwrap();
    assert!(mib >= 32.0, "{line}");
    assert!(line.contains("MiB while rendering"), "{line}");
}
