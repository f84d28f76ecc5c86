//! `urdyn view`'s server over raw TCP (so that nothing normalises the paths sent): the URL
//! line, the token, the files it serves and refuses, request limits, and `/api/dynamics`
//! against `urdyn dynamics`. The page itself is tested in a browser by
//! `tests/browser/test_viewer.py` (run by `.ci/run`).

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};

struct Server {
    child: Child,
    port: u16,
    token: String,
    stderr: std::process::ChildStderr,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start(urdf: &Path, flags: &[&str]) -> Server {
    let mut command = Command::new(env!("CARGO_BIN_EXE_urdyn"));
    command.arg("view").arg(urdf).args(flags).arg("--no-open");
    serving(command)
}

/// Spawns `command` (an `urdyn view`) and reads the URL from its first line of stdout.
fn serving(mut command: Command) -> Server {
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let line = line.trim();
    let rest = line
        .strip_prefix("http://127.0.0.1:")
        .unwrap_or_else(|| panic!("first line of stdout: {line:?}"));
    let (port, token) = rest.split_once("/?token=").unwrap();
    assert_eq!(token.len(), 48, "{token}");
    assert!(token.bytes().all(|b| b.is_ascii_hexdigit()));
    Server {
        port: port.parse().unwrap(),
        token: token.to_string(),
        stderr: child.stderr.take().unwrap(),
        child,
    }
}

/// Sends `head` as is; returns (status, headers, body).
fn raw(port: u16, head: &[u8]) -> (u16, String, Vec<u8>) {
    let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
    let _ = s.write_all(head);
    let mut out = Vec::new();
    let _ = s.read_to_end(&mut out);
    let split = out
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a response head");
    let head = String::from_utf8_lossy(&out[..split]).into_owned();
    let status = head[9..12].parse().unwrap();
    (status, head, out[split + 4..].to_vec())
}

fn get(s: &Server, target: &str) -> (u16, String, Vec<u8>) {
    raw(
        s.port,
        format!(
            "GET {target} HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nConnection: close\r\n\r\n",
            s.port
        )
        .as_bytes(),
    )
}

fn with_token(s: &Server, path: &str) -> String {
    let sep = if path.contains('?') { '&' } else { '?' };
    format!("{path}{sep}token={}", s.token)
}

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// A robot in a temporary folder: a mesh beside it, a symlink out of the folder, a missing
/// mesh, a box.
fn robot_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("robot/meshes")).unwrap();
    std::fs::write(d.join("secret.stl"), b"outside the robot's folder").unwrap();
    std::fs::write(
        d.join("robot/meshes/good.stl"),
        b"solid good\nendsolid good\n",
    )
    .unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(d.join("secret.stl"), d.join("robot/meshes/evil.stl")).unwrap();
    let link = |name: &str, mesh: &str| {
        format!(
            r#"<link name="{name}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
               <visual><geometry><mesh filename="{mesh}"/></geometry></visual>
               <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>"#
        )
    };
    let urdf = format!(
        r#"<robot name="r">{}{}{}
        <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><origin xyz="0 0 0.5"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/><origin xyz="0.3 0 0"/></joint></robot>"#,
        link("a", "meshes/good.stl"),
        link("b", "meshes/evil.stl"),
        link("c", "package://nowhere/missing.stl")
    );
    std::fs::write(d.join("robot/robot.urdf"), urdf).unwrap();
    dir
}

#[test]
fn without_the_token_every_request_is_refused() {
    let s = start(&root().join("robots/branched.urdf"), &[]);
    for target in [
        "/",
        "/index.html",
        "/api/model",
        "/api/dynamics",
        "/assets/app.js",
        "/files/0/x.stl",
        "/nothing",
    ] {
        assert_eq!(get(&s, target).0, 403, "{target}");
        assert_eq!(get(&s, &format!("{target}?token=0123")).0, 403, "{target}");
    }
    // The page sets no cookie (a browser would send it to every port of 127.0.0.1): it
    // loads everything below /t/TOKEN/, its <base>.
    let (status, head, body) = get(&s, &with_token(&s, "/"));
    assert_eq!(status, 200);
    assert!(!head.to_ascii_lowercase().contains("set-cookie"), "{head}");
    let page = String::from_utf8_lossy(&body);
    assert!(
        page.contains(&format!("<base href=\"/t/{}/\">", s.token)),
        "{page}"
    );
    assert!(page.contains("src=\"assets/app.js\"") && !page.contains("\"/assets/"));
    for target in ["assets/app.js", "api/model", "", "index.html"] {
        let (status, _, _) = get(&s, &format!("/t/{}/{target}", s.token));
        assert_eq!(status, 200, "{target}");
        let (status, _, _) = get(&s, &format!("/t/{}x/{target}", s.token));
        assert_eq!(status, 403, "{target}");
        let (status, _, _) = get(&s, &format!("/t/deadbeef/{target}"));
        assert_eq!(status, 403, "{target}");
    }
    // A cookie holding the token is no way in.
    let (status, _, _) = raw(
        s.port,
        format!(
            "GET /assets/app.js HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nCookie: urdyn_token_{}={}\r\n\r\n",
            s.port, s.port, s.token
        )
        .as_bytes(),
    );
    assert_eq!(status, 403);
}

