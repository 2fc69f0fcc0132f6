//! Writing output files so that nothing already on disk is lost.
//!
//! Every file gimbal writes goes to a temporary file in the destination's
//! folder first and is renamed into place only once it is complete, so an
//! interrupted or failed render never leaves a truncated PNG where a good one
//! stood. Two kinds of destination are not replaced:
//!
//! - a symbolic link is followed (through any chain of links) and the rename
//!   lands on the file it points to, so the link stays a link;
//! - a character device or a FIFO (`/dev/null`, `/dev/stdout`, a named pipe)
//!   is written through directly: renaming over it would replace the device
//!   with a regular file.
//!
//! A temporary file is named `.gimbal-XXXXXX.tmp` and locked while it is being
//! written; one that nobody holds locked any more is what a killed run left
//! behind, and [`remove_stale_temporaries`] deletes it.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// An output file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", path.display())]
pub struct WriteError {
    /// The destination that was being written.
    pub path: PathBuf,
    /// What the operating system said.
    #[source]
    pub source: std::io::Error,
}

/// Where an output's bytes go.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Destination {
    /// A regular file (or none yet) at this path, links resolved: written to a
    /// temporary file beside it, then renamed onto it.
    Replace(PathBuf),
    /// A character device or a FIFO, written through as it stands.
    WriteThrough(PathBuf),
}

/// The most symbolic links followed in a chain before it is called a loop (Linux's own limit).
const MAX_LINK_HOPS: usize = 40;

/// What writing to `path` would do, checked without writing anything: the
/// folder must exist, and the path (after links) must not be a directory,
/// a block device or a socket.
///
/// ```
/// use gimbal::atomic_write::{Destination, destination};
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("out.png");
/// assert_eq!(destination(&out).unwrap(), Destination::Replace(out));
/// assert_eq!(destination(std::path::Path::new("/dev/null")).unwrap(), Destination::WriteThrough("/dev/null".into()));
/// assert!(destination(dir.path()).unwrap_err().to_string().contains("is a directory"));
/// ```
pub fn destination(path: &Path) -> Result<Destination, WriteError> {
    let error = |source| WriteError { path: path.to_path_buf(), source };
    // The kernel's view first: it also follows /proc's magic links (/dev/stdout).
    match std::fs::metadata(path) {
        Ok(metadata) if metadata.is_file() => {
            let target = follow_links(path).map_err(error)?;
            // A link the chain cannot spell out (/proc/self/fd/1 to a redirected file)
            // is written through rather than renamed over something else.
            if same_inode(&std::fs::metadata(&target).ok(), &metadata) {
                Ok(Destination::Replace(target))
            } else {
                Ok(Destination::WriteThrough(path.to_path_buf()))
            }
        }
        Ok(metadata) if metadata.is_dir() => {
            Err(error(io::Error::new(io::ErrorKind::IsADirectory, "it is a directory, not a file")))
        }
        Ok(metadata) if writes_through(&metadata) => Ok(Destination::WriteThrough(path.to_path_buf())),
        Ok(metadata) => {
            let kind = crate::input_file::kind_of(&metadata);
            Err(error(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("it is {kind}, which gimbal does not write to"),
            )))
        }
        Err(missing) if missing.kind() == io::ErrorKind::NotFound => {
            // Nothing there yet, or a dangling link: the file is made where the links end.
            let target = follow_links(path).map_err(error)?;
            check_folder(&folder_of(&target)).map_err(error)?;
            Ok(Destination::Replace(target))
        }
        Err(other) => Err(error(other)),
    }
}

#[cfg(unix)]
fn same_inode(a: &Option<std::fs::Metadata>, b: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    a.as_ref().is_some_and(|a| (a.dev(), a.ino()) == (b.dev(), b.ino()))
}

#[cfg(not(unix))]
fn same_inode(a: &Option<std::fs::Metadata>, _: &std::fs::Metadata) -> bool {
    a.is_some()
}

/// The path `path` ends at after following every symbolic link: a file, a
/// folder, a device, or a path where nothing exists yet.
pub fn follow_links(path: &Path) -> io::Result<PathBuf> {
    let mut current = path.to_path_buf();
    for _ in 0..MAX_LINK_HOPS {
        match std::fs::symlink_metadata(&current) {
            Ok(metadata) if metadata.file_type().is_symlink() => {
                let target = std::fs::read_link(&current)?;
                current = if target.is_absolute() { target } else { folder_of(&current).join(target) };
            }
            Ok(_) => return Ok(current),
            Err(error) if error.kind() == io::ErrorKind::NotFound => return Ok(current),
            Err(error) => return Err(error),
        }
    }
    Err(io::Error::other(format!("it is a loop of symbolic links (more than {MAX_LINK_HOPS} in a chain)")))
}

