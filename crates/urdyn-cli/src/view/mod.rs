//! `urdyn view`: the robot in 3-D in a browser, with urdyn's dynamics beside it.
//!
//! A local HTTP server (127.0.0.1 only) serves one page (`viewer/assets/`, embedded), the
//! URDF's meshes ([`files`]) and three JSON endpoints ([`scene`]):
//!
//! * `GET /api/model` — joints (slider ranges), shapes and mesh URLs, warnings, the plane and
//!   LaTeX equations of a planar model;
//! * `GET /api/dynamics?q=…&qd=…&frame=…` — `tau_g`, `M`, `kinetic_energy`,
//!   `potential_energy`, `total_energy`, link placements, centres of mass, the frame's pose,
//!   Jacobian (world-aligned) and manipulability ellipsoid, the support polygon;
//! * `GET /api/simulate?q=…&qd=…&duration=…&dt=…` — a passive RK4 trajectory.
//!
//! Every request needs the run's token: `?token=…`, or the path prefix `/t/TOKEN/` under
//! which the page loads everything else (its `<base>`; no cookie, which a browser would send
//! to every port of 127.0.0.1); without it 403. Requests are bounded ([`http`]): heads up to
//! 16 KiB, received whole within 10 s, no bodies. Connections still sending their head hold
//! no slot of the ones that compute: at most [`MAX_PENDING`] wait for their head, the oldest
//! is dropped for a new one, so slow clients without the token cannot lock anyone out.
//!
//! The browser is opened on a file only the user can read (in a 0700 temporary folder) that
//! forwards to the URL, so the token never stands in another program's command line.

mod assets;
mod files;
mod http;
mod scene;

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use http::{Request, Response};
use std::collections::VecDeque;
use std::net::{Shutdown, TcpListener, TcpStream};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Most requests with the token computed at once (more get 503).
const MAX_WORKING: usize = 16;
/// Most connections still sending their request head; a new one past this drops the oldest
/// (a legitimate client sends its head at once, so the oldest is the slowest).
pub const MAX_PENDING: usize = 64;
/// Most connection threads alive at all (pending, answering, lingering); past it a new
/// connection is closed unanswered.
const MAX_THREADS: usize = 256;

/// Show the robot in 3-D in a web browser, with its dynamics.
#[derive(Args, Debug)]
#[command(
    after_help = "Starts a web server on 127.0.0.1 (never another interface) and prints its URL, with a\nper-run token, as the first line of standard output; opens it in the default browser unless\n--no-open. Ctrl-C stops it. The page draws the visual meshes (STL, OBJ, DAE; package:// found\nthrough ROS_PACKAGE_PATH, then upward from the URDF's folder; a mesh that cannot be found is\ndrawn as its collision shape or a box and listed under warnings), link frames, joint axes,\ncentres of mass, the support polygon of a floating base, a slider per coordinate, and urdyn's\nreadouts for the state: τ_g, M (heat map), energies, a frame's pose, Jacobian and\nmanipulability ellipsoid; it plays a passive simulation or an `urdyn simulate` CSV. Planar\nmodels: the plane and the closed-form equations (up to 6 coordinates).\n\nThe server answers GET /api/dynamics?token=T&q=Q[&qd=QD][&frame=F] with JSON (tau_g, M,\nkinetic_energy, potential_energy, …) for other tools. It serves only the page and the URDF's\nmeshes (STL, OBJ, DAE) and images, with the images and material libraries those meshes name\n(404 for anything else, `..` and symlinks out of the package folders included), refuses\nrequests without the token (403; the page loads the rest under /t/TOKEN/, no cookie), request\nheads over 16 KiB (431) or not received whole within 10 s (408), and request bodies (413);\nfiles up to 256 MiB; simulations up to 200000 steps; 16 requests computed at once (503\nbeyond), 64 connections waiting for their head (the oldest is dropped). The browser is opened\non a file only you can read that forwards to the URL, so the token is in no command line.\n\nExamples:\n  urdyn view robots/branched.urdf\n  urdyn view solo12.urdf --floating-base --port 8000 --no-open"
)]
pub struct ViewArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Port on 127.0.0.1 [default: a free port chosen by the system].
    #[arg(long)]
    pub port: Option<u16>,
    /// Do not open a browser; only print the URL.
    #[arg(long)]
    pub no_open: bool,
}

/// What every connection shares.
struct Viewer {
    model: urdyn::Model,
    /// The in-plane axes of a planar model (its manipulability uses the plane's rows).
    plane: Option<[nalgebra::Vector3<f64>; 2]>,
    files: files::Files,
    scene: Vec<u8>,
    token: String,
    /// `127.0.0.1:PORT` and `localhost:PORT`: the Host headers accepted (DNS rebinding).
    hosts: [String; 2],
    /// Requests with the token being answered.
    working: AtomicUsize,
    /// The private file the browser was opened on, removed once the page has loaded.
    opener_file: Mutex<Option<tempfile::TempDir>>,
}