/// Slow clients without the token (one byte every few seconds, never a whole head) lock
/// nobody out, even more of them than the server has threads: a request with the token is
/// answered at once, and a slow client is cut off
/// when its whole head has not come within 10 s.
#[test]
fn slow_clients_lock_nobody_out() {
    let s = start(&root().join("robots/planar_2r.urdf"), &[]);
    let mut slow: Vec<TcpStream> = (0..300)
        .map(|_| {
            let mut c = TcpStream::connect(("127.0.0.1", s.port)).unwrap();
            c.write_all(b"G").unwrap();
            c
        })
        .collect();
    std::thread::sleep(std::time::Duration::from_millis(300));
    for c in &mut slow {
        let _ = c.write_all(b"E");
    }
    let t0 = std::time::Instant::now();
    for _ in 0..5 {
        let (status, _, _) = get(&s, &with_token(&s, "/api/model"));
        assert_eq!(status, 200);
    }
    assert!(
        t0.elapsed() < std::time::Duration::from_secs(8),
        "{:?}",
        t0.elapsed()
    );
    // One that keeps sending a byte every 2 s is cut off at the 10 s deadline, not kept.
    let mut c = TcpStream::connect(("127.0.0.1", s.port)).unwrap();
    c.set_read_timeout(Some(std::time::Duration::from_millis(100)))
        .unwrap();
    let start = std::time::Instant::now();
    let mut answer = Vec::new();
    while start.elapsed() < std::time::Duration::from_secs(20) {
        if c.write_all(b"X").is_err() {
            break;
        }
        let mut buf = [0u8; 256];
        match c.read(&mut buf) {
            Ok(0) => break,
            Ok(n) => answer.extend_from_slice(&buf[..n]),
            Err(_) => std::thread::sleep(std::time::Duration::from_millis(1900)),
        }
    }
    let waited = start.elapsed();
    assert!(
        waited < std::time::Duration::from_secs(15),
        "a slow head was kept {waited:?}"
    );
    let answer = String::from_utf8_lossy(&answer);
    assert!(
        answer.is_empty() || answer.starts_with("HTTP/1.1 408"),
        "{answer}"
    );
}

