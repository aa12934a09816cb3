//! Safe writes: every file and directory hensel-lab writes (the `--csv` of a study, the
//! report directory of `reproduce` with its ladders and plots) goes through this module.
//!
//! * **Checked first.** [`OutputFile::prepare`] and [`ReportDir::prepare`] check the
//!   destination before any computation: its parent exists, is a directory and accepts a new
//!   file (probed by creating and removing one), and the destination itself is acceptable.
//!   A bad destination is [`Error::InvalidInput`] at once, not after the work.
//! * **Only what is ours is replaced.** An existing regular file is replaced only with
//!   `--force`; an existing directory only if it holds the report marker file
//!   (`.hensel-lab-report`). A symbolic link, FIFO, socket, device or anything else is
//!   refused with a message naming the path and what it is.
//! * **Atomic.** The content is written into a temporary sibling (same directory, so the
//!   final `rename` is atomic), flushed to disk, then renamed over the destination: a reader
//!   sees the old content or the new, never a part. A report directory that is replaced is
//!   first renamed aside and removed after the new one is in place.
//! * **Unique, registered temporaries.** Temporary names are
//!   `.NAME.hensel-tmp-PID-SEQ-RANDOM` (and `.NAME.hensel-old-PID-SEQ-RANDOM` for a report
//!   renamed aside), created exclusively. Every one is registered while it exists and removed
//!   on every exit path: an error, a panic unwinding through the writer, and — via
//!   [`exit_after_cleanup`], which the command line calls on SIGINT, SIGTERM and SIGHUP — an
//!   interruption.
//! * **Stale temporaries are collected.** A run killed outright (SIGKILL, power loss) cannot
//!   clean up; the next run that writes into the same directory finds its temporaries (also
//!   the older `.NAME.tmp-PID` / `.NAME.old-PID` names), removes those whose process is no
//!   longer running, and says so ([`OutputFile::notes`], [`ReportDir::notes`]).
//!
//! All changes to the file system made here happen while holding one process-wide lock, which
//! [`exit_after_cleanup`] takes too: an interruption during a write waits for the write (or
//! the swap of a report directory) to finish, then removes what is left, so an interrupted
//! run leaves either the old destination or the complete new one, and no temporary.

use crate::error::{Error, Result};
use std::fs::{self, File, OpenOptions};
use std::hash::BuildHasher;
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

/// The tag of a temporary file or directory being written: `.NAME.hensel-tmp-PID-SEQ-RANDOM`.
pub const TMP_TAG: &str = "hensel-tmp";
/// The tag of a previous report directory renamed aside while its replacement is moved in.
pub const OLD_TAG: &str = "hensel-old";

/// What a path is now (without following a final symbolic link).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathKind {
    /// Nothing is there.
    Absent,
    /// A regular file.
    File,
    /// A directory.
    Directory,
    /// A symbolic link (to anything, or dangling).
    Symlink,
    /// A named pipe.
    Fifo,
    /// A Unix-domain socket.
    Socket,
    /// A character device (`/dev/null`, a terminal, ...).
    CharDevice,
    /// A block device (a disk).
    BlockDevice,
    /// Anything else the operating system reports.
    Other,
}

impl PathKind {
    /// The kind of `path` (a final symbolic link is reported as [`PathKind::Symlink`]).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming the path when it cannot be examined (for instance a
    /// parent directory without search permission).
    pub fn of(path: &Path) -> Result<PathKind> {
        let meta = match fs::symlink_metadata(path) {
            Ok(m) => m,
            Err(e) if e.kind() == ErrorKind::NotFound => return Ok(PathKind::Absent),
            Err(e) => {
                return Err(Error::invalid(format!(
                    "{}: cannot examine the output path: {e}",
                    path.display()
                )));
            }
        };
        let t = meta.file_type();
        if t.is_symlink() {
            return Ok(PathKind::Symlink);
        }
        if t.is_file() {
            return Ok(PathKind::File);
        }
        if t.is_dir() {
            return Ok(PathKind::Directory);
        }
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            if t.is_fifo() {
                return Ok(PathKind::Fifo);
            }
            if t.is_socket() {
                return Ok(PathKind::Socket);
            }
            if t.is_char_device() {
                return Ok(PathKind::CharDevice);
            }
            if t.is_block_device() {
                return Ok(PathKind::BlockDevice);
            }
        }
        Ok(PathKind::Other)
    }

    /// The kind in words, as the messages use it ("a symbolic link").
    pub fn describe(self) -> &'static str {
        match self {
            PathKind::Absent => "absent",
            PathKind::File => "a regular file",
            PathKind::Directory => "a directory",
            PathKind::Symlink => "a symbolic link",
            PathKind::Fifo => "a FIFO (named pipe)",
            PathKind::Socket => "a socket",
            PathKind::CharDevice => "a character device",
            PathKind::BlockDevice => "a block device",
            PathKind::Other => "neither a file nor a directory",
        }
    }
}

