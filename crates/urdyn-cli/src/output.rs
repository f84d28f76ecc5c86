//! Output files that never clobber what they should not.
//!
//! Opening an output touches nothing that exists: every file result is written to a
//! temporary file first, and the target changes only in [`Output::commit`], once the whole
//! result is there. A run that fails (bad input found late, an overflow in the last state, a
//! full disk, Ctrl-C or SIGTERM) leaves the target exactly as it was and no temporary file.
//!
//! * `-` is standard output (streamed; a closed standard output is an error).
//! * A new file, or an existing regular file with one link, is written to a temporary file
//!   in the same directory (a random name created exclusively) and renamed over the target;
//!   an existing file keeps its permissions.
//! * A symbolic link to a regular file: the same, on the file the link names (the link
//!   stays a link). A link to nothing is refused (creating files through dangling links is
//!   how a planted link redirects output).
//! * A regular file with several hard links is written in place at commit (so every name
//!   sees the result), from a complete unnamed temporary file.
//! * A device or a fifo is written through as the result comes (it has no content to lose).
//! * A directory, a missing parent directory, or a path that is one of the command's inputs
//!   (the same file, however it is named) is refused before any work is done.

use crate::error::CliError;
use std::fs::{File, OpenOptions};
use std::io::{Seek, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

enum Sink {
    /// Standard output: the result is spooled (in memory up to [`SPOOL_MEMORY`], then in an
    /// anonymous temporary file) and written at commit, so a run that fails half-way prints
    /// nothing of its result.
    Stdout {
        out: std::io::StdoutLock<'static>,
        spool: Vec<u8>,
        file: Option<File>,
    },
    /// A device or a fifo, written as the result comes.
    Stream(File),
    /// A complete result renamed over `target` at commit.
    Replace {
        file: tempfile::NamedTempFile,
        target: PathBuf,
    },
    /// A complete result copied into `target` (a file with several hard links) at commit.
    Copy { file: File, target: PathBuf },
}

/// A destination opened by [`Output::open`]; write to it, then [`Output::commit`].
pub struct Output {
    sink: Option<Sink>,
    name: String,
}

/// Temporary files to remove when a signal ends the program.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
static HANDLER: Once = Once::new();

/// Installs (once) the SIGINT/SIGTERM/SIGHUP handler that removes the registered temporary
/// files and exits with status 130.
pub fn install_signal_cleanup() {
    HANDLER.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if let Ok(list) = TEMPORARIES.lock() {
                for p in list.iter() {
                    let _ = std::fs::remove_file(p);
                }
            }
            let _ = writeln!(std::io::stderr(), "error: interrupted; nothing was written");
            std::process::exit(130);
        });
    });
}

fn register(path: &Path) {
    install_signal_cleanup();
    if let Ok(mut list) = TEMPORARIES.lock() {
        list.push(path.to_path_buf());
    }
}

fn unregister(path: &Path) {
    if let Ok(mut list) = TEMPORARIES.lock() {
        list.retain(|p| p != path);
    }
}

/// Whether two paths name the same existing file (same device and inode on Unix).
fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        #[cfg(unix)]
        (Ok(x), Ok(y)) => {
            use std::os::unix::fs::MetadataExt;
            x.dev() == y.dev() && x.ino() == y.ino()
        }
        #[cfg(not(unix))]
        (Ok(_), Ok(_)) => match (a.canonicalize(), b.canonicalize()) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        },
        _ => false,
    }
}

/// Fails when standard output is not open (`urdyn … >&-`): writes to a closed descriptor
/// would otherwise vanish without an error.
pub fn check_stdout_open() -> Result<(), CliError> {
    use std::os::fd::AsFd;
    static OPEN: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    let open = OPEN.get_or_init(|| {
        if stdout_was_closed_at_start() {
            return Err("it was closed when urdyn started".into());
        }
        std::io::stdout()
            .as_fd()
            .try_clone_to_owned()
            .map(|_| ())
            .map_err(|e| e.to_string())
    });
    match open {
        Ok(()) => Ok(()),
        Err(e) => Err(CliError::new(format!("standard output is not open: {e}"))
            .hint("redirect it to a file, or pass --output FILE where the command has it")),
    }
}