#[test]
fn only_the_page_and_the_urdfs_meshes_are_served() {
    let dir = robot_dir();
    let mut s = start(&dir.path().join("robot/robot.urdf"), &[]);
    let (status, _, body) = get(&s, &with_token(&s, "/api/model"));
    assert_eq!(status, 200);
    let scene: serde_json::Value = serde_json::from_slice(&body).unwrap();
    let urls: Vec<&str> = scene["shapes"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|s| s["geometry"]["url"].as_str())
        .collect();
    assert_eq!(urls, ["/files/0/meshes/good.stl"]);
    let (status, _, body) = get(&s, &with_token(&s, urls[0]));
    assert_eq!(
        (status, body.as_slice()),
        (200, b"solid good\nendsolid good\n".as_slice())
    );
    // The symlink out of the folder and the missing package are warnings (panel and stderr).
    let warnings: Vec<&str> = scene["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap())
        .collect();
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert!(
        warnings[0].contains("link 'b'") && warnings[0].contains("leads out of its folder"),
        "{}",
        warnings[0]
    );
    assert!(
        warnings[1].contains("link 'c'") && warnings[1].contains("package 'nowhere'"),
        "{}",
        warnings[1]
    );
    for target in [
        "/../../etc/passwd",
        "/../secret.stl",
        "/%2e%2e/%2e%2e/etc/passwd",
        "/assets/../../../etc/passwd",
        "/assets/%2e%2e/%2e%2e/etc/passwd",
        "/assets/",
        "/files/0/../../secret.stl",
        "/files/0/%2e%2e/secret.stl",
        "/files/0/meshes/%2e%2e/%2e%2e/secret.stl",
        "/files/0/meshes%2f..%2f..%2fsecret.stl",
        "/files/0/meshes/evil.stl",
        "/files/0//etc/passwd",
        "/files/0/%2Fetc%2Fpasswd",
        "/files/0/robot.urdf",
        "/files/1/meshes/good.stl",
        "/files/-1/meshes/good.stl",
        "/etc/passwd",
        "//etc/passwd",
        &format!("/files/0/{}", dir.path().join("secret.stl").display()),
        "/files/0/meshes/good.stl%00",
    ] {
        let (status, _, body) = get(&s, &with_token(&s, target));
        assert_eq!(status, 404, "{target}: {}", String::from_utf8_lossy(&body));
    }
    // Absolute-form and asterisk targets are not paths of this server either.
    let (status, _, _) = get(&s, &with_token(&s, "http://127.0.0.1/etc/passwd"));
    assert_eq!(status, 404);
    drop(std::mem::replace(&mut s.child, Command::new("true").spawn().unwrap()).kill());
    let mut err = String::new();
    let _ = s.stderr.read_to_string(&mut err);
    assert!(err.contains("warning: visual mesh of link 'b'"), "{err}");
}

#[test]
fn requests_are_bounded_and_only_get_is_served() {
    let s = start(&root().join("robots/planar_2r.urdf"), &[]);
    let host = format!("Host: 127.0.0.1:{}", s.port);
    let t = with_token(&s, "/api/model");
    let (status, _, _) = raw(
        s.port,
        format!("POST {t} HTTP/1.1\r\n{host}\r\nContent-Length: 0\r\n\r\n").as_bytes(),
    );
    assert_eq!(status, 405);
    let (status, _, _) = raw(
        s.port,
        format!("GET {t} HTTP/1.1\r\n{host}\r\nContent-Length: 5\r\n\r\nhello").as_bytes(),
    );
    assert_eq!(status, 413);
    let (status, _, _) = raw(
        s.port,
        format!("GET {t} HTTP/1.1\r\n{host}\r\nTransfer-Encoding: chunked\r\n\r\n").as_bytes(),
    );
    assert_eq!(status, 413);
    let long = format!(
        "GET {t}&x={} HTTP/1.1\r\n{host}\r\n\r\n",
        "a".repeat(20_000)
    );
    assert_eq!(raw(s.port, long.as_bytes()).0, 431);
    // Headers past 16 KiB, the client still sending: the whole request goes out (no reset
    // while sending, which makes clients give up before reading) and the 431 arrives.
    for size in [17_000, 100_000, 600_000] {
        let huge = format!(
            "GET {t} HTTP/1.1\r\n{host}\r\nX-Big: {}\r\n\r\n",
            "b".repeat(size)
        );
        let mut c = TcpStream::connect(("127.0.0.1", s.port)).unwrap();
        for chunk in huge.as_bytes().chunks(4096) {
            c.write_all(chunk)
                .unwrap_or_else(|e| panic!("{size}: sending the request failed: {e}"));
        }
        let mut out = Vec::new();
        c.read_to_end(&mut out)
            .unwrap_or_else(|e| panic!("{size}: reading the answer failed: {e}"));
        assert!(
            out.starts_with(b"HTTP/1.1 431 "),
            "{size}: {}",
            String::from_utf8_lossy(&out)
        );
    }
    let many: String = (0..100).map(|k| format!("X-{k}: 1\r\n")).collect();
    assert_eq!(
        raw(
            s.port,
            format!("GET {t} HTTP/1.1\r\n{host}\r\n{many}\r\n").as_bytes()
        )
        .0,
        431
    );
    // Another Host (DNS rebinding) is refused even with the token.
    let (status, _, _) = raw(
        s.port,
        format!("GET {t} HTTP/1.1\r\nHost: evil.example:{}\r\n\r\n", s.port).as_bytes(),
    );
    assert_eq!(status, 421);
    assert_eq!(raw(s.port, b"garbage\r\n\r\n").0, 400);
    // HEAD: the head only.
    let (status, head, body) = raw(
        s.port,
        format!("HEAD {t} HTTP/1.1\r\n{host}\r\n\r\n").as_bytes(),
    );
    assert_eq!(status, 200);
    assert!(body.is_empty() && head.contains("Content-Length: "));
}

fn dynamics_json(urdf: &Path, flags: &[&str], q: &str) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .arg("dynamics")
        .arg(urdf)
        .args(flags)
        .args(["--q", q, "--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn api_dynamics_gives_what_urdyn_dynamics_gives() {
    let urdf = root().join("robots/branched.urdf");
    let s = start(&urdf, &["--floating-base"]);
    let (_, _, body) = get(&s, &with_token(&s, "/api/model"));
    let scene: serde_json::Value = serde_json::from_slice(&body).unwrap();
    let nq = scene["nq"].as_u64().unwrap() as usize;
    // A state with a unit quaternion for the base and every joint moved.
    let mut q: Vec<f64> = (0..nq).map(|k| 0.1 + 0.07 * k as f64).collect();
    q[3..7].copy_from_slice(&[0.1, -0.2, 0.3, (1.0f64 - 0.14).sqrt()]);
    let qs = q
        .iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(",");
    let (status, _, body) = get(
        &s,
        &with_token(
            &s,
            &format!(
                "/api/dynamics?q={qs}&frame={}",
                scene["default_frame"].as_str().unwrap()
            ),
        ),
    );
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
    let api: serde_json::Value = serde_json::from_slice(&body).unwrap();
    let cli = dynamics_json(&urdf, &["--floating-base"], &qs);
    let close = |a: &serde_json::Value, b: &serde_json::Value| {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{a} vs {b}");
    };
    for (a, b) in api["tau_g"]
        .as_array()
        .unwrap()
        .iter()
        .zip(cli["g"].as_array().unwrap())
    {
        close(a, b);
    }
    for (ra, rb) in api["M"]
        .as_array()
        .unwrap()
        .iter()
        .zip(cli["M"].as_array().unwrap())
    {
        for (a, b) in ra.as_array().unwrap().iter().zip(rb.as_array().unwrap()) {
            close(a, b);
        }
    }
    assert_eq!(
        api["tau_g"].as_array().unwrap().len(),
        cli["g"].as_array().unwrap().len()
    );
    // The energies: T = ½ q̇ᵀ M q̇ at q̇ = 0 is 0; V is finite and the JSON has every key.
    for key in [
        "kinetic_energy",
        "potential_energy",
        "total_energy",
        "links",
        "bodies",
        "com",
        "frame",
        "support_polygon",
        "skeleton",
    ] {
        assert!(api.get(key).is_some(), "{key}");
    }
    assert!(!api["support_polygon"].as_array().unwrap().is_empty());
    // Bad states: a 400 naming the field.
    for (query, needle) in [
        ("q=1,2", "q has 2 values"),
        ("q=a", "q: 'a' is not a number"),
        (&format!("q={qs}&qd=1"), "qd has 1 values"),
        (&format!("q={qs}&frame=nope"), "unknown frame 'nope'"),
    ] {
        let (status, _, body) = get(&s, &with_token(&s, &format!("/api/dynamics?{query}")));
        let text = String::from_utf8_lossy(&body);
        assert_eq!(status, 400, "{query}: {text}");
        assert!(text.contains(needle), "{query}: {text}");
    }
}

#[test]
fn api_simulate_conserves_energy_and_refuses_long_runs() {
    let urdf = root().join("robots/planar_2r.urdf");
    let s = start(&urdf, &[]);
    let (status, _, body) = get(
        &s,
        &with_token(&s, "/api/simulate?q=1,0.5&qd=0,0&duration=1&dt=0.001"),
    );
    assert_eq!(status, 200);
    let r: serde_json::Value = serde_json::from_slice(&body).unwrap();
    let total: Vec<f64> = r["total"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(total.len(), 1001);
    let drift = total
        .iter()
        .map(|e| (e - total[0]).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-6, "passive RK4 energy drift {drift}");
    // It moved (gravity): the last q differs from the first.
    assert_ne!(r["q"][0], r["q"][1000]);
    let (status, _, body) = get(&s, &with_token(&s, "/api/simulate?duration=1000&dt=0.001"));
    assert_eq!(status, 400);
    assert!(String::from_utf8_lossy(&body).contains("more than the viewer's limit of 200000"));
}

#[test]
fn a_port_in_use_is_a_clear_error() {
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port().to_string();
    let out = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args(["view", "--no-open", "--port", &port])
        .arg(root().join("robots/planar_2r.urdf"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!("cannot listen on 127.0.0.1:{port}")),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

#[cfg(unix)]
#[test]
fn ctrl_c_stops_the_server() {
    let mut s = start(&root().join("robots/planar_2r.urdf"), &[]);
    let pid = s.child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .unwrap()
            .success()
    );
    let status = s.child.wait().unwrap();
    assert_eq!(status.code(), Some(0));
}

/// The README's `urdyn view` command, verbatim (no browser on the PATH here: it says so on
/// standard error and serves anyway).
#[test]
fn the_readme_command_serves_the_shipped_robot() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let section = &readme[readme
        .find("### See it: `urdyn view`")
        .expect("the README's viewer section")..];
    let block = &section[section.find("```sh\n").unwrap() + 6..];
    let command = block[..block.find("```").unwrap()].trim();
    let args = command
        .strip_prefix("cargo run --release -p urdyn-cli -- ")
        .unwrap_or_else(|| panic!("{command}"));
    let empty = tempfile::tempdir().unwrap();
    let mut command = Command::new(env!("CARGO_BIN_EXE_urdyn"));
    command
        .args(args.split_whitespace())
        .current_dir(root())
        .env("PATH", empty.path())
        .env_remove("BROWSER");
    let s = serving(command);
    let (status, _, body) = get(&s, &with_token(&s, "/api/model"));
    assert_eq!(status, 200);
    let scene: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(scene["robot"], "branched");
}

/// Without `--no-open` the browser is started on a file only the user can read, never on
/// the URL: the token stands in no other program's command line (`ps` shows those). The
/// file goes once the page has loaded.
#[cfg(unix)]
#[test]
fn the_browser_gets_a_private_file_not_the_token() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let seen = dir.path().join("argv");
    let fake = bin.join("xdg-open");
    std::fs::write(
        &fake,
        format!(
            "#!/bin/sh\nprintf '%s\\n' \"$@\" > '{}.tmp'\nmv '{0}.tmp' '{0}'\n",
            seen.display()
        ),
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut command = Command::new(env!("CARGO_BIN_EXE_urdyn"));
    command
        .arg("view")
        .arg(root().join("robots/planar_2r.urdf"))
        .env("PATH", path)
        .env_remove("BROWSER");
    let s = serving(command);
    let start = std::time::Instant::now();
    while !seen.exists() && start.elapsed() < std::time::Duration::from_secs(20) {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let argv = std::fs::read_to_string(&seen).expect("xdg-open was run");
    assert!(
        !argv.contains(&s.token),
        "the token is in xdg-open's argv: {argv}"
    );
    let page = Path::new(argv.trim());
    let meta = std::fs::metadata(page).unwrap();
    assert_eq!(
        meta.permissions().mode() & 0o777,
        0o600,
        "{}",
        page.display()
    );
    let folder = std::fs::metadata(page.parent().unwrap()).unwrap();
    assert_eq!(folder.permissions().mode() & 0o777, 0o700);
    let html = std::fs::read_to_string(page).unwrap();
    assert!(
        html.contains(&format!("http://127.0.0.1:{}/?token={}", s.port, s.token)),
        "{html}"
    );
    // The page loads: the file is no longer needed, and is gone.
    assert_eq!(get(&s, &with_token(&s, "/")).0, 200);
    assert!(!page.exists());
}

/// A URDF naming any file as a mesh gets it served only when it is a mesh or an image, and
/// an image beside the meshes only when a served mesh refers to it.
#[test]
fn only_meshes_and_the_images_they_use_are_served() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("robot/meshes")).unwrap();
    std::fs::write(d.join("robot/notes.txt"), b"private notes").unwrap();
    std::fs::write(d.join("robot/meshes/used.png"), b"png").unwrap();
    std::fs::write(d.join("robot/meshes/photo.jpg"), b"someone's photo").unwrap();
    std::fs::write(
        d.join("robot/meshes/part.dae"),
        "<COLLADA><library_images><image id=\"i\"><init_from>used.png</init_from></image></library_images></COLLADA>",
    )
    .unwrap();
    let urdf = format!(
        r#"<robot name="r"><link name="a"><visual><geometry><mesh filename="meshes/part.dae"/></geometry></visual></link>
        <link name="b"><visual><geometry><mesh filename="file://{}"/></geometry></visual></link>
        <link name="c"><visual><geometry><mesh filename="notes.txt"/></geometry></visual></link>
        <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint></robot>"#,
        d.join("robot/notes.txt").display()
    );
    std::fs::write(d.join("robot/robot.urdf"), urdf).unwrap();
    let s = start(&d.join("robot/robot.urdf"), &[]);
    assert_eq!(get(&s, &with_token(&s, "/files/0/meshes/part.dae")).0, 200);
    assert_eq!(get(&s, &with_token(&s, "/files/0/meshes/used.png")).0, 200);
    for target in [
        "/files/0/meshes/photo.jpg",
        "/files/0/notes.txt",
        "/files/1/notes.txt",
    ] {
        assert_eq!(get(&s, &with_token(&s, target)).0, 404, "{target}");
    }
    let (_, _, body) = get(&s, &with_token(&s, "/api/model"));
    let scene: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert!(
        scene.to_string().contains("notes.txt"),
        "warned about: {scene}"
    );
}
