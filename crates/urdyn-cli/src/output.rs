//! Output files that never clobber what they should not.
//!
//! * `-` is standard output.
//! * A new file, or an existing regular file with one link, is written to a temporary file in
//!   the same directory and renamed over the target when complete ([`Output::commit`]): a
//!   failed run leaves the old file (or none) and no temporary behind, and an existing file
//!   keeps its permissions.
//! * A symlink, a file with several hard links, a device or a fifo is written *through*
//!   (opened and written in place), so the link, the device node and the mode stay.
//! * A directory, a missing parent directory, or a path that is one of the command's inputs
//!   (the same file, however it is named) is refused before any work is done.

use crate::error::CliError;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

enum Sink {
    Stdout(std::io::StdoutLock<'static>),
    Direct(File),
    Temp {
        file: File,
        tmp: PathBuf,
        target: PathBuf,
    },
}

/// A destination opened by [`Output::open`]; write to it, then [`Output::commit`].
pub struct Output {
    sink: Option<Sink>,
    name: String,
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

impl Output {
    /// Opens `path` (`-` = standard output) for the option `flag`, refusing the inputs.
    pub fn open(flag: &str, path: &str, inputs: &[(&str, &Path)]) -> Result<Output, CliError> {
        let err = |m: String| CliError::new(format!("{flag} {path}: {m}"));
        if path == "-" {
            return Ok(Output {
                sink: Some(Sink::Stdout(std::io::stdout().lock())),
                name: "standard output".into(),
            });
        }
        check_not_input(flag, path, inputs)?;
        let target = PathBuf::from(path);
        let link = std::fs::symlink_metadata(&target).ok();
        let meta = std::fs::metadata(&target).ok();
        if meta.as_ref().is_some_and(|m| m.is_dir()) {
            return Err(err("is a directory".into()));
        }
        #[cfg(unix)]
        let links = {
            use std::os::unix::fs::MetadataExt;
            meta.as_ref().map_or(1, |m| m.nlink())
        };
        #[cfg(not(unix))]
        let links = 1;
        let through = link.as_ref().is_some_and(|l| l.file_type().is_symlink())
            || meta.as_ref().is_some_and(|m| !m.is_file())
            || links > 1;
        let sink = if through {
            let regular = meta.as_ref().is_some_and(|m| m.is_file());
            let file = OpenOptions::new()
                .write(true)
                .truncate(regular)
                .open(&target)
                .map_err(|e| err(e.to_string()))?;
            Sink::Direct(file)
        } else {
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
            let file_name = target
                .file_name()
                .ok_or_else(|| err("names no file".into()))?
                .to_string_lossy()
                .into_owned();
            let tmp = dir.join(format!(".{file_name}.urdyn-{}.tmp", std::process::id()));
            let file = OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&tmp)
                .map_err(|e| err(format!("cannot create {}: {e}", tmp.display())))?;
            if let Some(m) = &meta {
                // Keep the mode of the file being replaced.
                let _ = std::fs::set_permissions(&tmp, m.permissions());
            }
            Sink::Temp { file, tmp, target }
        };
        Ok(Output {
            sink: Some(sink),
            name: path.to_string(),
        })
    }

    /// Finishes the output: flushes, and renames a temporary file over the target.
    pub fn commit(mut self) -> Result<(), CliError> {
        let name = self.name.clone();
        let err = |e: std::io::Error| CliError::new(format!("cannot write {name}: {e}"));
        match self.sink.take() {
            Some(Sink::Stdout(mut s)) => match s.flush() {
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(2),
                r => r.map_err(err),
            },
            Some(Sink::Direct(mut f)) => f.flush().map_err(err),
            Some(Sink::Temp {
                mut file,
                tmp,
                target,
            }) => {
                let done = file.flush().and_then(|_| file.sync_all());
                drop(file);
                if let Err(e) = done.and_then(|_| std::fs::rename(&tmp, &target)) {
                    let _ = std::fs::remove_file(&tmp);
                    return Err(err(e));
                }
                Ok(())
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
            Some(Sink::Stdout(s)) => s.write(buf),
            Some(Sink::Direct(f)) | Some(Sink::Temp { file: f, .. }) => f.write(buf),
            None => Ok(0),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self.sink.as_mut() {
            Some(Sink::Stdout(s)) => s.flush(),
            Some(Sink::Direct(f)) | Some(Sink::Temp { file: f, .. }) => f.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for Output {
    /// An output dropped without [`Output::commit`] (an error on the way) leaves no
    /// temporary file.
    fn drop(&mut self) {
        if let Some(Sink::Temp { file, tmp, .. }) = self.sink.take() {
            drop(file);
            let _ = std::fs::remove_file(tmp);
        }
    }
}