/// The connections still sending their head, oldest first: (id, a handle to shut it).
#[derive(Default)]
struct Pending {
    next: AtomicU64,
    queue: Mutex<VecDeque<(u64, TcpStream)>>,
}

impl Pending {
    /// Registers `stream`, shutting the oldest pending connection when there are
    /// [`MAX_PENDING`]; its id.
    fn add(&self, stream: &TcpStream) -> u64 {
        let id = self.next.fetch_add(1, Ordering::Relaxed);
        let mut q = self.queue.lock().unwrap_or_else(|p| p.into_inner());
        while q.len() >= MAX_PENDING {
            if let Some((_, old)) = q.pop_front() {
                let _ = old.shutdown(Shutdown::Both);
            }
        }
        if let Ok(handle) = stream.try_clone() {
            q.push_back((id, handle));
        }
        id
    }

    fn done(&self, id: u64) {
        let mut q = self.queue.lock().unwrap_or_else(|p| p.into_inner());
        q.retain(|(i, _)| *i != id);
    }
}

/// A page that forwards to `url`, written into a new private folder (0700, the file 0600).
fn opener_page(url: &str) -> std::io::Result<(tempfile::TempDir, std::path::PathBuf)> {
    let dir = tempfile::Builder::new().prefix("urdyn-view-").tempdir()?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(dir.path(), std::fs::Permissions::from_mode(0o700))?;
    }
    let path = dir.path().join("open.html");
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create_new(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.mode(0o600);
    }
    use std::io::Write;
    let mut f = options.open(&path)?;
    // The URL is ours (digits and hex): nothing in it needs escaping in HTML or JS.
    write!(
        f,
        "<!doctype html><meta charset=\"utf-8\"><meta name=\"referrer\" content=\"no-referrer\">\
         <meta http-equiv=\"refresh\" content=\"0; url={url}\"><title>urdyn view</title>\
         <script>location.replace(\"{url}\")</script><a href=\"{url}\">urdyn view</a>\n"
    )?;
    Ok((dir, path))
}

pub fn run(args: &ViewArgs) -> Result<(), CliError> {
    let model = args.model.load_dynamics()?.model;
    crate::load::dense_data(&model)?;
    let text = urdyn::read_urdf_text(&args.model.urdf).map_err(|e| CliError::new(e.to_string()))?;
    let mut files = files::Files::default();
    let scene = scene::scene(&model, &args.model.urdf, &text, &mut files)?;
    let listener = TcpListener::bind(("127.0.0.1", args.port.unwrap_or(0))).map_err(|e| {
        CliError::new(format!(
            "cannot listen on 127.0.0.1:{}: {e}",
            args.port.unwrap_or(0)
        ))
        .hint("choose another --port, or leave it out for a free one")
    })?;
    let port = listener
        .local_addr()
        .map_err(|e| CliError::new(e.to_string()))?
        .port();
    let mut bytes = [0u8; 24];
    getrandom::fill(&mut bytes).map_err(|e| CliError::new(format!("no random token: {e}")))?;
    let token: String = bytes.iter().map(|b| format!("{b:02x}")).collect();
    let url = format!("http://127.0.0.1:{port}/?token={token}");
    // Ctrl-C (and SIGTERM) stop the server, even where the shell started it with SIGINT
    // ignored (a background job); the opener's private folder is removed. Installed before
    // the URL is printed: whoever reads the URL may signal at once.
    let opener_dir: Arc<Mutex<Option<std::path::PathBuf>>> = Arc::new(Mutex::new(None));
    let to_remove = opener_dir.clone();
    ctrlc::set_handler(move || {
        if let Some(d) = to_remove.lock().ok().and_then(|mut d| d.take()) {
            let _ = std::fs::remove_dir_all(d);
        }
        std::process::exit(0)
    })
    .map_err(|e| CliError::new(format!("cannot handle Ctrl-C: {e}")))?;
    crate::outln!("{url}");
    for w in scene["warnings"].as_array().into_iter().flatten() {
        crate::errln!("warning: {}", w.as_str().unwrap_or_default());
    }
    crate::errln!(
        "serving '{}' on 127.0.0.1:{port}; Ctrl-C stops",
        model.name()
    );
    let mut opened = None;
    if !args.no_open {
        match opener_page(&url) {
            Ok((dir, page)) => {
                *opener_dir.lock().unwrap_or_else(|p| p.into_inner()) =
                    Some(dir.path().to_path_buf());
                match opener::open(&page) {
                    Ok(()) => opened = Some(dir),
                    Err(e) => {
                        crate::errln!("warning: could not open a browser ({e}); open the URL above")
                    }
                }
            }
            Err(e) => crate::errln!(
                "warning: could not write the page that opens the browser ({e}); open the URL above"
            ),
        }
    }
    let viewer = Arc::new(Viewer {
        plane: scene::plane_axes(&model),
        model,
        files,
        scene: serde_json::to_vec(&scene)?,
        token,
        hosts: [format!("127.0.0.1:{port}"), format!("localhost:{port}")],
        working: AtomicUsize::new(0),
        opener_file: Mutex::new(opened),
    });
    let pending = Arc::new(Pending::default());
    let threads = Arc::new(AtomicUsize::new(0));
    for stream in listener.incoming() {
        let Ok(mut stream) = stream else { continue };
        if threads.load(Ordering::Acquire) >= MAX_THREADS {
            let _ = stream.shutdown(Shutdown::Both);
            continue;
        }
        let id = pending.add(&stream);
        threads.fetch_add(1, Ordering::AcqRel);
        let (viewer, pending, threads) = (viewer.clone(), pending.clone(), threads.clone());
        std::thread::spawn(move || {
            serve(&viewer, &pending, id, &mut stream);
            threads.fetch_sub(1, Ordering::AcqRel);
        });
    }
    Ok(())
}

