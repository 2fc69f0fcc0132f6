//! Pairing two folders of PNGs by name, for `gimbal golden check`.
//!
//! Only the top level of each folder is read (no recursion). A file takes
//! part when its extension is `png` in any letter case; its name is the file
//! stem. In the golden folder, `NAME.new.png` files are goldens awaiting
//! review, not goldens, and are left out.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A folder could not be listed.
#[derive(Debug, thiserror::Error)]
pub enum DirError {
    /// The path does not exist or is not a folder.
    #[error("{} is not a directory", path.display())]
    NotADirectory {
        /// The path given.
        path: PathBuf,
    },
    /// The folder exists but could not be read.
    #[error("cannot list {}: {source}", path.display())]
    Read {
        /// The folder.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
}

/// A name found in both folders.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PairedFile {
    /// The file stem both share.
    pub name: String,
    /// The file in the actual folder.
    pub actual: PathBuf,
    /// The file in the golden folder.
    pub golden: PathBuf,
}

/// How two folders' PNGs line up, each list sorted by name.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct DirPairing {
    /// Names present in both folders.
    pub compared: Vec<PairedFile>,
    /// Names with a golden but no actual image: a render went missing.
    pub missing: Vec<String>,
    /// Names with an actual image but no golden.
    pub extra: Vec<String>,
    /// Files left out, with why (a name that is not UTF-8, or a stem taken twice).
    pub skipped: Vec<String>,
}

/// Lists the PNGs of both folders and pairs them by name.
///
/// ```
/// let actual = tempfile::tempdir().unwrap();
/// let golden = tempfile::tempdir().unwrap();
/// for name in ["a.png", "b.png"] { std::fs::write(actual.path().join(name), b"").unwrap(); }
/// for name in ["b.png", "c.png", "c.new.png"] { std::fs::write(golden.path().join(name), b"").unwrap(); }
/// let pairing = gimbal::golden::pair_dirs(actual.path(), golden.path()).unwrap();
/// assert_eq!(pairing.compared[0].name, "b");
/// assert_eq!(pairing.missing, ["c"]);
/// assert_eq!(pairing.extra, ["a"]);
/// ```
pub fn pair_dirs(actual_dir: &Path, golden_dir: &Path) -> Result<DirPairing, DirError> {
    let mut skipped = Vec::new();
    let actual = list_pngs(actual_dir, false, &mut skipped)?;
    let mut golden = list_pngs(golden_dir, true, &mut skipped)?;
    let mut pairing = DirPairing { skipped, ..DirPairing::default() };
    for (name, actual_path) in actual {
        match golden.remove(&name) {
            Some(golden_path) => {
                pairing.compared.push(PairedFile { name, actual: actual_path, golden: golden_path })
            }
            None => pairing.extra.push(name),
        }
    }
    pairing.missing = golden.into_keys().collect();
    Ok(pairing)
}

/// The folder's PNG files by stem (sorted, as a `BTreeMap` keeps them).
fn list_pngs(
    dir: &Path,
    is_golden: bool,
    skipped: &mut Vec<String>,
) -> Result<BTreeMap<String, PathBuf>, DirError> {
    if !dir.is_dir() {
        return Err(DirError::NotADirectory { path: dir.to_path_buf() });
    }
    let read_error = |source| DirError::Read { path: dir.to_path_buf(), source };
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(read_error)? {
        paths.push(entry.map_err(read_error)?.path());
    }
    paths.sort(); // the folder's order is arbitrary; which duplicate wins must not be
    let mut found = BTreeMap::new();
    for path in paths {
        let is_png = path.extension().is_some_and(|ext| ext.eq_ignore_ascii_case("png"));
        if !is_png || !path.is_file() {
            continue;
        }
        let Some(stem) = path.file_stem().and_then(|s| s.to_str()).map(String::from) else {
            skipped.push(format!("{}: the file name is not UTF-8", path.display()));
            continue;
        };
        if is_golden && stem.to_ascii_lowercase().ends_with(".new") {
            continue; // awaiting review, not a golden yet
        }
        if let Some(first) = found.get(&stem) {
            let first: &PathBuf = first;
            skipped.push(format!(
                "{}: the name `{stem}` is already taken by {}",
                path.display(),
                first.display()
            ));
            continue;
        }
        found.insert(stem, path);
    }
    Ok(found)
}