fn writes_through(metadata: &std::fs::Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let kind = metadata.file_type();
        kind.is_char_device() || kind.is_fifo()
    }
    #[cfg(not(unix))]
    {
        let _ = metadata;
        false
    }
}

/// The folder a file's temporary goes in: its parent, or `.` for a bare name.
fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn check_folder(folder: &Path) -> io::Result<()> {
    match std::fs::metadata(folder) {
        Ok(metadata) if metadata.is_dir() => Ok(()),
        Ok(_) => {
            Err(io::Error::new(io::ErrorKind::NotADirectory, format!("{} is not a folder", folder.display())))
        }
        Err(_) => Err(io::Error::new(
            io::ErrorKind::NotFound,
            format!("the folder {} does not exist", folder.display()),
        )),
    }
}

/// An output being written: a locked temporary file to be renamed onto its
/// destination by [`PendingFile::commit`] (dropping it instead deletes the
/// temporary and leaves the destination as it was), or a device written through.
#[derive(Debug)]
pub struct PendingFile {
    path: PathBuf,
    writer: BufWriter<File>,
    commit: Commit,
}

#[derive(Debug)]
enum Commit {
    Rename { temporary: tempfile::TempPath, target: PathBuf },
    InPlace,
}

impl PendingFile {
    /// Opens the output `path`: a temporary file beside its destination (after
    /// links), or the device itself. Stale temporaries in that folder are removed.
    pub fn create(path: &Path) -> Result<PendingFile, WriteError> {
        let error = |source| WriteError { path: path.to_path_buf(), source };
        match destination(path)? {
            Destination::WriteThrough(device) => {
                // Truncate a regular file reached through a magic link; a device ignores it.
                let is_file = std::fs::metadata(&device).is_ok_and(|m| m.is_file());
                let file =
                    std::fs::OpenOptions::new().write(true).truncate(is_file).open(device).map_err(error)?;
                Ok(PendingFile {
                    path: path.to_path_buf(),
                    writer: BufWriter::new(file),
                    commit: Commit::InPlace,
                })
            }
            Destination::Replace(target) => {
                let folder = folder_of(&target);
                remove_stale_temporaries(&folder);
                let (file, temporary) = new_temporary(&folder).map_err(error)?.into_parts();
                let commit = Commit::Rename { temporary, target };
                Ok(PendingFile { path: path.to_path_buf(), writer: BufWriter::new(file), commit })
            }
        }
    }

    /// The output path as the caller gave it.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Finishes the output: flushes it and renames the temporary onto the destination.
    pub fn commit(self) -> Result<(), WriteError> {
        let error = |source| WriteError { path: self.path.clone(), source };
        let file = self.writer.into_inner().map_err(|e| error(e.into_error()))?;
        if let Commit::Rename { temporary, target } = self.commit {
            // tempfile creates files readable by their owner only; an output image should
            // keep the permissions of the file it replaces, or get the usual rw-r--r--.
            let permissions = match std::fs::metadata(&target) {
                Ok(existing) => existing.permissions(),
                Err(_) => default_permissions(&file).map_err(error)?,
            };
            file.set_permissions(permissions).map_err(error)?;
            file.sync_all().map_err(error)?;
            // tempfile's own messages name the temporary file, which the user never asked for.
            temporary.persist(&target).map_err(|e| error(io::Error::from(e.error.kind())))?;
        }
        Ok(())
    }
}

impl Write for PendingFile {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        self.writer.write(bytes)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.writer.flush()
    }
}

/// The prefix and suffix of every temporary gimbal makes.
const TEMPORARY_PREFIX: &str = ".gimbal-";
const TEMPORARY_SUFFIX: &str = ".tmp";
/// A temporary younger than this is left alone even when unlocked: it may be
/// between its creation and its lock.
const STALE_AFTER: std::time::Duration = std::time::Duration::from_secs(60);

/// A new, locked temporary file in `folder`.
fn new_temporary(folder: &Path) -> io::Result<tempfile::NamedTempFile> {
    let file = tempfile::Builder::new()
        .prefix(TEMPORARY_PREFIX)
        .suffix(TEMPORARY_SUFFIX)
        .tempfile_in(folder)
        .map_err(|e| io::Error::from(e.kind()))?;
    file.as_file().lock()?;
    Ok(file)
}

