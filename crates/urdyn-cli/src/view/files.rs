//! Which files the viewer serves: the URDF's meshes and textures, found as ROS does
//! (`package://` through `ROS_PACKAGE_PATH`, then upward from the URDF's folder), and
//! nothing else.
//!
//! Every file lives under a *root*: the package folder of a `package://` name, or the folder
//! a relative or `file://` name is written in, each canonical (symlinks resolved). A file is
//! served when its canonical path is inside its root and it is either a mesh or texture the
//! URDF names (by extension: STL, OBJ, DAE, and the image formats — a URDF naming
//! `file:///etc/hostname` as a mesh gets a warning, nothing served), or an image or material
//! library that a served mesh refers to (a DAE's `<init_from>`, an OBJ's `mtllib` and that
//! library's `map_*` textures), inside the mesh's root. `..`, `.` and empty segments, encoded
//! or not, and a symlink leading out of the root all end in 404, as does any other path.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Largest file served, bytes.
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// Image formats: textures a URDF or a mesh may name.
const IMAGES: &[&str] = &["png", "jpg", "jpeg", "tga", "bmp", "gif"];
/// Meshes the page draws.
const MESHES: &[&str] = &["stl", "obj", "dae"];
/// How much of a mesh or material library is read for the files it refers to.
const SCAN_BYTES: u64 = 64 << 20;

/// The roots, the files the URDF names, and the files those meshes refer to.
#[derive(Default)]
pub struct Files {
    roots: Vec<PathBuf>,
    named: HashSet<PathBuf>,
    companions: HashSet<PathBuf>,
}

/// The lower-case extension of `path`.
fn extension(path: &Path) -> String {
    path.extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default()
        .to_ascii_lowercase()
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
        let ext = extension(&file);
        if !MESHES.contains(&ext.as_str()) && !IMAGES.contains(&ext.as_str()) {
            return Err(format!(
                "'{name}' is not a mesh (STL, OBJ, DAE) or an image: not served"
            ));
        }
        self.add_companions(&root, &file);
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
        (self.named.contains(&file) || self.companions.contains(&file)).then_some(file)
    }

    /// Adds what the mesh `file` (under `root`) refers to: a DAE's images, an OBJ's material
    /// libraries and their textures, each only if it is inside `root`.
    fn add_companions(&mut self, root: &Path, file: &Path) {
        let dir = file.parent().unwrap_or(root);
        let refs = match extension(file).as_str() {
            "dae" => dae_images(&head(file)),
            "obj" => obj_libraries(&head(file)),
            _ => return,
        };
        for r in refs {
            let Some(c) = referenced(root, dir, &r) else {
                continue;
            };
            let ext = extension(&c);
            if ext == "mtl" {
                for t in mtl_textures(&head(&c)) {
                    if let Some(t) = referenced(root, c.parent().unwrap_or(root), &t)
                        && IMAGES.contains(&extension(&t).as_str())
                    {
                        self.companions.insert(t);
                    }
                }
                self.companions.insert(c);
            } else if IMAGES.contains(&ext.as_str()) {
                self.companions.insert(c);
            }
        }
    }
}

/// The start of a file (up to [`SCAN_BYTES`]) as text; empty when unreadable.
fn head(path: &Path) -> String {
    use std::io::Read;
    let mut buf = Vec::new();
    if let Ok(f) = std::fs::File::open(path) {
        let _ = f.take(SCAN_BYTES).read_to_end(&mut buf);
    }
    String::from_utf8_lossy(&buf).into_owned()
}

/// The file names in a COLLADA document's `<init_from>` elements.
fn dae_images(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("<init_from>") {
        rest = &rest[i + "<init_from>".len()..];
        let Some(j) = rest.find("</init_from>") else {
            break;
        };
        let name = rest[..j].trim();
        if !name.is_empty() && name.len() < 4096 {
            out.push(name.to_string());
        }
        rest = &rest[j..];
    }
    out
}

/// The material libraries an OBJ file names (`mtllib a.mtl b.mtl`).
fn obj_libraries(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("mtllib "))
        .flat_map(|l| l.split_whitespace().map(str::to_string))
        .collect()
}

/// The texture maps of a material library (the last word of `map_Kd`, `bump`, … lines).
fn mtl_textures(text: &str) -> Vec<String> {
    const MAPS: &[&str] = &[
        "map_ka", "map_kd", "map_ks", "map_ns", "map_d", "map_bump", "bump", "disp", "decal",
        "norm", "refl",
    ];
    text.lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let key = words.next()?.to_ascii_lowercase();
            MAPS.contains(&key.as_str())
                .then(|| words.last().map(str::to_string))?
        })
        .collect()
}

/// A file a mesh in `dir` refers to by `name` (relative, `file://` or absolute, percent-
/// encoded or not), canonical, if it lies inside `root`.
fn referenced(root: &Path, dir: &Path, name: &str) -> Option<PathBuf> {
    let decoded = percent_encoding::percent_decode_str(name)
        .decode_utf8()
        .ok()?;
    let name = decoded.strip_prefix("file://").unwrap_or(&decoded);
    let path = if Path::new(name).is_absolute() {
        PathBuf::from(name)
    } else {
        dir.join(name)
    };
    within(root, &path)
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
    within(root, &p)
}

/// `path` canonical, if it is a regular file inside `root` of at most [`MAX_FILE_BYTES`].
fn within(root: &Path, path: &Path) -> Option<PathBuf> {
    let c = std::fs::canonicalize(path).ok()?;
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
        // Named by nobody: not served, even inside the root; an image no mesh refers to
        // neither.
        assert!(files.lookup("0/meshes/other.stl").is_none());
        assert!(files.lookup("0/meshes/tex.png").is_none());
        // A DAE's image and an OBJ's material library with its texture are.
        std::fs::create_dir_all(d.join("pkg/textures")).unwrap();
        std::fs::write(d.join("pkg/textures/t%1.png"), b"png").unwrap();
        std::fs::write(d.join("pkg/textures/k.jpg"), b"jpg").unwrap();
        std::fs::write(
            d.join("pkg/meshes/m.dae"),
            "<COLLADA><library_images><image><init_from>../textures/t%251.png</init_from></image>\
             <image><init_from>../../secret.txt</init_from></image></library_images></COLLADA>",
        )
        .unwrap();
        std::fs::write(d.join("pkg/meshes/o.obj"), "mtllib o.mtl\nv 0 0 0\n").unwrap();
        std::fs::write(
            d.join("pkg/meshes/o.mtl"),
            "newmtl a\nmap_Kd -s 1 1 1 ../textures/k.jpg\n",
        )
        .unwrap();
        files.resolve(&urdf, "package://pkg/meshes/m.dae").unwrap();
        files.resolve(&urdf, "package://pkg/meshes/o.obj").unwrap();
        assert!(files.lookup("0/textures/t%251.png").is_some());
        assert!(files.lookup("0/meshes/o.mtl").is_some());
        assert!(files.lookup("0/textures/k.jpg").is_some());
        assert!(files.lookup("0/meshes/tex.png").is_none());
        // What is not a mesh or an image is not served, though the URDF names it.
        std::fs::write(d.join("pkg/meshes/notes.txt"), b"text").unwrap();
        let e = files
            .resolve(&urdf, "package://pkg/meshes/notes.txt")
            .unwrap_err();
        assert!(e.contains("not a mesh"), "{e}");
        assert!(files.lookup("0/meshes/notes.txt").is_none());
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