/// Whether descriptor 1 is the `/dev/null` that Rust's runtime opens (read-write) in place of
/// a standard output that was closed when the program started (`urdyn … >&-`); a shell's
/// `> /dev/null` opens it write-only.
fn stdout_was_closed_at_start() -> bool {
    #[cfg(target_os = "linux")]
    {
        let is_null =
            std::fs::read_link("/proc/self/fd/1").is_ok_and(|p| p == Path::new("/dev/null"));
        let read_write = std::fs::read_to_string("/proc/self/fdinfo/1").is_ok_and(|info| {
            info.lines()
                .find_map(|l| l.strip_prefix("flags:"))
                .and_then(|f| u32::from_str_radix(f.trim(), 8).ok())
                .is_some_and(|flags| flags & 0o3 == 0o2)
        });
        is_null && read_write
    }
    #[cfg(not(target_os = "linux"))]
    false
}

/// Refuses `path` when it is one of `inputs` (`(flag, path)` pairs, for the message).
pub fn check_not_input(flag: &str, path: &str, inputs: &[(&str, &Path)]) -> Result<(), CliError> {
    if path == "-" {
        return Ok(());
    }
    for (what, input) in inputs {
        if same_file(Path::new(path), input) {
            return Err(CliError::new(format!(
                "{flag} {path} is the same file as {what} {}: refusing to overwrite it",
                input.display()
            ))
            .hint("write the result to another file"));
        }
    }
    Ok(())
}

/// Bytes of standard output kept in memory before the spool moves to a temporary file.
const SPOOL_MEMORY: usize = 4 << 20;

impl Output {
    /// Opens `path` (`-` = standard output) for the option `flag`, refusing the inputs.
    /// Nothing that exists is changed until [`Output::commit`].
    pub fn open(flag: &str, path: &str, inputs: &[(&str, &Path)]) -> Result<Output, CliError> {
        let err = |m: String| CliError::new(format!("{flag} {path}: {m}"));
        if path == "-" {
            check_stdout_open()?;
            return Ok(Output {
                sink: Some(Sink::Stdout {
                    out: std::io::stdout().lock(),
                    spool: Vec::new(),
                    file: None,
                }),
                name: "standard output".into(),
            });
        }
        check_not_input(flag, path, inputs)?;
        let given = PathBuf::from(path);
        let link = std::fs::symlink_metadata(&given).ok();
        let is_link = link.as_ref().is_some_and(|l| l.file_type().is_symlink());
        // The file the result belongs to: a symbolic link's final target.
        let target = if is_link {
            std::fs::canonicalize(&given).map_err(|e| {
                err(format!(
                    "is a symbolic link to a missing or unreachable file ({e}); refusing to \
                     create a file through it"
                ))
            })?
        } else {
            given.clone()
        };
        let meta = std::fs::metadata(&target).ok();
        if meta.as_ref().is_some_and(|m| m.is_dir()) {
            return Err(err("is a directory".into()));
        }
        if meta.as_ref().is_some_and(|m| !m.is_file()) {
            // A device or a fifo: nothing to lose, written as it comes.
            let file = OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(|e| err(e.to_string()))?;
            return Ok(Output {
                sink: Some(Sink::Stream(file)),
                name: path.to_string(),
            });
        }
        #[cfg(unix)]
        let links = {
            use std::os::unix::fs::MetadataExt;
            meta.as_ref().map_or(1, |m| m.nlink())
        };
        #[cfg(not(unix))]
        let links = 1;
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !dir.is_dir() {
            return Err(err(format!(
                "the directory {} does not exist",
                dir.display()
            )));
        }
        if let Some(m) = &meta
            && m.permissions().readonly()
        {
            return Err(err("is read-only".into()));
        }
        let sink = if links > 1 {
            // Check now that the file can be written, without changing it.
            OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(|e| err(e.to_string()))?;
            let file = tempfile::tempfile_in(&dir)
                .or_else(|_| tempfile::tempfile())
                .map_err(|e| err(format!("cannot create a temporary file: {e}")))?;
            Sink::Copy { file, target }
        } else {
            let file_name = target
                .file_name()
                .ok_or_else(|| err("names no file".into()))?
                .to_string_lossy()
                .into_owned();
            let file = tempfile::Builder::new()
                .prefix(&format!(".{file_name}."))
                .suffix(".urdyn.tmp")
                .make_in(&dir, |p| {
                    OpenOptions::new().write(true).create_new(true).open(p)
                })
                .map_err(|e| {
                    err(format!(
                        "cannot create a temporary file in {}: {e}",
                        dir.display()
                    ))
                })?;
            register(file.path());
            if let Some(m) = &meta {
                // Keep the mode of the file being replaced.
                let _ = std::fs::set_permissions(file.path(), m.permissions());
            }
            Sink::Replace { file, target }
        };
        Ok(Output {
            sink: Some(sink),
            name: path.to_string(),
        })
    }

