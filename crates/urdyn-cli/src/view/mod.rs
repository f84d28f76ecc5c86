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
//! Every request needs the run's token (`?token=…`, or the cookie the page's first load
//! sets); without it 403. Requests are bounded ([`http`]): heads up to 16 KiB, no bodies.

mod assets;
mod files;
mod http;
mod scene;

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use http::{Request, Response};
use std::net::{TcpListener, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Most connections handled at once (more wait in the listen queue).
const MAX_CONNECTIONS: usize = 16;

/// Show the robot in 3-D in a web browser, with its dynamics.
#[derive(Args, Debug)]
#[command(
    after_help = "Starts a web server on 127.0.0.1 (never another interface) and prints its URL, with a\nper-run token, as the first line of standard output; opens it in the default browser unless\n--no-open. Ctrl-C stops it. The page draws the visual meshes (STL, OBJ, DAE; package:// found\nthrough ROS_PACKAGE_PATH, then upward from the URDF's folder; a mesh that cannot be found is\ndrawn as its collision shape or a box and listed under warnings), link frames, joint axes,\ncentres of mass, the support polygon of a floating base, a slider per coordinate, and urdyn's\nreadouts for the state: τ_g, M (heat map), energies, a frame's pose, Jacobian and\nmanipulability ellipsoid; it plays a passive simulation or an `urdyn simulate` CSV. Planar\nmodels: the plane and the closed-form equations (up to 6 coordinates).\n\nThe server answers GET /api/dynamics?token=T&q=Q[&qd=QD][&frame=F] with JSON (tau_g, M,\nkinetic_energy, potential_energy, …) for other tools. It serves only the page and the URDF's\nmeshes and textures (404 for anything else, `..` and symlinks out of the package folders\nincluded), refuses requests without the token (403), request heads over 16 KiB (431) and\nrequest bodies (413); files up to 256 MiB; simulations up to 200000 steps.\n\nExamples:\n  urdyn view robots/branched.urdf\n  urdyn view solo12.urdf --floating-base --port 8000 --no-open"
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
    /// The cookie holding the token: named by port, since cookies are per host, not port.
    cookie: String,
    /// `127.0.0.1:PORT` and `localhost:PORT`: the Host headers accepted (DNS rebinding).
    hosts: [String; 2],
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
    // ignored (a background job); nothing is left to clean up. Installed before the URL is
    // printed: whoever reads the URL may signal at once.
    ctrlc::set_handler(|| std::process::exit(0))
        .map_err(|e| CliError::new(format!("cannot handle Ctrl-C: {e}")))?;
    crate::outln!("{url}");
    for w in scene["warnings"].as_array().into_iter().flatten() {
        crate::errln!("warning: {}", w.as_str().unwrap_or_default());
    }
    crate::errln!(
        "serving '{}' on 127.0.0.1:{port}; Ctrl-C stops",
        model.name()
    );
    if !args.no_open
        && let Err(e) = opener::open(&url)
    {
        crate::errln!("warning: could not open a browser ({e}); open the URL above");
    }
    let viewer = Arc::new(Viewer {
        plane: scene::plane_axes(&model),
        model,
        files,
        scene: serde_json::to_vec(&scene)?,
        token,
        cookie: format!("urdyn_token_{port}"),
        hosts: [format!("127.0.0.1:{port}"), format!("localhost:{port}")],
    });
    let active = Arc::new(AtomicUsize::new(0));
    for stream in listener.incoming() {
        let Ok(mut stream) = stream else { continue };
        if active.load(Ordering::Acquire) >= MAX_CONNECTIONS {
            http::write_response(&mut stream, Response::text(503, "busy"), false);
            continue;
        }
        active.fetch_add(1, Ordering::AcqRel);
        let (viewer, active) = (viewer.clone(), active.clone());
        std::thread::spawn(move || {
            serve(&viewer, &mut stream);
            active.fetch_sub(1, Ordering::AcqRel);
        });
    }
    Ok(())
}

fn serve(viewer: &Viewer, stream: &mut TcpStream) {
    let (response, head_only) = match http::read_request(stream) {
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
    let by_cookie = req.cookie.as_deref().is_some_and(|c| {
        c.split(';').any(|kv| {
            kv.trim()
                .strip_prefix(viewer.cookie.as_str())
                .and_then(|v| v.strip_prefix('='))
                .is_some_and(|v| same(v, &viewer.token))
        })
    });
    if !(by_query || by_cookie) {
        return Response::text(
            403,
            "this server needs the token printed by `urdyn view` (…/?token=…)",
        );
    }
    let api = |result: Result<serde_json::Value, String>| match result {
        Ok(v) => Response::json(200, &v),
        Err(e) => Response::json(400, &serde_json::json!({ "error": e })),
    };
    match path {
        "/" | "/index.html" => {
            let mut r = Response::new(200, "text/html; charset=utf-8", assets::index());
            r.headers.push((
                "Set-Cookie",
                format!(
                    "{}={}; Path=/; HttpOnly; SameSite=Strict",
                    viewer.cookie, viewer.token
                ),
            ));
            r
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