fn serve(viewer: &Viewer, pending: &Pending, id: u64, stream: &mut TcpStream) {
    let request = http::read_request(stream);
    pending.done(id);
    let (response, head_only) = match request {
        Ok(req) => (route(viewer, &req), req.head_only),
        Err(r) => (r, false),
    };
    http::write_response(stream, response, head_only);
}

/// Equal in time independent of where they differ.
fn same(a: &str, b: &str) -> bool {
    a.len() == b.len()
        && a.bytes()
            .zip(b.bytes())
            .fold(0u8, |acc, (x, y)| acc | (x ^ y))
            == 0
}

fn route(viewer: &Viewer, req: &Request) -> Response {
    if !req
        .host
        .as_deref()
        .is_some_and(|h| viewer.hosts.iter().any(|x| x == h))
    {
        return Response::text(421, "unexpected Host header");
    }
    let (path, query) = req.target.split_once('?').unwrap_or((&req.target, ""));
    let query: Vec<(String, String)> = form_urlencoded::parse(query.as_bytes())
        .map(|(k, v)| (k.into_owned(), v.into_owned()))
        .collect();
    let by_query = query
        .iter()
        .any(|(k, v)| k == "token" && same(v, &viewer.token));
    // `/t/TOKEN/rest`: what the page loads, relative to its <base>.
    let (by_path, path) = match path
        .strip_prefix("/t/")
        .and_then(|rest| rest.split_once('/'))
    {
        Some((t, rest)) => (same(t, &viewer.token), &path[path.len() - rest.len() - 1..]),
        None => (false, path),
    };
    if !(by_query || by_path) {
        return Response::text(
            403,
            "this server needs the token printed by `urdyn view` (…/?token=…)",
        );
    }
    let _slot = match Slot::take(&viewer.working) {
        Some(s) => s,
        None => return Response::text(503, "busy: too many requests at once; try again"),
    };
    let api = |result: Result<serde_json::Value, String>| match result {
        Ok(v) => Response::json(200, &v),
        Err(e) => Response::json(400, &serde_json::json!({ "error": e })),
    };
    match path {
        "/" | "/index.html" => {
            // The page has loaded: the private file that opened it is no longer needed.
            if let Ok(mut f) = viewer.opener_file.lock() {
                f.take();
            }
            Response::new(
                200,
                "text/html; charset=utf-8",
                assets::index_with_base(&format!("/t/{}/", viewer.token)),
            )
        }
        "/api/model" => Response::new(200, "application/json", viewer.scene.clone()),
        "/api/dynamics" => {
            let mut data = urdyn::Data::dynamics(&viewer.model);
            api(scene::dynamics(
                &viewer.model,
                &mut data,
                viewer.plane,
                &query,
            ))
        }
        "/api/simulate" => {
            let mut data = urdyn::Data::dynamics(&viewer.model);
            api(scene::simulate(&viewer.model, &mut data, &query))
        }
        _ => {
            if let Some(name) = path.strip_prefix("/assets/")
                && let Some((mime, bytes)) = assets::get(name)
            {
                return Response::new(200, mime, bytes);
            }
            if let Some(rest) = path.strip_prefix("/files/")
                && let Some(path) = viewer.files.lookup(rest)
                && let Ok(file) = std::fs::File::open(&path)
                && let Ok(meta) = file.metadata()
            {
                return Response::file(mime_of(&path), file, meta.len());
            }
            Response::text(404, "not found")
        }
    }
}

/// One of the [`MAX_WORKING`] places of requests being computed, given back when dropped.
struct Slot<'a>(&'a AtomicUsize);

impl<'a> Slot<'a> {
    fn take(working: &'a AtomicUsize) -> Option<Slot<'a>> {
        working
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| {
                (n < MAX_WORKING).then_some(n + 1)
            })
            .ok()
            .map(|_| Slot(working))
    }
}

impl Drop for Slot<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

fn mime_of(path: &std::path::Path) -> &'static str {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => "image/png",
        Some("jpg" | "jpeg") => "image/jpeg",
        Some("gif") => "image/gif",
        Some("bmp") => "image/bmp",
        Some("dae") => "model/vnd.collada+xml",
        Some("obj" | "mtl") => "text/plain",
        _ => "application/octet-stream",
    }
}
