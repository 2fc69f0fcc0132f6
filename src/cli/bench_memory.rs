//! Peak resident memory for `gimbal bench`: the kernel's high-water mark of the
//! process's resident set (`VmHWM` in `/proc/self/status`), reset after the mesh
//! is loaded so that it measures the frames, not the OBJ parser. Linux only;
//! elsewhere the report says "unavailable".

/// What a peak covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// The frames, with the loaded mesh resident (the mark was reset after loading).
    Frames,
    /// The whole process, loading included (the kernel refused the reset).
    Process,
}

impl Scope {
    /// The name the report uses.
    pub fn name(self) -> &'static str {
        match self {
            Scope::Frames => "frames",
            Scope::Process => "process",
        }
    }
}

/// A measured peak.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Peak {
    /// Kibibytes.
    pub kib: u64,
    /// What it covers.
    pub scope: Scope,
}

/// The resident set when the frames started, and whether the mark was reset then.
#[derive(Debug, Clone, Copy)]
pub struct Start {
    /// Resident KiB after loading, when known.
    pub after_load_kib: Option<u64>,
    scope: Scope,
}

/// Resets the high-water mark to the current resident set (writing `5` to
/// `/proc/self/clear_refs`, Linux 4.0 and later) and notes that resident set.
pub fn start_frames() -> Start {
    let reset = std::fs::write("/proc/self/clear_refs", "5").is_ok();
    let scope = if reset { Scope::Frames } else { Scope::Process };
    Start { after_load_kib: status_kib("VmRSS"), scope }
}

impl Start {
    /// The high-water mark of the resident set since [`start_frames`] (or since
    /// the process started, when the reset failed).
    pub fn peak(&self) -> Option<Peak> {
        status_kib("VmHWM").map(|kib| Peak { kib, scope: self.scope })
    }
}

/// The JSON value of a figure: the number, or `"unavailable"`.
pub fn json(kib: Option<u64>) -> serde_json::Value {
    kib.map_or_else(|| "unavailable".into(), Into::into)
}

/// One line for the text report.
pub fn describe(peak: Option<Peak>, after_load: Option<u64>) -> String {
    let mib = |kib: u64| kib as f64 / 1024.0;
    match (peak, after_load) {
        (Some(Peak { kib, scope: Scope::Frames }), Some(loaded)) => format!(
            "peak resident memory {:.1} MiB while rendering ({:.1} MiB resident after loading the mesh)",
            mib(kib),
            mib(loaded)
        ),
        (Some(Peak { kib, .. }), _) => {
            format!("peak resident memory {:.1} MiB (whole process, loading included)", mib(kib))
        }
        (None, _) => "peak resident memory unavailable (no /proc/self/status)".to_string(),
    }
}

/// The value of a `kB` line of `/proc/self/status`, such as `VmHWM:   81236 kB`.
fn status_kib(key: &str) -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    parse_kib(&status, key)
}

fn parse_kib(status: &str, key: &str) -> Option<u64> {
    let line = status.lines().find_map(|line| line.strip_prefix(key)?.strip_prefix(':'))?;
    line.trim().strip_suffix("kB")?.trim().parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_kib_lines_of_proc_status() {
        let status = "Name:\tgimbal\nVmPeak:\t  900 kB\nVmHWM:\t   81236 kB\nVmRSS:\t 512 kB\n";
        assert_eq!(parse_kib(status, "VmHWM"), Some(81236));
        assert_eq!(parse_kib(status, "VmRSS"), Some(512));
        assert_eq!(parse_kib(status, "VmSwap"), None);
        assert_eq!(parse_kib("VmHWM: lots\n", "VmHWM"), None);
    }
}
