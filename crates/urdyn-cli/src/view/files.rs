//! Which files the viewer serves: the URDF's meshes and textures, found as ROS does
//! (`package://` through `ROS_PACKAGE_PATH`, then upward from the URDF's folder), and
//! nothing else.
//!
//! Every file lives under a *root*: the package folder of a `package://` name, or the folder
//! a relative or `file://` name is written in, each canonical (symlinks resolved). A file is
//! served when its canonical path is inside its root and it is either a file the URDF names
//! or an image or material library (what meshes refer to: `.png`, `.jpg`, `.mtl`, …) inside
//! a root. `..`, `.` and empty segments, encoded or not, and a symlink leading out of the
//! root all end in 404, as does any other path.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Largest file served, bytes.
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// Extensions served when a mesh refers to them (not named by the URDF itself).
const COMPANIONS: &[&str] = &["png", "jpg", "jpeg", "tga", "bmp", "gif", "mtl"];

/// The roots and the files the URDF names.
#[derive(Default)]
pub struct Files {
    roots: Vec<PathBuf>,
    named: HashSet<PathBuf>,
}

/// Where a name in the URDF resolved to: the URL to fetch it from.
#[derive(Debug)]
pub struct Resolved {
    pub url: String,
}

impl Files {
    /// Resolves `name` (a mesh or texture filename as written in the URDF at `urdf`), or says
    /// why it cannot be served.
    pub fn resolve(&mut self, urdf: &Path, name: &str) -> Result<Resolved, String> {
        let base = urdf
            .parent()
            .map(|p| {
                if p.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    p
                }
            })
            .unwrap_or(Path::new("."));
        let (root, rel) = if let Some(rest) = name.strip_prefix("package://") {
            let (package, rel) = rest
                .split_once('/')
                .ok_or_else(|| format!("'{name}' names a package but no file in it"))?;
            let root = package_root(base, package, rel).ok_or_else(|| {
                format!(
                    "package '{package}' of '{name}' not found (in ROS_PACKAGE_PATH, or a folder named '{package}' above the URDF's)"
                )
            })?;
            (root, rel.to_string())
        } else {
            let path = match name.strip_prefix("file://") {
                Some(p) => PathBuf::from(p),
                None => base.join(name),
            };
            let file = path
                .file_name()
                .ok_or_else(|| format!("'{name}' is not a file name"))?
                .to_string_lossy()
                .into_owned();
            let dir = std::fs::canonicalize(path.parent().unwrap_or(Path::new(".")))
                .map_err(|e| format!("'{name}': {e}"))?;
            // The URDF's folder is the root of what lies below it (so that a mesh's own
            // relative references, `../textures/t.png`, stay inside); else the file's folder.
            match std::fs::canonicalize(base) {
                Ok(b) if dir.starts_with(&b) => {
                    let mut rel: Vec<String> = dir
                        .strip_prefix(&b)
                        .expect("checked")
                        .iter()
                        .map(|c| c.to_string_lossy().into_owned())
                        .collect();
                    rel.push(file);
                    (b, rel.join("/"))
                }
                _ => (dir, file),
            }
        };
        let segments = checked_segments(rel.split('/').map(|s| Some(s.to_string())))
            .ok_or_else(|| format!("'{name}' leaves its folder ('..' or an empty part)"))?;
        let file = inside(&root, &segments).ok_or_else(|| {
            format!("'{name}' not found, or it leads out of its folder (a symlink?)")
        })?;
        let id = match self.roots.iter().position(|r| *r == root) {
            Some(i) => i,
            None => {
                self.roots.push(root);
                self.roots.len() - 1
            }
        };
        self.named.insert(file);
        let encoded: Vec<String> = segments
            .iter()
            .map(|s| percent_encoding::utf8_percent_encode(s, SEGMENT).to_string())
            .collect();
        Ok(Resolved {
            url: format!("/files/{id}/{}", encoded.join("/")),
        })
    }

    /// The file for the URL path after `/files/` (still percent-encoded), if it is served.
    pub fn lookup(&self, path: &str) -> Option<PathBuf> {
        let (id, rest) = path.split_once('/')?;
        let root = self.roots.get(id.parse::<usize>().ok()?)?;
        let decoded = rest.split('/').map(|s| {
            percent_encoding::percent_decode_str(s)
                .decode_utf8()
                .ok()
                .map(|c| c.into_owned())
        });
        let segments = checked_segments(decoded)?;
        let file = inside(root, &segments)?;
        let companion = file
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| COMPANIONS.contains(&e.to_ascii_lowercase().as_str()));
        (self.named.contains(&file) || companion).then_some(file)
    }
}