// ---------------------------------------------------------------------------------------
// The registry of temporaries and the one lock
// ---------------------------------------------------------------------------------------

/// The temporaries that exist now (files or directories), removed on interruption.
static REGISTRY: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// A per-process counter for temporary names.
static SEQUENCE: AtomicU64 = AtomicU64::new(0);

/// The lock under which every file-system change of this module happens (a poisoned lock
/// is still usable: the registry is a plain list).
fn lock() -> MutexGuard<'static, Vec<PathBuf>> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes a file or a directory tree, whichever `path` is; a missing path is fine.
fn remove_any(path: &Path) -> std::io::Result<()> {
    match fs::symlink_metadata(path) {
        Err(e) if e.kind() == ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
        Ok(m) if m.is_dir() => fs::remove_dir_all(path),
        Ok(_) => fs::remove_file(path),
    }
}

/// Forgets registered temporaries that no longer exist (one removed by [`Temporary`]'s
/// `drop` during a panic, which cannot take the lock its own writer holds).
fn prune(registry: &mut Vec<PathBuf>) {
    registry.retain(|p| fs::symlink_metadata(p).is_ok());
}

/// The registered temporaries of this process that exist now (for tests and diagnostics):
/// empty whenever no write is in progress.
pub fn registered_temporaries() -> Vec<PathBuf> {
    let mut registry = lock();
    prune(&mut registry);
    registry.clone()
}

/// Removes every registered temporary, writes `message` (if any) and the count to stderr,
/// and ends the process with `code` — what the command line does on SIGINT (130), SIGTERM
/// (143) and SIGHUP (129). It takes the write lock first, so a write in progress finishes
/// (its temporary then no longer exists) and a report directory is never left half-swapped.
pub fn exit_after_cleanup(code: i32, message: &str) -> ! {
    let mut guard = lock();
    let mut removed = 0;
    for p in guard.drain(..) {
        if fs::symlink_metadata(&p).is_ok() && remove_any(&p).is_ok() {
            removed += 1;
        }
    }
    let mut err = std::io::stderr().lock();
    let tail = if removed > 0 {
        format!("; removed {removed} temporary file(s)")
    } else {
        String::new()
    };
    let _ = writeln!(err, "\nhensel-lab: {message}{tail}");
    let _ = err.flush();
    std::process::exit(code)
}

/// A fresh temporary name for `name`: `.NAME.TAG-PID-SEQ-RANDOM`.
fn temporary_name(name: &str, tag: &str) -> String {
    let seq = SEQUENCE.fetch_add(1, Ordering::Relaxed);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    let random = std::collections::hash_map::RandomState::new().hash_one((seq, nanos)) as u32;
    format!(".{name}.{tag}-{}-{seq}-{random:08x}", std::process::id())
}

/// A registered temporary: removed (and unregistered) when dropped, unless it was consumed
/// by a rename. Created and dropped only while the lock is held (the guard is passed in).
struct Temporary {
    path: PathBuf,
    armed: bool,
}

impl Temporary {
    fn register(registry: &mut Vec<PathBuf>, path: PathBuf) -> Temporary {
        registry.push(path.clone());
        Temporary { path, armed: true }
    }

