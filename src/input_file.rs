//! Reading input files so that no input can hang gimbal or exhaust memory.
//!
//! Only regular files are read: a FIFO with no writer would block forever,
//! `/dev/zero` never ends, and a directory is not a file. Each kind of input
//! has a documented size limit, checked against the file's size before a byte
//! is read (and again while reading, should the file grow meanwhile). The
//! errors say what the path is in the user's terms ("a FIFO (named pipe)", "a
//! directory", "a symbolic link that cannot be followed") without repeating
//! the path, because every caller wraps them in a message that names it.

use std::fs::Metadata;
use std::io::{self, Read};
use std::path::Path;

const MIB: u64 = 1 << 20;
const GIB: u64 = 1 << 30;

/// The largest OBJ file gimbal reads: 2 GiB.
pub const MAX_OBJ_BYTES: u64 = 2 * GIB;
/// The largest MTL material library: 64 MiB.
pub const MAX_MTL_BYTES: u64 = 64 * MIB;
/// The largest scene file (TOML): 64 MiB.
pub const MAX_SCENE_BYTES: u64 = 64 * MIB;
/// The largest image file (a texture, or a PNG under comparison): 1 GiB.
pub const MAX_IMAGE_BYTES: u64 = GIB;

/// Checks that `path` is a regular file (after following symbolic links) and
/// returns its metadata; otherwise an error saying what it is instead.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let error = gimbal::input_file::regular_file(dir.path()).unwrap_err();
/// assert_eq!(error.to_string(), "it is a directory, not a file");
/// ```
pub fn regular_file(path: &Path) -> io::Result<Metadata> {
    let metadata = std::fs::metadata(path).map_err(|error| explain_unreachable(path, error))?;
    if metadata.is_file() {
        return Ok(metadata);
    }
    Err(io::Error::new(io::ErrorKind::InvalidInput, format!("it is {}, not a file", kind_of(&metadata))))
}

/// Reads the regular file at `path`, refusing anything else and any file over `limit` bytes.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("a.txt");
/// std::fs::write(&path, b"12345").unwrap();
/// assert_eq!(gimbal::input_file::read_limited(&path, 5).unwrap(), b"12345");
/// let error = gimbal::input_file::read_limited(&path, 4).unwrap_err();
/// assert_eq!(error.to_string(), "it is 5 bytes, over the limit of 4 bytes for this kind of file");
/// ```
pub fn read_limited(path: &Path, limit: u64) -> io::Result<Vec<u8>> {
    let metadata = regular_file(path)?;
    if metadata.len() > limit {
        return Err(too_large(metadata.len(), limit));
    }
    let file = std::fs::File::open(path)?;
    let mut bytes = Vec::with_capacity(usize::try_from(metadata.len()).unwrap_or(0));
    // One byte past the limit tells a file that grew after the check from one that fits.
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64, limit));
    }
    Ok(bytes)
}

/// [`read_limited`] as UTF-8 text.
pub fn read_text_limited(path: &Path, limit: u64) -> io::Result<String> {
    String::from_utf8(read_limited(path, limit)?)
        .map_err(|_| io::Error::new(io::ErrorKind::InvalidData, "it is not UTF-8 text"))
}

fn too_large(size: u64, limit: u64) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidData,
        format!("it is {} bytes, over the limit of {} for this kind of file", size, describe_bytes(limit)),
    )
}

/// `64 MiB`, `2 GiB`, or plain bytes for small values.
fn describe_bytes(bytes: u64) -> String {
    if bytes >= GIB && bytes.is_multiple_of(GIB) {
        format!("{} GiB", bytes / GIB)
    } else if bytes >= MIB && bytes.is_multiple_of(MIB) {
        format!("{} MiB", bytes / MIB)
    } else {
        format!("{bytes} bytes")
    }
}

/// What a non-regular file is, in the user's terms.
pub(crate) fn kind_of(metadata: &Metadata) -> &'static str {
    let kind = metadata.file_type();
    if kind.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if kind.is_char_device() {
            return "a character device";
        }
        if kind.is_block_device() {
            return "a block device";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    "not a regular file"
}

/// Why `metadata(path)` failed: a missing file, a dangling link, a link loop.
fn explain_unreachable(path: &Path, error: io::Error) -> io::Error {
    let is_link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    match (is_link, error.kind()) {
        (true, io::ErrorKind::NotFound) => {
            io::Error::new(io::ErrorKind::NotFound, "it is a symbolic link to a file that does not exist")
        }
        (true, _) => io::Error::new(
            error.kind(),
            format!("it is a symbolic link that cannot be followed (a loop of links?): {error}"),
        ),
        (false, io::ErrorKind::NotFound) => io::Error::new(io::ErrorKind::NotFound, "it does not exist"),
        _ => error,
    }
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn links_are_followed_and_loops_and_dangling_links_named() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.txt");
        std::fs::write(&real, b"x").unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        assert_eq!(read_limited(&link, 10).unwrap(), b"x");

        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        std::os::unix::fs::symlink(&b, &a).unwrap();
        std::os::unix::fs::symlink(&a, &b).unwrap();
        let message = read_limited(&a, 10).unwrap_err().to_string();
        assert!(message.starts_with("it is a symbolic link that cannot be followed"), "{message}");

        let dangling = dir.path().join("dangling");
        std::os::unix::fs::symlink(dir.path().join("gone"), &dangling).unwrap();
        let message = read_limited(&dangling, 10).unwrap_err().to_string();
        assert_eq!(message, "it is a symbolic link to a file that does not exist");
        let message = read_limited(&dir.path().join("none"), 10).unwrap_err().to_string();
        assert_eq!(message, "it does not exist");
    }

    #[test]
    fn devices_are_refused_before_reading() {
        let message = read_limited(Path::new("/dev/zero"), 10).unwrap_err().to_string();
        assert_eq!(message, "it is a character device, not a file");
        assert_eq!(describe_bytes(MAX_OBJ_BYTES), "2 GiB");
        assert_eq!(describe_bytes(MAX_SCENE_BYTES), "64 MiB");
    }
}