/// Characters encoded in a URL path segment.
const SEGMENT: &percent_encoding::AsciiSet = &percent_encoding::NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'_')
    .remove(b'.')
    .remove(b'~');

/// The segments if none is empty, `.`, `..`, or holds a separator or NUL.
fn checked_segments(parts: impl Iterator<Item = Option<String>>) -> Option<Vec<String>> {
    let mut out = Vec::new();
    for p in parts {
        let p = p?;
        if p.is_empty() || p == "." || p == ".." || p.contains(['/', '\\', '\0']) {
            return None;
        }
        out.push(p);
    }
    (!out.is_empty()).then_some(out)
}

/// `root/segments…` canonical, if it is a regular file inside `root` of at most
/// [`MAX_FILE_BYTES`].
fn inside(root: &Path, segments: &[String]) -> Option<PathBuf> {
    let mut p = root.to_path_buf();
    for s in segments {
        p.push(s);
    }
    let c = std::fs::canonicalize(&p).ok()?;
    let meta = std::fs::metadata(&c).ok()?;
    (c.starts_with(root) && meta.is_file() && meta.len() <= MAX_FILE_BYTES).then_some(c)
}

/// The folder of ROS package `package` holding `rel`: `ROS_PACKAGE_PATH`'s entries first (an
/// entry that is the package, or holds it), then the URDF's folder and each one above it.
fn package_root(base: &Path, package: &str, rel: &str) -> Option<PathBuf> {
    let mut candidates: Vec<PathBuf> = Vec::new();
    if let Some(paths) = std::env::var_os("ROS_PACKAGE_PATH") {
        for entry in std::env::split_paths(&paths).filter(|e| !e.as_os_str().is_empty()) {
            candidates.push(entry.join(package));
            if entry.file_name().is_some_and(|n| n == package) {
                candidates.push(entry);
            }
        }
    }
    let base = std::fs::canonicalize(base).ok()?;
    for a in base.ancestors() {
        if a.file_name().is_some_and(|n| n == package) {
            candidates.push(a.to_path_buf());
        }
        candidates.push(a.join(package));
    }
    let segments = checked_segments(rel.split('/').map(|s| Some(s.to_string())))?;
    candidates.into_iter().find_map(|c| {
        let c = std::fs::canonicalize(c).ok()?;
        inside(&c, &segments).map(|_| c)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_named_files_and_companions_inside_their_roots_are_served() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        std::fs::create_dir_all(d.join("pkg/meshes")).unwrap();
        std::fs::create_dir_all(d.join("pkg/urdf")).unwrap();
        std::fs::write(d.join("pkg/meshes/a b.stl"), b"solid").unwrap();
        std::fs::write(d.join("pkg/meshes/other.stl"), b"solid").unwrap();
        std::fs::write(d.join("pkg/meshes/tex.png"), b"png").unwrap();
        std::fs::write(d.join("secret.txt"), b"secret").unwrap();
        #[cfg(unix)]
        std::os::unix::fs::symlink(d.join("secret.txt"), d.join("pkg/meshes/evil.stl")).unwrap();
        let urdf = d.join("pkg/urdf/r.urdf");
        let mut files = Files::default();
        let a = files
            .resolve(&urdf, "package://pkg/meshes/a b.stl")
            .unwrap();
        assert_eq!(a.url, "/files/0/meshes/a%20b.stl");
        assert!(files.lookup("0/meshes/a%20b.stl").is_some());
        // Named by nobody: not served, even inside the root; a companion image is.
        assert!(files.lookup("0/meshes/other.stl").is_none());
        assert!(files.lookup("0/meshes/tex.png").is_some());
        for bad in [
            "0/../secret.txt",
            "0/meshes/%2e%2e/%2e%2e/secret.txt",
            "0/meshes/..%2f..%2fsecret.txt",
            "0//etc/passwd",
            "0/%2Fetc%2Fpasswd",
            "1/meshes/a%20b.stl",
            "x/meshes/a%20b.stl",
            "0/meshes/evil.stl",
        ] {
            assert!(files.lookup(bad).is_none(), "{bad}");
        }
        #[cfg(unix)]
        {
            let e = files.resolve(&urdf, "../meshes/evil.stl").unwrap_err();
            assert!(e.contains("leads out of its folder"), "{e}");
        }
        assert!(
            files
                .resolve(&urdf, "package://nopkg/x.stl")
                .unwrap_err()
                .contains("not found")
        );
        assert!(files.resolve(&urdf, "package://pkg/../secret.txt").is_err());
        // A relative name: its own folder is the root.
        let r = files.resolve(&urdf, "../meshes/other.stl").unwrap();
        assert!(
            files
                .lookup(r.url.strip_prefix("/files/").unwrap())
                .is_some()
        );
    }
}