    /// Forgets the temporary (it was renamed into place).
    fn consumed(mut self, registry: &mut Vec<PathBuf>) {
        registry.retain(|p| p != &self.path);
        self.armed = false;
    }

    /// Removes the temporary and forgets it.
    fn discard(mut self, registry: &mut Vec<PathBuf>) {
        let _ = remove_any(&self.path);
        registry.retain(|p| p != &self.path);
        self.armed = false;
    }
}

impl Drop for Temporary {
    /// On a panic unwinding through a writer: remove the temporary (its registry entry is
    /// pruned by the next write: the writer's own lock is still held here).
    fn drop(&mut self) {
        if self.armed {
            let _ = remove_any(&self.path);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Stale temporaries
// ---------------------------------------------------------------------------------------

/// Whether process `pid` is running: `Some(true/false)` where the system can tell (Linux
/// `/proc`), `None` where it cannot.
fn process_running(pid: u32) -> Option<bool> {
    if !Path::new("/proc/self").exists() {
        return None;
    }
    Some(Path::new("/proc").join(pid.to_string()).exists())
}

/// The owner pid of a temporary name of ours in a directory listing: the new scheme
/// `.ANY.hensel-tmp-PID-SEQ-RANDOM` (any destination name), and the older
/// `.NAME.tmp-PID` / `.NAME.old-PID` for the destination `name` only.
fn owner_pid(entry: &str, name: &str) -> Option<u32> {
    if !entry.starts_with('.') {
        return None;
    }
    for tag in [TMP_TAG, OLD_TAG] {
        if let Some(at) = entry.rfind(&format!(".{tag}-")) {
            let rest = &entry[at + tag.len() + 2..];
            let parts: Vec<&str> = rest.split('-').collect();
            if parts.len() == 3
                && parts[1].bytes().all(|b| b.is_ascii_digit())
                && parts[2].len() == 8
                && parts[2].bytes().all(|b| b.is_ascii_hexdigit())
            {
                return parts[0].parse().ok();
            }
        }
    }
    for legacy in ["tmp", "old"] {
        let prefix = format!(".{name}.{legacy}-");
        if let Some(pid) = entry.strip_prefix(&prefix)
            && !pid.is_empty()
            && pid.bytes().all(|b| b.is_ascii_digit())
        {
            return pid.parse().ok();
        }
    }
    None
}

/// Finds the temporaries left in `dir` by runs that no longer exist and removes them;
/// returns one note per temporary removed (or found and left, when the system cannot tell
/// whether its process still runs). Temporaries of running processes, including this one's
/// registered ones, are left alone.
fn collect_stale(dir: &Path, name: &str, registry: &[PathBuf]) -> Vec<String> {
    let mut notes = Vec::new();
    let Ok(entries) = fs::read_dir(dir) else {
        return notes;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let Some(entry_name) = file_name.to_str() else {
            continue;
        };
        let Some(pid) = owner_pid(entry_name, name) else {
            continue;
        };
        let path = entry.path();
        if registry.contains(&path) {
            continue;
        }
        let running = if pid == std::process::id() {
            Some(false)
        } else {
            process_running(pid)
        };
        match running {
            Some(true) => {}
            Some(false) => match remove_any(&path) {
                Ok(()) => notes.push(format!(
                    "removed the stale temporary {} left by process {pid}, which is no longer running",
                    path.display()
                )),
                Err(e) => notes.push(format!(
                    "found the stale temporary {} of process {pid} but could not remove it: {e}",
                    path.display()
                )),
            },
            None => notes.push(format!(
                "found the temporary {} of process {pid}; cannot tell whether that process still runs: remove it by hand if not",
                path.display()
            )),
        }
    }
    notes.sort();
    notes
}

// ---------------------------------------------------------------------------------------
// Checks shared by files and directories
// ---------------------------------------------------------------------------------------

/// The parent directory and the final name of `path` ("." for a bare name).
fn split(path: &Path, what: &str) -> Result<(PathBuf, String)> {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| {
            Error::invalid(format!(
                "{}: the {what} must end in a file name (UTF-8, not '.' or '..')",
                path.display()
            ))
        })?
        .to_string();
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    Ok((parent, name))
}

/// Checks that `parent` exists, is a directory (a symbolic link to one is fine) and accepts
/// a new entry: it creates and removes a probe file, which answers truly for read-only file
/// systems, permissions and root alike.
fn check_parent(parent: &Path, name: &str, registry: &mut Vec<PathBuf>) -> Result<()> {
    match fs::metadata(parent) {
        Err(e) if e.kind() == ErrorKind::NotFound => {
            return Err(Error::invalid(format!(
                "{}: the output directory does not exist",
                parent.display()
            )));
        }
        Err(e) => {
            return Err(Error::invalid(format!(
                "{}: cannot examine the output directory: {e}",
                parent.display()
            )));
        }
        Ok(m) if !m.is_dir() => {
            return Err(Error::invalid(format!(
                "{}: the output's parent is not a directory",
                parent.display()
            )));
        }
        Ok(_) => {}
    }
    let probe = parent.join(temporary_name(name, TMP_TAG));
    let created = OpenOptions::new().write(true).create_new(true).open(&probe);
    match created {
        Ok(f) => {
            drop(f);
            let t = Temporary::register(registry, probe);
            t.discard(registry);
            Ok(())
        }
        Err(e) => Err(Error::invalid(format!(
            "{}: cannot write into the output directory: {e}",
            parent.display()
        ))),
    }
}

/// Maps an I/O error of the write itself to [`Error::Write`] naming `path`.
fn write_error(path: &Path) -> impl FnOnce(std::io::Error) -> Error + '_ {
    move |source| Error::Write {
        path: path.to_path_buf(),
        source,
    }
}

// ---------------------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------------------

/// A checked destination for one file (`--csv FILE`): see the module documentation.
#[derive(Clone, Debug)]
pub struct OutputFile {
    path: PathBuf,
    parent: PathBuf,
    name: String,
    force: bool,
    notes: Vec<String>,
}

impl OutputFile {
    /// Checks the destination `path` (before the computation): the parent directory exists
    /// and accepts files; `path` is absent, or a regular file and `force` is set. Removes the
    /// stale temporaries of dead runs found next to it (see [`OutputFile::notes`]).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming the path and what is wrong: a missing or unwritable
    /// parent, an existing file without `force`, or a destination that is not a regular file
    /// (a directory, symbolic link, FIFO, socket or device).
    pub fn prepare(path: &Path, force: bool) -> Result<OutputFile> {
        let (parent, name) = split(path, "output file")?;
        let mut registry = lock();
        check_parent(&parent, &name, &mut registry)?;
        check_file_kind(path, force)?;
        let notes = collect_stale(&parent, &name, &registry);
        Ok(OutputFile {
            path: path.to_path_buf(),
            parent,
            name,
            force,
            notes,
        })
    }