/// A new, locked temporary folder in `folder` (for a frame sequence being
/// staged); the returned file is its lock, held while the folder is in use.
pub fn new_temporary_folder(folder: &Path) -> io::Result<(tempfile::TempDir, File)> {
    remove_stale_temporaries(folder);
    let dir = tempfile::Builder::new()
        .prefix(TEMPORARY_PREFIX)
        .suffix(TEMPORARY_SUFFIX)
        .tempdir_in(folder)
        .map_err(|e| io::Error::from(e.kind()))?;
    let lock = File::create(dir.path().join(LOCK_NAME))?;
    lock.lock()?;
    Ok((dir, lock))
}

/// The lock file inside a temporary folder.
pub const LOCK_NAME: &str = ".lock";

/// Deletes what killed gimbal runs left in `folder`: files and folders named
/// `.gimbal-*.tmp` that no running gimbal holds locked and that are over a
/// minute old. Returns how many were removed; failures are ignored (a
/// temporary that cannot be removed loses nothing).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let stale = dir.path().join(".gimbal-AbC123.tmp");
/// let file = std::fs::File::create(&stale).unwrap();
/// file.set_modified(std::time::SystemTime::now() - std::time::Duration::from_secs(3600)).unwrap();
/// std::fs::write(dir.path().join("keep.png"), b"x").unwrap();
/// assert_eq!(gimbal::atomic_write::remove_stale_temporaries(dir.path()), 1);
/// assert!(!stale.exists() && dir.path().join("keep.png").exists());
/// ```
pub fn remove_stale_temporaries(folder: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(folder) else { return 0 };
    let mut removed = 0;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        if !(name.starts_with(TEMPORARY_PREFIX) && name.ends_with(TEMPORARY_SUFFIX)) {
            continue;
        }
        let path = entry.path();
        if is_stale(&path) {
            let gone = match entry.file_type() {
                Ok(kind) if kind.is_dir() => std::fs::remove_dir_all(&path),
                _ => std::fs::remove_file(&path),
            };
            removed += usize::from(gone.is_ok());
        }
    }
    removed
}

/// Old enough, and its lock (the file itself, or a folder's `.lock`) is free.
fn is_stale(path: &Path) -> bool {
    let Ok(metadata) = std::fs::symlink_metadata(path) else { return false };
    let old = metadata.modified().ok().and_then(|m| m.elapsed().ok()).is_some_and(|age| age > STALE_AFTER);
    if !old || metadata.file_type().is_symlink() {
        return false;
    }
    let lock = if metadata.is_dir() { path.join(LOCK_NAME) } else { path.to_path_buf() };
    match File::open(&lock) {
        // try_lock fails while the writing process holds the lock.
        Ok(file) => file.try_lock().is_ok(),
        // A folder without a lock was killed before it locked, over a minute ago.
        Err(error) => error.kind() == io::ErrorKind::NotFound,
    }
}

/// Writes `bytes` to `path` atomically: a temporary file beside it, then a
/// rename (onto a symbolic link's target; a device or FIFO is written through).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("out.txt");
/// gimbal::atomic_write::write_atomically(&path, b"hello").unwrap();
/// assert_eq!(std::fs::read(&path).unwrap(), b"hello");
/// ```
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut file = PendingFile::create(path)?;
    file.write_all(bytes).map_err(|source| WriteError { path: path.to_path_buf(), source })?;
    file.commit()
}

#[cfg(unix)]
fn default_permissions(file: &std::fs::File) -> std::io::Result<std::fs::Permissions> {
    use std::os::unix::fs::PermissionsExt;
    let mut permissions = file.metadata()?.permissions();
    permissions.set_mode(0o644);
    Ok(permissions)
}

#[cfg(not(unix))]
fn default_permissions(file: &std::fs::File) -> std::io::Result<std::fs::Permissions> {
    Ok(file.metadata()?.permissions())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn new_files_are_world_readable_and_replaced_files_keep_their_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("image.png");
        write_atomically(&path, b"one").unwrap();
        assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o644);
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o600)).unwrap();
        write_atomically(&path, b"two").unwrap();
        assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o600);
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
    }

    #[test]
    fn a_missing_folder_is_an_error_naming_the_file_and_nothing_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("no/such/folder/out.png");
        let message = write_atomically(&path, b"x").unwrap_err().to_string();
        assert!(message.contains("out.png"), "{message}");
        assert!(!path.exists());
    }
}
