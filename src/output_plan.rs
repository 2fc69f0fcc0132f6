//! Every output of one command, checked together before anything is rendered.
//!
//! A command that reads some files and writes others registers them all in an
//! [`OutputPlan`], and [`OutputPlan::check`] refuses, before any work is done:
//!
//! - an output that is the same file as an input (compared by device and inode,
//!   and by canonical path for files that do not exist yet), so `render in.obj
//!   -o in.obj` or `diff a.png b.png --out b.png` cannot destroy what they read;
//! - two outputs on one path (`-o x.png --depth-out x.png`), which would
//!   silently overwrite each other; character devices such as `/dev/null` may
//!   take several outputs, since nothing is lost there;
//! - a destination whose folder is missing, or that is a directory (see
//!   [`destination`]); a `--frames` folder that is a file.
//!
//! The outputs themselves are then written through [`PendingFile`]s and a
//! [`FrameStage`], and committed at the end, so a run that fails midway leaves
//! every earlier file as it was.

use std::fs::File;
use std::path::{Path, PathBuf};

use crate::atomic_write::{WriteError, destination, follow_links, new_temporary_folder};

pub use crate::atomic_write::PendingFile;

/// Why a set of outputs was refused.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// An output would overwrite an input.
    #[error("{flag} {} is the same file as {what} {}: refusing to overwrite an input", output.display(), input.display())]
    OverInput {
        /// The flag that names the output.
        flag: String,
        /// The output path as given.
        output: PathBuf,
        /// What the input is (`the input`, `mesh`, `texture`...).
        what: String,
        /// The input path.
        input: PathBuf,
    },
    /// Two outputs name one file.
    #[error("{first} and {second} both write {}: give each output its own file", path.display())]
    SameOutput {
        /// The first flag.
        first: String,
        /// The second flag.
        second: String,
        /// The shared path.
        path: PathBuf,
    },
    /// An output's destination cannot be written.
    #[error("{flag}: {source}")]
    Destination {
        /// The flag that names it.
        flag: String,
        /// What is wrong with it.
        #[source]
        source: WriteError,
    },
    /// A `--frames` folder that exists and is not a folder.
    #[error("{flag} {}: it is {kind}, not a folder (frames are written into a folder)", dir.display())]
    NotAFolder {
        /// The flag.
        flag: String,
        /// The path given.
        dir: PathBuf,
        /// What it is instead.
        kind: String,
    },
}

/// A file's identity: device and inode when it exists, and its canonical path
/// (or, for a file not yet made, its canonical folder joined with its name).
#[derive(Debug, Clone, PartialEq, Eq)]
struct FileId {
    canonical: PathBuf,
    inode: Option<(u64, u64)>,
    character_device: bool,
}

impl FileId {
    fn of(path: &Path) -> FileId {
        let resolved = follow_links(path).unwrap_or_else(|_| path.to_path_buf());
        let canonical = std::fs::canonicalize(&resolved).unwrap_or_else(|_| canonical_new(&resolved));
        // The kernel follows every link, /proc's magic ones (/dev/stdout) included.
        let metadata = std::fs::metadata(path).ok();
        FileId {
            canonical,
            inode: metadata.as_ref().and_then(inode),
            character_device: metadata.as_ref().is_some_and(is_character_device),
        }
    }

    fn same_file(&self, other: &FileId) -> bool {
        self.canonical == other.canonical || (self.inode.is_some() && self.inode == other.inode)
    }
}

/// The canonical folder of a path that does not exist yet, joined with its name.
fn canonical_new(path: &Path) -> PathBuf {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match (absolute.parent(), absolute.file_name()) {
        (Some(parent), Some(name)) => {
            std::fs::canonicalize(parent).map_or_else(|_| absolute.clone(), |folder| folder.join(name))
        }
        _ => absolute,
    }
}

#[cfg(unix)]
fn inode(metadata: &std::fs::Metadata) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    Some((metadata.dev(), metadata.ino()))
}

#[cfg(not(unix))]
fn inode(_: &std::fs::Metadata) -> Option<(u64, u64)> {
    None
}

#[cfg(unix)]
fn is_character_device(metadata: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::FileTypeExt;
    metadata.file_type().is_char_device()
}

#[cfg(not(unix))]
fn is_character_device(_: &std::fs::Metadata) -> bool {
    false
}

/// Whether two paths name one file or folder (the same device and inode, or
/// the same canonical path), following symbolic links.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// std::fs::create_dir(dir.path().join("a")).unwrap();
/// assert!(gimbal::output_plan::same_file(&dir.path().join("a"), &dir.path().join("a/../a/")));
/// assert!(!gimbal::output_plan::same_file(&dir.path().join("a"), dir.path()));
/// ```
pub fn same_file(a: &Path, b: &Path) -> bool {
    FileId::of(a).same_file(&FileId::of(b))
}