    /// The destination.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What [`OutputFile::prepare`] did or found about stale temporaries (one line each).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Writes `bytes` to the destination atomically: a fresh temporary sibling, written and
    /// flushed to disk, renamed over the destination (whose permissions it keeps). The
    /// destination is checked again first (it may have changed during the computation).
    ///
    /// # Errors
    /// As [`OutputFile::prepare`] for a destination that became unacceptable;
    /// [`Error::Write`] naming the file when writing fails (a full disk); the temporary is
    /// removed in every case.
    pub fn write(&self, bytes: &[u8]) -> Result<()> {
        let mut registry = lock();
        prune(&mut registry);
        let kind = check_file_kind(&self.path, self.force)?;
        let tmp_path = self.parent.join(temporary_name(&self.name, TMP_TAG));
        let mut file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp_path)
            .map_err(write_error(&tmp_path))?;
        let tmp = Temporary::register(&mut registry, tmp_path.clone());
        let written = write_and_sync(&mut file, bytes)
            .and_then(|()| {
                if kind == PathKind::File
                    && let Ok(meta) = fs::metadata(&self.path)
                {
                    fs::set_permissions(&tmp_path, meta.permissions())?;
                }
                Ok(())
            })
            .map_err(write_error(&self.path));
        drop(file);
        if let Err(e) = written {
            tmp.discard(&mut registry);
            return Err(e);
        }
        match fs::rename(&tmp_path, &self.path) {
            Ok(()) => {
                tmp.consumed(&mut registry);
                sync_dir(&self.parent);
                Ok(())
            }
            Err(e) => {
                tmp.discard(&mut registry);
                Err(write_error(&self.path)(e))
            }
        }
    }
}