    /// Finishes the output: flushes, then puts the complete result in place.
    pub fn commit(mut self) -> Result<(), CliError> {
        let name = self.name.clone();
        let err = |e: std::io::Error| CliError::new(format!("cannot write {name}: {e}"));
        match self.sink.take() {
            Some(Sink::Stdout {
                mut out,
                spool,
                file,
            }) => {
                let written = match file {
                    Some(mut f) => f
                        .rewind()
                        .and_then(|_| std::io::copy(&mut f, &mut out).map(|_| ())),
                    None => out.write_all(&spool),
                };
                match written.and_then(|_| out.flush()) {
                    Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(2),
                    r => r.map_err(err),
                }
            }
            Some(Sink::Stream(mut f)) => f.flush().map_err(err),
            Some(Sink::Replace { mut file, target }) => {
                let path = file.path().to_path_buf();
                let done = file.flush().and_then(|_| file.as_file().sync_all());
                let result = done
                    .map_err(err)
                    .and_then(|_| file.persist(&target).map(|_| ()).map_err(|e| err(e.error)));
                unregister(&path);
                result
            }
            Some(Sink::Copy { mut file, target }) => {
                file.flush().map_err(err)?;
                file.rewind().map_err(err)?;
                let mut out = OpenOptions::new()
                    .write(true)
                    .truncate(true)
                    .open(&target)
                    .map_err(err)?;
                std::io::copy(&mut file, &mut out)
                    .and_then(|_| out.sync_all())
                    .map(|_| ())
                    .map_err(err)
            }
            None => Ok(()),
        }
    }

    /// Writes `bytes`, mapping errors to a one-line [`CliError`] (a closed standard output
    /// ends the program quietly with exit status 2).
    pub fn put(&mut self, bytes: &[u8]) -> Result<(), CliError> {
        match self.write_all(bytes) {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(2),
            Err(e) => Err(CliError::new(format!("cannot write {}: {e}", self.name))),
        }
    }
}

impl Write for Output {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.sink.as_mut() {
            Some(Sink::Stdout { spool, file, .. }) => {
                if file.is_none() && spool.len() + buf.len() > SPOOL_MEMORY {
                    let mut f = tempfile::tempfile()?;
                    f.write_all(spool)?;
                    *spool = Vec::new();
                    *file = Some(f);
                }
                match file {
                    Some(f) => f.write(buf),
                    None => {
                        spool.extend_from_slice(buf);
                        Ok(buf.len())
                    }
                }
            }
            Some(Sink::Stream(f)) | Some(Sink::Copy { file: f, .. }) => f.write(buf),
            Some(Sink::Replace { file, .. }) => file.write(buf),
            None => Ok(0),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self.sink.as_mut() {
            // Spooled: standard output is written and flushed at commit.
            Some(Sink::Stdout { .. }) => Ok(()),
            Some(Sink::Stream(f)) | Some(Sink::Copy { file: f, .. }) => f.flush(),
            Some(Sink::Replace { file, .. }) => file.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for Output {
    /// An output dropped without [`Output::commit`] (an error on the way) leaves no
    /// temporary file and the target as it was.
    fn drop(&mut self) {
        if let Some(Sink::Replace { file, .. }) = self.sink.take() {
            let path = file.path().to_path_buf();
            drop(file); // NamedTempFile removes itself
            unregister(&path);
        }
    }
}