#[derive(Debug)]
struct Entry {
    label: String,
    path: PathBuf,
}

/// The inputs and outputs of one command; see the [module docs](self).
///
/// ```
/// use gimbal::output_plan::OutputPlan;
/// let dir = tempfile::tempdir().unwrap();
/// let mesh = dir.path().join("in.obj");
/// std::fs::write(&mesh, "v 0 0 0\n").unwrap();
/// let mut plan = OutputPlan::default();
/// plan.input("the input", &mesh);
/// plan.output("-o", &mesh);
/// let error = plan.check().unwrap_err().to_string();
/// assert!(error.contains("is the same file as the input"), "{error}");
///
/// let mut plan = OutputPlan::default();
/// plan.output("-o", &dir.path().join("x.png"));
/// plan.output("--depth-out", &dir.path().join("x.png"));
/// assert!(plan.check().unwrap_err().to_string().starts_with("-o and --depth-out both write"));
/// ```
#[derive(Debug, Default)]
pub struct OutputPlan {
    inputs: Vec<Entry>,
    outputs: Vec<Entry>,
    frame_dirs: Vec<Entry>,
}

impl OutputPlan {
    /// Registers a file that is read; `what` names it in errors (`the input`, `mesh`...).
    pub fn input(&mut self, what: impl Into<String>, path: &Path) {
        self.inputs.push(Entry { label: what.into(), path: path.to_path_buf() });
    }

    /// Registers a file that will be written; `flag` names it in errors.
    pub fn output(&mut self, flag: impl Into<String>, path: &Path) {
        self.outputs.push(Entry { label: flag.into(), path: path.to_path_buf() });
    }

    /// Registers a folder that frames `frame_NNNN.png` will be written into.
    pub fn frames(&mut self, flag: impl Into<String>, dir: &Path) {
        self.frame_dirs.push(Entry { label: flag.into(), path: dir.to_path_buf() });
    }

    /// Checks every destination and every pair of files; nothing is written.
    pub fn check(&self) -> Result<(), PlanError> {
        self.check_overlaps()?;
        for output in &self.outputs {
            destination(&output.path)
                .map_err(|source| PlanError::Destination { flag: output.label.clone(), source })?;
        }
        for dir in &self.frame_dirs {
            check_frames_folder(dir)?;
        }
        Ok(())
    }

    /// No output over an input, no two outputs on one file.
    fn check_overlaps(&self) -> Result<(), PlanError> {
        let inputs: Vec<(&Entry, FileId)> = self.inputs.iter().map(|e| (e, FileId::of(&e.path))).collect();
        let outputs: Vec<(&Entry, FileId)> = self.outputs.iter().map(|e| (e, FileId::of(&e.path))).collect();
        for (i, (output, id)) in outputs.iter().enumerate() {
            if let Some((input, _)) = inputs.iter().find(|(_, input)| input.same_file(id)) {
                return Err(over_input(output, input));
            }
            let earlier = outputs[..i].iter().find(|(_, other)| other.same_file(id) && !id.character_device);
            if let Some((first, _)) = earlier {
                return Err(PlanError::SameOutput {
                    first: first.label.clone(),
                    second: output.label.clone(),
                    path: output.path.clone(),
                });
            }
        }
        self.check_frame_names(&inputs, &outputs)
    }

    /// A frame folder must not hold an input or another output named like a frame.
    fn check_frame_names(
        &self,
        inputs: &[(&Entry, FileId)],
        outputs: &[(&Entry, FileId)],
    ) -> Result<(), PlanError> {
        for dir in &self.frame_dirs {
            let folder = FileId::of(&dir.path).canonical;
            let in_folder =
                |id: &FileId| id.canonical.parent() == Some(&folder) && is_frame_name(&id.canonical);
            if let Some((input, _)) = inputs.iter().find(|(_, id)| in_folder(id)) {
                return Err(over_input(dir, input));
            }
            if let Some((output, _)) = outputs.iter().find(|(_, id)| in_folder(id)) {
                return Err(PlanError::SameOutput {
                    first: dir.label.clone(),
                    second: output.label.clone(),
                    path: output.path.clone(),
                });
            }
        }
        Ok(())
    }
}

fn over_input(output: &Entry, input: &Entry) -> PlanError {
    PlanError::OverInput {
        flag: output.label.clone(),
        output: output.path.clone(),
        what: input.label.clone(),
        input: input.path.clone(),
    }
}