/// Checks what is at a file destination now; returns its kind (absent or a file).
fn check_file_kind(path: &Path, force: bool) -> Result<PathKind> {
    let kind = PathKind::of(path)?;
    match kind {
        PathKind::Absent => Ok(kind),
        PathKind::File if force => Ok(kind),
        PathKind::File => Err(Error::invalid(format!(
            "{} exists; pass --force to replace it",
            path.display()
        ))),
        other => Err(Error::invalid(format!(
            "{} is {}, not a regular file; refusing to write it (--force replaces only regular files)",
            path.display(),
            other.describe()
        ))),
    }
}

fn write_and_sync(file: &mut File, bytes: &[u8]) -> std::io::Result<()> {
    file.write_all(bytes)?;
    file.sync_all()
}

/// Flushes a directory's entries (the rename) to disk where the system allows; best effort.
fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

// ---------------------------------------------------------------------------------------
// Report directories
// ---------------------------------------------------------------------------------------

/// A checked destination for a report directory (`reproduce --out DIR`): see the module
/// documentation.
#[derive(Clone, Debug)]
pub struct ReportDir {
    path: PathBuf,
    parent: PathBuf,
    name: String,
    marker: &'static str,
    notes: Vec<String>,
}

impl ReportDir {
    /// Checks the destination `dir` (before the computation): its parent exists and accepts
    /// entries; `dir` is absent or a directory holding the regular file `marker` (a previous
    /// report). A path ending in `.` or `..` is resolved first; the current directory and its
    /// ancestors are refused (replacing them would leave the shell in a deleted directory).
    /// Removes the stale temporaries of dead runs found next to it (see [`ReportDir::notes`]).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming the path and what is wrong: a missing or unwritable
    /// parent, a directory that is not a previous report, the current directory, or a
    /// symbolic link, file, FIFO, socket or device.
    pub fn prepare(dir: &Path, marker: &'static str) -> Result<ReportDir> {
        let resolved = if dir.file_name().is_none() {
            fs::canonicalize(dir).map_err(|e| {
                Error::invalid(format!(
                    "{}: cannot resolve the output directory: {e}",
                    dir.display()
                ))
            })?
        } else {
            dir.to_path_buf()
        };
        let (parent, name) = split(&resolved, "output directory")?;
        let mut registry = lock();
        check_parent(&parent, &name, &mut registry)?;
        check_dir_kind(&resolved, marker)?;
        if let (Ok(target), Ok(cwd)) = (fs::canonicalize(&resolved), std::env::current_dir())
            && cwd.starts_with(&target)
        {
            return Err(Error::invalid(format!(
                "{}: refusing to replace the current directory or one of its ancestors; run from outside it",
                dir.display()
            )));
        }
        let notes = collect_stale(&parent, &name, &registry);
        Ok(ReportDir {
            path: resolved,
            parent,
            name,
            marker,
            notes,
        })
    }

