//! Finding the file an MTL (or OBJ) names, as Windows exporters write names.
//!
//! `map_Kd .\SpiderTex.jpg` names a file beside the MTL on Windows, where `\` is the
//! separator and names ignore case. So a name is looked up:
//! 1. as written, with every `\` read as `/` (no file name on Linux or macOS has a
//!    `\` that an exporter meant literally);
//! 2. if that file does not exist, the same folder is searched for a name equal
//!    but for case (the first in byte order, so the choice is deterministic);
//! 3. if the folder itself does not exist (`C:\Users\me\tex.png`, written on the
//!    author's machine), the bare file name beside the referring file, exactly,
//!    then ignoring case.
//!
//! Steps 2 and 3 return a warning naming the file used.

use std::path::{Path, PathBuf};

/// Where a referenced file was found.
#[derive(Debug, PartialEq)]
pub(crate) struct Found {
    /// The path to open (the name as written, separators fixed, when nothing better exists).
    pub path: PathBuf,
    /// Set when the file was found only by ignoring case or dropping the folder.
    pub substitute: Option<PathBuf>,
}

/// Resolves `name`, as written in a file in `folder`.
pub(crate) fn find_file(folder: &Path, name: &str) -> Found {
    let written = folder.join(name.replace('\\', "/"));
    if written.exists() {
        return Found { path: written, substitute: None };
    }
    let Some(file_name) = written.file_name().and_then(|n| n.to_str()).map(str::to_string) else {
        return Found { path: written, substitute: None };
    };
    let own_folder = written.parent().unwrap_or(folder);
    let candidates = [own_folder, folder];
    for candidate in candidates {
        let exact = candidate.join(&file_name);
        if exact.is_file() {
            return Found { path: exact.clone(), substitute: Some(exact) };
        }
        if let Some(found) = case_insensitive(candidate, &file_name) {
            return Found { path: found.clone(), substitute: Some(found) };
        }
    }
    Found { path: written, substitute: None }
}

/// The first file of `folder` (in byte order of names) whose name equals `file_name`
/// ignoring case.
fn case_insensitive(folder: &Path, file_name: &str) -> Option<PathBuf> {
    let wanted = file_name.to_lowercase();
    let mut matches: Vec<PathBuf> = std::fs::read_dir(folder)
        .ok()?
        .filter_map(Result::ok)
        .filter(|entry| entry.file_name().to_str().is_some_and(|n| n.to_lowercase() == wanted))
        .map(|entry| entry.path())
        .filter(|path| path.is_file())
        .collect();
    matches.sort();
    matches.into_iter().next()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backslashes_case_and_foreign_folders() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("tex")).unwrap();
        std::fs::write(dir.path().join("tex/Wood.PNG"), b"").unwrap();
        std::fs::write(dir.path().join("stone.png"), b"").unwrap();
        let found = |name: &str| find_file(dir.path(), name);
        assert_eq!(found(".\\stone.png"), Found { path: dir.path().join("./stone.png"), substitute: None });
        let wood = dir.path().join("tex/Wood.PNG");
        assert_eq!(found("tex\\wood.png"), Found { path: wood.clone(), substitute: Some(wood) });
        let stone = dir.path().join("stone.png");
        assert_eq!(found("C:\\Users\\me\\STONE.png"), Found { path: stone.clone(), substitute: Some(stone) });
        let missing = dir.path().join("gone.png");
        assert_eq!(found("gone.png"), Found { path: missing, substitute: None });
    }
}