/// `frame_0007.png` and the like.
fn is_frame_name(path: &Path) -> bool {
    path.file_name().and_then(|n| n.to_str()).is_some_and(|name| {
        name.strip_prefix("frame_")
            .and_then(|rest| rest.strip_suffix(".png"))
            .is_some_and(|digits| !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()))
    })
}

/// The folder exists and is a folder, or does not exist and can be made under
/// an existing folder.
fn check_frames_folder(dir: &Entry) -> Result<(), PlanError> {
    let resolved = follow_links(&dir.path).unwrap_or_else(|_| dir.path.clone());
    match std::fs::metadata(&resolved) {
        Ok(metadata) if metadata.is_dir() => Ok(()),
        Ok(metadata) => Err(PlanError::NotAFolder {
            flag: dir.label.clone(),
            dir: dir.path.clone(),
            kind: if metadata.is_file() {
                "a file".into()
            } else {
                crate::input_file::kind_of(&metadata).into()
            },
        }),
        Err(_) => {
            // Made at the start of writing; its nearest existing ancestor must be a folder.
            let mut ancestor = resolved.as_path();
            while let Some(parent) = ancestor.parent().filter(|p| !p.as_os_str().is_empty()) {
                if let Ok(metadata) = std::fs::metadata(parent) {
                    if metadata.is_dir() {
                        return Ok(());
                    }
                    let kind =
                        if metadata.is_file() { "a file" } else { crate::input_file::kind_of(&metadata) };
                    return Err(PlanError::NotAFolder {
                        flag: dir.label.clone(),
                        dir: parent.to_path_buf(),
                        kind: kind.into(),
                    });
                }
                ancestor = parent;
            }
            Ok(())
        }
    }
}

/// A frame sequence being written: frames go into a locked staging folder
/// `DIR/.gimbal-XXXXXX.tmp/` and are moved into `DIR` by [`FrameStage::commit`],
/// so a run killed midway leaves `DIR`'s earlier frames untouched (and the
/// staging folder for the next run to remove).
#[derive(Debug)]
pub struct FrameStage {
    dir: PathBuf,
    stage: tempfile::TempDir,
    _lock: File,
    names: Vec<String>,
}

impl FrameStage {
    /// Creates `dir` if needed and a staging folder in it.
    pub fn create(dir: &Path) -> Result<FrameStage, WriteError> {
        let error = |source| WriteError { path: dir.to_path_buf(), source };
        std::fs::create_dir_all(dir).map_err(error)?;
        let (stage, lock) = new_temporary_folder(dir).map_err(error)?;
        Ok(FrameStage { dir: dir.to_path_buf(), stage, _lock: lock, names: Vec::new() })
    }

    /// Writes one file (such as `frame_0007.png`) into the staging folder.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), WriteError> {
        let path = self.stage.path().join(name);
        std::fs::write(&path, bytes).map_err(|source| WriteError { path: self.dir.join(name), source })?;
        self.names.push(name.to_owned());
        Ok(())
    }

    /// The folder the frames go to.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// How many files were written so far.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether no file was written yet.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Moves every staged file into the folder (each rename atomic, onto any
    /// file of the same name) and removes the staging folder.
    pub fn commit(self) -> Result<Vec<PathBuf>, WriteError> {
        let mut paths = Vec::with_capacity(self.names.len());
        for name in &self.names {
            let target = self.dir.join(name);
            std::fs::rename(self.stage.path().join(name), &target)
                .map_err(|source| WriteError { path: target.clone(), source })?;
            paths.push(target);
        }
        Ok(paths)
    }
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn frame_names_are_recognised() {
        assert!(is_frame_name(Path::new("a/frame_0007.png")));
        assert!(is_frame_name(Path::new("frame_123456.png")));
        assert!(!is_frame_name(Path::new("frame_.png")));
        assert!(!is_frame_name(Path::new("frame_12.jpg")));
    }

    #[test]
    fn a_file_reached_through_a_link_is_the_same_file() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.obj");
        std::fs::write(&real, "x").unwrap();
        let link = dir.path().join("link.png");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        assert!(FileId::of(&real).same_file(&FileId::of(&link)));
        let hard = dir.path().join("hard.png");
        std::fs::hard_link(&real, &hard).unwrap();
        assert!(FileId::of(&real).same_file(&FileId::of(&hard)));
        let fresh = dir.path().join("sub/../fresh.png");
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        assert!(FileId::of(&fresh).same_file(&FileId::of(&dir.path().join("fresh.png"))));
    }
}