    /// The destination (resolved when given as `.` or `..`).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What [`ReportDir::prepare`] did or found about stale temporaries (one line each).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Writes the report: `fill` writes the files into a fresh temporary sibling directory,
    /// the marker file is added, and the directory is renamed into place (a previous report
    /// is renamed aside first and removed after). The destination is checked again first.
    ///
    /// # Errors
    /// As [`ReportDir::prepare`] for a destination that became unacceptable; `fill`'s
    /// errors; [`Error::Write`] naming the path for a failed write or rename. The temporary
    /// directory is removed in every case, and a previous report is put back if its
    /// replacement cannot be moved in.
    pub fn write(&self, fill: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
        let mut registry = lock();
        prune(&mut registry);
        let existing = check_dir_kind(&self.path, self.marker)?;
        let tmp_path = self.parent.join(temporary_name(&self.name, TMP_TAG));
        fs::create_dir(&tmp_path).map_err(write_error(&tmp_path))?;
        let tmp = Temporary::register(&mut registry, tmp_path.clone());
        let filled = fill(&tmp_path).and_then(|()| {
            fs::write(
                tmp_path.join(self.marker),
                "hensel-lab report directory (replaced as a whole by the next `reproduce`)\n",
            )
            .map_err(write_error(&tmp_path))
        });
        if let Err(e) = filled {
            tmp.discard(&mut registry);
            return Err(e);
        }
        if existing == PathKind::Absent {
            return match fs::rename(&tmp_path, &self.path) {
                Ok(()) => {
                    tmp.consumed(&mut registry);
                    sync_dir(&self.parent);
                    Ok(())
                }
                Err(e) => {
                    tmp.discard(&mut registry);
                    Err(write_error(&self.path)(e))
                }
            };
        }
        let old_path = self.parent.join(temporary_name(&self.name, OLD_TAG));
        if let Err(e) = fs::rename(&self.path, &old_path) {
            tmp.discard(&mut registry);
            return Err(write_error(&self.path)(e));
        }
        // The previous report is now the temporary `old`: registered so an interruption
        // after the swap removes it; disarmed before the swap so a failure can put it back.
        let mut old = Temporary::register(&mut registry, old_path.clone());
        old.armed = false;
        if let Err(e) = fs::rename(&tmp_path, &self.path) {
            let restored = fs::rename(&old_path, &self.path).is_ok();
            registry.retain(|p| p != &old_path);
            tmp.discard(&mut registry);
            let mut err = write_error(&self.path)(e);
            if !restored && let Error::Write { source, .. } = &mut err {
                *source = std::io::Error::new(
                    source.kind(),
                    format!(
                        "{source}; the previous report is kept as {}",
                        old_path.display()
                    ),
                );
            }
            return Err(err);
        }
        tmp.consumed(&mut registry);
        old.armed = true;
        let removed = fs::remove_dir_all(&old_path);
        old.consumed(&mut registry);
        sync_dir(&self.parent);
        removed.map_err(write_error(&old_path))
    }
}

/// Checks what is at a report destination now; returns its kind (absent or a directory).
fn check_dir_kind(dir: &Path, marker: &str) -> Result<PathKind> {
    let kind = PathKind::of(dir)?;
    match kind {
        PathKind::Absent => Ok(kind),
        PathKind::Directory => {
            if PathKind::of(&dir.join(marker))? == PathKind::File {
                Ok(kind)
            } else {
                Err(Error::invalid(format!(
                    "{} exists and is not a hensel-lab report directory (no {marker} in it); choose another --out or remove it",
                    dir.display()
                )))
            }
        }
        other => Err(Error::invalid(format!(
            "{} is {}, not a report directory; refusing to replace it",
            dir.display(),
            other.describe()
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn owner_pids_are_read_from_both_schemes() {
        assert_eq!(
            owner_pid(".a.csv.hensel-tmp-123-4-0badf00d", "x"),
            Some(123)
        );
        assert_eq!(owner_pid(".out.hensel-old-9-0-ffffffff", "x"), Some(9));
        assert_eq!(owner_pid(".out.tmp-77", "out"), Some(77));
        assert_eq!(owner_pid(".out.old-77", "out"), Some(77));
        // the older scheme only for the same destination name
        assert_eq!(owner_pid(".other.tmp-77", "out"), None);
        // not ours
        assert_eq!(owner_pid("out.hensel-tmp-1-2-0badf00d", "out"), None);
        assert_eq!(owner_pid(".a.hensel-tmp-1-2-xyz", "a"), None);
        assert_eq!(owner_pid(".out.tmp-", "out"), None);
    }

    #[test]
    fn temporary_names_are_unique_and_recognised() {
        let a = temporary_name("r.csv", TMP_TAG);
        let b = temporary_name("r.csv", TMP_TAG);
        assert_ne!(a, b);
        assert_eq!(owner_pid(&a, "r.csv"), Some(std::process::id()));
    }
}
