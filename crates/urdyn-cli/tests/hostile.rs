//! Hostile and extreme input, one test per class: the outcome is an error with exit status 2
//! (or a correct result), never a panic (101), an abort (134), a hang, a non-finite number with
//! exit status 0, or a clobbered file.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn robot(name: &str) -> String {
    format!("{}/../../robots/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn urdyn(args: &[&str]) -> (i32, String, String) {
    urdyn_in(args, None)
}

/// Runs the binary under `timeout 300`: a hang shows as exit status 124 (a failed
/// assertion on the exit status), never as a hung test run.
fn urdyn_in(args: &[&str], stdin: Option<&[u8]>) -> (i32, String, String) {
    let mut child = Command::new("timeout")
        .arg("300")
        .arg(env!("CARGO_BIN_EXE_urdyn"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    if let Some(s) = stdin {
        // The program may exit (refusing its arguments) before reading: ignore a broken pipe.
        let _ = input.write_all(s);
    }
    drop(input);
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("urdyn-hostile-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

/// Exit status 2 with one `error:` line that contains `needle`.
fn refused(args: &[&str], needle: &str) {
    let (code, out, err) = urdyn(args);
    assert_eq!(code, 2, "{args:?}: exit {code}\n{out}\n{err}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    assert_eq!(err.matches("error:").count(), 1, "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected '{needle}' in {err}"
    );
}

const STATES: &str = r#"{"states": [{"q": [0.1, 0.2]}]}"#;

#[cfg(unix)]
#[test]
fn outputs_keep_links_modes_and_devices_and_leave_no_temporary() {
    use std::os::unix::fs::{FileTypeExt, PermissionsExt};
    let d = scratch("outputs");
    let states = write(&d, "states.json", STATES);
    // A symlink stays a symlink; its target gets the result and keeps mode 0600.
    let target = d.join("target.json");
    std::fs::write(&target, "old").unwrap();
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
    let link = d.join("link.json");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let (code, _, err) = urdyn(&[
        "eval",
        &robot("planar_2r.urdf"),
        "--input",
        &states,
        "-o",
        link.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let text = std::fs::read_to_string(&target).unwrap();
    assert!(text.starts_with("{\"robot\":\"planar_2r\""), "{text}");
    let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600);
    // A replaced regular file keeps its mode too.
    let plain = d.join("plain.svg");
    std::fs::write(&plain, "old").unwrap();
    std::fs::set_permissions(&plain, std::fs::Permissions::from_mode(0o640)).unwrap();
    let (code, _, _) = urdyn(&[
        "draw",
        &robot("planar_2r.urdf"),
        "-o",
        plain.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert_eq!(
        std::fs::metadata(&plain).unwrap().permissions().mode() & 0o777,
        0o640
    );
    // A hard link keeps sharing its data.
    let other = d.join("other.svg");
    std::fs::hard_link(&plain, &other).unwrap();
    let (code, _, _) = urdyn(&[
        "draw",
        &robot("planar_3r.urdf"),
        "-o",
        other.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert_eq!(
        std::fs::read(&plain).unwrap(),
        std::fs::read(&other).unwrap()
    );
    // A device is written through and stays a device: /dev/full fails cleanly, /dev/null works.
    refused(
        &["draw", &robot("planar_2r.urdf"), "-o", "/dev/full"],
        "No space left",
    );
    assert!(
        std::fs::metadata("/dev/full")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    let (code, _, _) = urdyn(&["draw", &robot("planar_2r.urdf"), "-o", "/dev/null"]);
    assert_eq!(code, 0);
    // A directory is refused; nothing is left behind anywhere.
    refused(
        &["draw", &robot("planar_2r.urdf"), "-o", d.to_str().unwrap()],
        "is a directory",
    );
    refused(
        &[
            "simulate",
            &robot("planar_2r.urdf"),
            "--duration",
            "1",
            "--dt",
            "0.1",
            "--plot",
            d.join("missing/x.svg").to_str().unwrap(),
        ],
        "does not exist",
    );
    let left: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("tmp"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn an_output_that_is_an_input_is_refused_and_untouched() {
    let d = scratch("same");
    let urdf = d.join("arm.urdf");
    std::fs::copy(robot("planar_2r.urdf"), &urdf).unwrap();
    let urdf = urdf.to_string_lossy().into_owned();
    let states = write(&d, "states.json", STATES);
    let before = (
        std::fs::read(&urdf).unwrap(),
        std::fs::read(&states).unwrap(),
    );
    refused(
        &["eval", &urdf, "--input", &states, "-o", &urdf],
        "same file as the URDF",
    );
    refused(
        &["eval", &urdf, "--input", &states, "-o", &states],
        "same file as --input",
    );
    // The same file under another name.
    let alias = format!("{}/./states.json", d.display());
    refused(
        &["eval", &urdf, "--input", &states, "-o", &alias],
        "same file as --input",
    );
    refused(
        &[
            "simulate",
            &urdf,
            "--duration",
            "1",
            "--dt",
            "0.1",
            "-o",
            &format!("{}/t.csv", d.display()),
            "--plot",
            &format!("{}/t.csv", d.display()),
        ],
        "same file",
    );
    refused(&["draw", &urdf, "-o", &urdf], "same file as the URDF");
    assert_eq!(
        before,
        (
            std::fs::read(&urdf).unwrap(),
            std::fs::read(&states).unwrap()
        )
    );
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn deep_wide_and_attribute_bombs_are_refused_quickly() {
    let d = scratch("xml");
    let inertial = r#"<mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>"#;
    let deep = format!(
        r#"<robot name="r"><link name="a"><inertial>{inertial}{}{}</inertial></link></robot>"#,
        "<x>".repeat(30_000),
        "</x>".repeat(30_000)
    );
    let deep = write(&d, "deep.urdf", &deep);
    let wide = format!(
        r#"<robot name="r"><link name="a"><inertial>{inertial}{}</inertial></link></robot>"#,
        "<x/>".repeat(4_300_000)
    );
    let wide = write(&d, "wide.urdf", &wide);
    let attrs: String = (0..200_000).map(|i| format!(" a{i}=\"1\"")).collect();
    let attrs = write(
        &d,
        "attrs.urdf",
        &format!("<robot name=\"r\"><link name=\"a\"{attrs}/></robot>"),
    );
    refused(&["inspect", &deep], "nesting too deep");
    refused(&["inspect", &wide], "too large");
    refused(&["inspect", &attrs], "more than 1024 attributes");
    // Junk inside <inertial> that is neither deep nor huge is ignored, as urdfdom does.
    let junk = format!(
        r#"<robot name="r"><link name="a"/><link name="b"><inertial>{inertial}{}</inertial></link><joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><axis xyz="1 0 0"/></joint></robot>"#,
        "<x><y/></x>".repeat(1000)
    );
    let junk = write(&d, "junk.urdf", &junk);
    let (code, out, err) = urdyn(&["inspect", &junk]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("further <axis>"), "{out}");
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn files_urdfdom_accepts_load() {
    let d = scratch("compat");
    let ws = write(
        &d,
        "ws.urdf",
        "  \n<?xml version=\"1.0\"?>\n<robot name=\"r\"><link name=\"a\"/></robot>\n",
    );
    let (code, _, err) = urdyn(&["inspect", &ws]);
    assert_eq!(code, 0, "{err}");
    let ghost = write(
        &d,
        "ghost.urdf",
        r#"<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="continuous"><parent link="a"/><child link="b"/><mimic joint="ghost"/></joint></robot>"#,
    );
    let (code, out, err) = urdyn(&["inspect", &ghost]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("nq = 1") && out.contains("independent joint"),
        "{out}"
    );
    let latin1 = d.join("latin1.urdf");
    let mut bytes = b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><robot name=\"r".to_vec();
    bytes.push(0xE9); // é in Latin-1
    bytes.extend_from_slice(b"\"><link name=\"a\"/></robot>");
    std::fs::write(&latin1, bytes).unwrap();
    let (code, out, err) = urdyn(&["inspect", latin1.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("robot 'ré'") && out.contains("ISO-8859-1"),
        "{out}"
    );
    let utf16 = d.join("utf16.urdf");
    let mut bytes = vec![0xFF, 0xFE];
    for u in "<robot name=\"r16\"><link name=\"a\"/></robot>".encode_utf16() {
        bytes.extend_from_slice(&u.to_le_bytes());
    }
    std::fs::write(&utf16, bytes).unwrap();
    let (code, out, err) = urdyn(&["inspect", utf16.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("robot 'r16'") && out.contains("UTF-16"),
        "{out}"
    );
    let binary = d.join("binary.urdf");
    std::fs::write(&binary, [0x3c, 0x00, 0xff, 0x00]).unwrap();
    refused(&["inspect", binary.to_str().unwrap()], "binary data");
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn overflow_is_refused_never_a_non_finite_result() {
    let d = scratch("overflow");
    // Mimic multipliers whose product overflows along a chain.
    let mut s = String::from(r#"<robot name="m"><link name="l0"/>"#);
    for i in 1..=400 {
        s += &format!(
            r#"<link name="l{i}"/><joint name="j{i}" type="continuous"><parent link="l{}"/><child link="l{i}"/><axis xyz="0 0 1"/>"#,
            i - 1
        );
        if i > 1 {
            s += &format!(r#"<mimic joint="j{}" multiplier="10"/>"#, i - 1);
        }
        s += "</joint>";
    }
    s += "</robot>";
    let mimic = write(&d, "mimic.urdf", &s);
    refused(&["inspect", &mimic], "overflows");
    // Origins of 1e155 m merged through fixed joints: the merged inertia overflows.
    let far = write(
        &d,
        "far.urdf",
        r#"<robot name="f"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link><link name="c"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
        <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
        <joint name="w" type="fixed"><parent link="b"/><child link="c"/><origin xyz="1e155 1e155 0"/></joint></robot>"#,
    );
    refused(&["inspect", &far], "overflows");
    // q and gravity near the limits of f64: an error, not inf with exit 0.
    refused(
        &[
            "dynamics",
            &robot("planar_2r.urdf"),
            "--q",
            "0.1,0.2",
            "--qd",
            "1e200,1e200",
        ],
        "not finite",
    );
    refused(
        &[
            "dynamics",
            &robot("planar_2r.urdf"),
            "--gravity",
            "0,0,-1e308",
            "--qd",
            "1e10,0",
        ],
        "not finite",
    );
    let (code, out, err) = urdyn_in(
        &["eval", &robot("planar_2r.urdf"), "--input", "-"],
        Some(br#"{"states": [{"q": [0, 0], "qd": [1e200, 1e200]}]}"#),
    );
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("state 0") && err.contains("not finite"),
        "{err}"
    );
    assert!(!out.contains("null"), "{out}");
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn tau_files_keep_their_first_row_and_time_stamps() {
    let d = scratch("tau");
    let csv = d.join("traj.csv").to_string_lossy().into_owned();
    let sim = |tau: &str| {
        let file = write(&d, "tau.csv", tau);
        let (code, _, err) = urdyn(&[
            "simulate",
            &robot("planar_2r.urdf"),
            "--gravity",
            "0,0,0",
            "--tau-file",
            &file,
            "--duration",
            "1",
            "--dt",
            "0.25",
            "-o",
            &csv,
        ]);
        assert_eq!(code, 0, "{err}");
        std::fs::read_to_string(&csv).unwrap()
    };
    // A first row with exponents is data, not a header: it moves the arm from t = 0.
    let moved = sim("0,1e-3,2e-3\n");
    assert_ne!(
        moved.lines().nth(2).unwrap().split(',').nth(1).unwrap(),
        "0",
        "{moved}"
    );
    // A header (no numeric field) is skipped; before the first time stamp the torque is 0.
    let late = sim("t,tau1,tau2\n0.5,1,1\n");
    let row = |text: &str, k: usize| text.lines().nth(k + 1).unwrap().to_string();
    assert_eq!(row(&late, 2), "0.5,0,0,0,0,0,0,0", "{late}");
    assert_ne!(row(&late, 3).split(',').nth(1).unwrap(), "0", "{late}");
    // A typo in a data row is an error, not a header.
    let file = write(&d, "bad.csv", "0,1e-3,2x\n");
    refused(
        &[
            "simulate",
            &robot("planar_2r.urdf"),
            "--tau-file",
            &file,
            "--duration",
            "1",
            "--dt",
            "0.5",
        ],
        "not a number",
    );
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn eval_streams_many_states() {
    let n = 200_000;
    let state = |i: usize| {
        if i == 150_000 {
            r#"{"q": [1.5]}"#.to_string()
        } else {
            format!(r#"{{"q": [{}, 0.5]}}"#, i as f64 * 1e-5)
        }
    };
    let body = |bad: bool| {
        let mut input = String::from(r#"{"quantities": ["M", "tau"], "states": ["#);
        for i in 0..n {
            if i > 0 {
                input.push(',');
            }
            input += &if bad || i != 150_000 {
                state(i)
            } else {
                format!(r#"{{"q": [{}, 0.5]}}"#, i as f64 * 1e-5)
            };
        }
        input + "]}"
    };
    let input = body(false);

    let d = scratch("stream");
    let states = write(&d, "states.json", &input);
    let out = d.join("out.json");
    // Under a 1 GiB address-space limit (1e5 states took 6.4 GB when held in memory).
    let cmd = format!(
        "ulimit -v 1048576; exec '{}' eval '{}' --input '{}' -o '{}' --threads 2",
        env!("CARGO_BIN_EXE_urdyn"),
        robot("planar_2r.urdf"),
        states,
        out.display()
    );
    let o = Command::new("sh").arg("-c").arg(&cmd).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("states/s"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), n);
    assert_eq!(
        states[n - 1]["q"][0].as_f64().unwrap(),
        (n - 1) as f64 * 1e-5
    );
    // A bad state far down is reported before anything is written.
    let bad = write(&d, "bad.json", &body(true));
    let out2 = d.join("out2.json");
    refused(
        &[
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            &bad,
            "-o",
            out2.to_str().unwrap(),
        ],
        "state 150000: 'q' has 1 values",
    );
    assert!(!out2.exists());
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn large_trees_get_what_they_need_or_a_clear_error() {
    let d = scratch("large");
    let n = 20_000;
    let mut s = String::from(r#"<robot name="c"><link name="l0"/>"#);
    for i in 1..=n {
        s += &format!(
            r#"<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link><joint name="j{i}" type="continuous"><parent link="l{}"/><child link="l{i}"/><origin xyz="0.01 0 0"/><axis xyz="0 0 1"/></joint>"#,
            i - 1
        );
    }
    s += "</robot>";
    let chain = write(&d, "chain.urdf", &s);
    // fk of one frame: no nv×nv matrix (20 000² × 8 B = 3.2 GB each) is allocated.
    let cmd = format!(
        "ulimit -v 2097152; exec '{}' fk '{chain}' --frame l{n}",
        env!("CARGO_BIN_EXE_urdyn")
    );
    let o = Command::new("sh").arg("-c").arg(&cmd).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    refused(&["dynamics", &chain], "limited to nv ≤ 5000");
    // inspect's tree listing is linear in the depth.
    let (code, out, _) = urdyn(&["inspect", &chain]);
    assert_eq!(code, 0);
    assert!(out.len() < 200 * n, "{} bytes", out.len());
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn closed_stdout_and_full_disk_exit_2() {
    let cmds: Vec<Vec<String>> = vec![
        vec!["inspect".into(), robot("branched.urdf")],
        vec!["check".into(), robot("branched.urdf")],
        vec!["dynamics".into(), robot("planar_3r.urdf")],
        vec!["fk".into(), robot("planar_3r.urdf")],
        vec![
            "jacobian".into(),
            robot("planar_3r.urdf"),
            "--frame".into(),
            "tool".into(),
        ],
        vec!["derive".into(), robot("planar_3r.urdf")],
        vec![
            "compare".into(),
            robot("planar_3r.urdf"),
            "--states".into(),
            "3".into(),
        ],
        vec![
            "bench".into(),
            robot("planar_2r.urdf"),
            "--batches".into(),
            "1".into(),
            "--batch-ms".into(),
            "1".into(),
        ],
    ];
    for c in &cmds {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_urdyn"))
            .args(c)
            .stdout(full)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{c:?} > /dev/full: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        // A pipe whose reader is gone before the first write (`| head -0`): a quiet exit 2,
        // never a panic.
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let o = Command::new(env!("CARGO_BIN_EXE_urdyn"))
            .args(c)
            .stdout(writer)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{c:?} | head -0");
        assert!(
            !String::from_utf8_lossy(&o.stderr).contains("panicked"),
            "{c:?}"
        );
    }
}

#[test]
fn unbounded_work_is_refused_with_the_limit() {
    let r2 = robot("planar_2r.urdf");
    refused(
        &["simulate", &r2, "--duration", "1", "--dt", "1e-300"],
        "more than the limit",
    );
    refused(
        &["simulate", &r2, "--duration", "1e12", "--dt", "1e-3"],
        "more than the limit",
    );
    refused(
        &["simulate", &r2, "--duration", "1", "--dt", "0.4"],
        "not a whole number",
    );
    refused(&["bench", &r2, "--batch-ms", "1e308"], "at most 10000");
    let (code, _, _) = urdyn(&["bench", &r2, "--batches", "1000000000000"]);
    assert_eq!(code, 2);
    let (code, _, _) = urdyn(&["bench", &r2, "--batches", "0"]);
    assert_eq!(code, 2);
    let (code, _, _) = urdyn(&["compare", &r2, "--states", "1000000000000"]);
    assert_eq!(code, 2);
    let (code, _, _) = urdyn(&["draw", &r2, "-o", "/dev/null", "--size", "0"]);
    assert_eq!(code, 2);
    let (code, _, err) = urdyn_in(
        &["eval", &r2, "--input", "-", "--threads", "1000000"],
        Some(STATES.as_bytes()),
    );
    assert_eq!(code, 2, "{err}");
    let mut s = String::from(r#"<robot name="c"><link name="l0"/>"#);
    for i in 1..=50 {
        s += &format!(
            r#"<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link><joint name="j{i}" type="continuous"><parent link="l{}"/><child link="l{i}"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>"#,
            i - 1
        );
    }
    s += "</robot>";
    let d = scratch("unbounded");
    let chain = write(&d, "chain50.urdf", &s);
    refused(&["derive", &chain], "at most 24");
    std::fs::remove_dir_all(d).unwrap();
}

#[cfg(unix)]
#[test]
fn special_files_are_not_read() {
    let d = scratch("special");
    refused(&["inspect", "/dev/zero"], "not a regular file");
    refused(
        &["eval", &robot("planar_2r.urdf"), "--input", "/dev/urandom"],
        "not a regular file",
    );
    refused(
        &[
            "simulate",
            &robot("planar_2r.urdf"),
            "--tau-file",
            "/dev/zero",
            "--duration",
            "1",
            "--dt",
            "0.5",
        ],
        "not a regular file",
    );
    let fifo = d.join("fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    refused(&["inspect", fifo.to_str().unwrap()], "not a regular file");
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn checks_catch_impossible_numbers() {
    let d = scratch("check");
    let zero_quat = write(
        &d,
        "quat.urdf",
        r#"<robot name="q" version="1.1"><link name="a"/><link name="b"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin quat_xyzw="0 0 0 0"/></joint></robot>"#,
    );
    refused(&["inspect", &zero_quat], "zero quaternion");
    let limits = write(
        &d,
        "limits.urdf",
        r#"<robot name="l"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="-5" velocity="-2"/></joint></robot>"#,
    );
    let (code, out, _) = urdyn(&["check", &limits]);
    assert_eq!(code, 0);
    assert!(
        out.contains("negative effort limit") && out.contains("negative velocity limit"),
        "{out}"
    );
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn messages_are_one_escaped_truncated_line() {
    let d = scratch("messages");
    let long = "1 ".repeat(5_000_000);
    let big = write(
        &d,
        "big.urdf",
        &format!(
            r#"<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="{long}"/></joint></robot>"#
        ),
    );
    let (code, _, err) = urdyn(&["inspect", &big]);
    assert_eq!(code, 2);
    assert!(err.len() < 3000, "{} bytes of error", err.len());
    let forged = write(
        &d,
        "forged.urdf",
        r#"<robot name="r"><link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="b&#10;error: forged&#x202e;"/></joint></robot>"#,
    );
    let (code, _, err) = urdyn(&["inspect", &forged]);
    assert_eq!(code, 2);
    assert_eq!(
        err.lines().filter(|l| l.starts_with("error")).count(),
        1,
        "{err}"
    );
    assert!(
        !err.contains('\u{202e}') && err.contains("\\u{202e}"),
        "{err}"
    );
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn lenient_input_is_an_error_or_a_warning() {
    let r2 = robot("planar_2r.urdf");
    refused(
        &["dynamics", &r2, "--q", "joint1=0.1,joint1=0.5"],
        "given twice",
    );
    let (code, _, err) = urdyn_in(
        &["eval", &r2, "--input", "-"],
        Some(br#"{"frames": ["tool", "tool"], "states": [{"q": [0, 0]}]}"#),
    );
    assert_eq!(code, 2);
    assert!(err.contains("listed twice"), "{err}");
    // A link and a joint with the same name: the link's frame, with a warning.
    let d = scratch("lenient");
    let same = write(
        &d,
        "same.urdf",
        r#"<robot name="s"><link name="a"/><link name="b"/><joint name="b" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint></robot>"#,
    );
    let (code, _, err) = urdyn(&["fk", &same, "--frame", "b"]);
    assert_eq!(code, 0);
    assert!(err.contains("names both a link and a joint"), "{err}");
    std::fs::remove_dir_all(d).unwrap();
}

// ---- Round 2 (issue "Hostile input, round 2") ----

/// A 2R arm with joints named `a` and `b` (XML-escaped by the caller) and links named `la`, `lb`.
fn arm_named(a: &str, b: &str, la: &str, lb: &str) -> String {
    format!(
        r#"<robot name="named"><link name="base"/>
<link name="{la}"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="{lb}"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="{a}" type="continuous"><parent link="base"/><child link="{la}"/><axis xyz="0 1 0"/></joint>
<joint name="{b}" type="continuous"><parent link="{la}"/><child link="{lb}"/><origin xyz="1 0 0"/><axis xyz="0 1 0"/></joint>
</robot>"#
    )
}

/// The entries of `dir` (names), sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[cfg(unix)]
#[test]
fn a_failed_run_leaves_every_kind_of_output_as_it_was() {
    let d = scratch("keep");
    let data = d.join("p.csv");
    let link = d.join("l.csv");
    let hard = d.join("h.csv");
    std::fs::write(&data, "DATA\n").unwrap();
    std::os::unix::fs::symlink(&data, &link).unwrap();
    std::fs::hard_link(&data, &hard).unwrap();
    let missing = d.join("nonexistent.urdf");
    for out in [&link, &hard, &data] {
        let out = out.to_str().unwrap();
        // simulate: the URDF is missing, or an option is bad: the file is untouched.
        for args in [
            vec![
                "simulate",
                missing.to_str().unwrap(),
                "--duration",
                "1",
                "--dt",
                "0.1",
                "-o",
                out,
            ],
            vec![
                "simulate",
                &robot("planar_2r.urdf"),
                "--q0",
                "abc",
                "--duration",
                "1",
                "--dt",
                "0.1",
                "-o",
                out,
                "--plot",
                d.join("plot.svg").to_str().unwrap(),
            ],
        ] {
            let (code, _, err) = urdyn(&args);
            assert_eq!(code, 2, "{args:?}: {err}");
            assert_eq!(
                std::fs::read_to_string(&data).unwrap(),
                "DATA\n",
                "{args:?}"
            );
        }
    }
    // eval: a state far down the file overflows during the evaluation (after the first
    // chunks were computed): the target, reached through a symlink, a hard link or by its
    // name, keeps its content.
    let mut states = String::from(r#"{"states": ["#);
    for i in 0..4600 {
        let qd = if i == 4500 { "1e200" } else { "0.1" };
        states += &format!(
            r#"{}{{"q": [0.1, 0.2], "qd": [{qd}, 0.3]}}"#,
            if i > 0 { "," } else { "" }
        );
    }
    states += "]}";
    let input = write(&d, "states.json", &states);
    for out in [&link, &hard, &data] {
        let (code, _, err) = urdyn(&[
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            &input,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("state 4500"), "{err}");
        assert_eq!(std::fs::read_to_string(&data).unwrap(), "DATA\n");
    }
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    // A successful run through the hard link is seen under both names.
    let ok = write(&d, "ok.json", STATES);
    let (code, _, err) = urdyn(&[
        "eval",
        &robot("planar_2r.urdf"),
        "--input",
        &ok,
        "-o",
        hard.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::read_to_string(&data)
            .unwrap()
            .starts_with("{\"robot\"")
    );
    // A dangling symlink is refused (no file is created through it).
    let dangling = d.join("dangling.json");
    std::os::unix::fs::symlink(d.join("nowhere/planted.json"), &dangling).unwrap();
    refused(
        &[
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            &ok,
            "-o",
            dangling.to_str().unwrap(),
        ],
        "symbolic link to a missing",
    );
    let names = entries(&d);
    assert!(!names.iter().any(|n| n.contains("tmp")), "{names:?}");
    std::fs::remove_dir_all(d).unwrap();
}

#[cfg(unix)]
#[test]
fn standard_input_is_spooled_without_a_name_bounded_and_cleaned_up_on_signals() {
    let d = scratch("spool");
    let tmp = d.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    // While urdyn waits for the rest of standard input, nothing with a name exists in TMPDIR
    // (no predictable name a local user could plant a symlink at).
    let mut child = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args([
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            "-",
            "-o",
            d.join("o.json").to_str().unwrap(),
        ])
        .env("TMPDIR", &tmp)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    input
        .write_all(br#"{"states": [{"q": [0.1, 0.2]},"#)
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    assert_eq!(entries(&tmp), Vec::<String>::new());
    input.write_all(br#"{"q": [0.3, 0.4]}]}"#).unwrap();
    drop(input);
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(entries(&tmp), Vec::<String>::new());
    // The spool is bounded: past the limit stated in --help, an error (and no file).
    let mut child = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args(["eval", &robot("planar_2r.urdf"), "--input", "-"])
        .env("TMPDIR", &tmp)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let block = vec![b' '; 1 << 20];
    let writer = std::thread::spawn(move || {
        for _ in 0..1100 {
            if input.write_all(&block).is_err() {
                break;
            }
        }
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("longer than the limit of 1024 MiB"), "{err}");
    let (_, help, _) = urdyn(&["eval", "--help"]);
    assert!(help.contains("at most 1 GiB"), "{help}");
    assert_eq!(entries(&tmp), Vec::<String>::new());
    // SIGTERM in the middle of a run leaves no temporary output file and the old file.
    let mut states = String::from(r#"{"states": ["#);
    for i in 0..1_000_000 {
        states += &format!(r#"{}{{"q": [0.1, {i}]}}"#, if i > 0 { "," } else { "" });
    }
    states += "]}";
    let input = write(&d, "many.json", &states);
    let target = d.join("out.json");
    std::fs::write(&target, "OLD").unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args([
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            &input,
            "-o",
            target.to_str().unwrap(),
            "--threads",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the evaluation has begun writing (its temporary file exists), then stop it.
    let start = std::time::Instant::now();
    while !entries(&d).iter().any(|n| n.ends_with(".urdyn.tmp")) && start.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    assert!(
        entries(&d).iter().any(|n| n.ends_with(".urdyn.tmp")),
        "{:?}",
        entries(&d)
    );
    Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "OLD");
    let names = entries(&d);
    assert!(
        !names.iter().any(|n| n.contains("tmp") && n != "tmp"),
        "{names:?}"
    );
    std::fs::remove_dir_all(d).unwrap();
}

/// Splits CSV text into records of fields (RFC 4180: quoted fields, doubled quotes, line
/// breaks inside quotes).
fn parse_csv(text: &str) -> Vec<Vec<String>> {
    let mut records = vec![];
    let mut record = vec![];
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            (true, '"') => quoted = false,
            (true, c) => field.push(c),
            (false, '"') => quoted = true,
            (false, ',') => record.push(std::mem::take(&mut field)),
            (false, '\n') => {
                record.push(std::mem::take(&mut field));
                records.push(std::mem::take(&mut record));
            }
            (false, c) => field.push(c),
        }
    }
    records
}

#[test]
fn names_cannot_inject_csv_cells_formulas_or_terminal_lines() {
    let d = scratch("inject");
    let evil = "j,=HYPERLINK(&quot;http://x&quot;),&#10;9";
    let urdf = write(
        &d,
        "evil.urdf",
        &arm_named(
            evil,
            "=cmd",
            "l&#13;&#10;fake: loads; 0 error(s), 0 warning(s)",
            "l\u{202e}b",
        ),
    );
    let csv = d.join("t.csv");
    let (code, _, err) = urdyn(&[
        "simulate",
        &urdf,
        "--duration",
        "0.1",
        "--dt",
        "0.1",
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let records = parse_csv(&text);
    assert_eq!(records.len(), 3, "{text}"); // the header, t = 0 and t = 0.1
    let header = &records[0];
    assert_eq!(header.len(), 1 + 2 + 2 + 3, "{header:?}");
    assert!(
        header
            .iter()
            .any(|f| f == "q_j,=HYPERLINK(\"http://x\"),\n9 [rad]"),
        "{header:?}"
    );
    assert!(
        records.iter().all(|r| r.len() == header.len()),
        "{records:?}"
    );
    let (code, out, err) = urdyn(&["dynamics", &urdf, "--format", "csv"]);
    assert_eq!(code, 0, "{err}");
    let records = parse_csv(&out);
    // Every row has the width of the header; a name starting with '=' is text ('=…).
    let cols = records[0].len();
    assert_eq!(cols, 3, "{:?}", records[0]);
    assert!(
        records.iter().all(|r| r.len() == cols || r.len() == 4),
        "{records:?}"
    );
    assert!(records[0].iter().any(|f| f == "'=cmd"), "{:?}", records[0]);
    // inspect and check: the CR/LF in a link name cannot forge a line; the bidi override is
    // escaped.
    for cmd in ["inspect", "check", "derive", "dynamics", "fk"] {
        let (code, out, err) = urdyn(&[cmd, &urdf]);
        assert_eq!(code, 0, "{err}");
        assert!(!out.lines().any(|l| l.starts_with("fake")), "{cmd}:\n{out}");
        assert!(
            !out.contains('\r') && !out.contains('\u{202e}'),
            "{cmd}:\n{out}"
        );
        if cmd == "inspect" {
            assert!(out.contains("l\\r\\nfake"), "{out}");
            assert!(out.contains("l\\u{202e}b"), "{out}");
        }
    }
    std::fs::remove_dir_all(d).unwrap();
}

/// A planar 2R arm (in the x-z plane, joints about y) with link 1 of mass `m1` and the second
/// joint `l` along x; link 2 is a unit mass 0.5 past its joint with izz 1 (M22 = 1.25).
fn long_arm(l: &str, m1: &str) -> String {
    format!(
        r#"<robot name="long"><link name="base"/>
<link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="{m1}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
<link name="l2"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="1" iyz="0" izz="0"/></inertial></link>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="{l} 0 0"/><axis xyz="0 1 0"/></joint>
</robot>"#
    )
}

#[test]
fn compare_fails_on_non_finite_values_and_tables_never_show_a_non_zero_as_0() {
    let d = scratch("nonfinite");
    // L = 1e160: L² overflows; compare must not "agree" (NaN differences once vanished in max).
    let far = write(&d, "far.urdf", &long_arm("1e160", "1"));
    let (code, out, err) = urdyn(&["compare", &far, "--states", "3"]);
    assert_ne!(code, 0, "{out}{err}");
    assert!(!out.contains("\nagree"), "{out}");
    // A 1e308 kg first link: M12 = M22 = 1.25-ish entries next to 1e308 are printed, not 0.
    let heavy = write(&d, "heavy.urdf", &long_arm("1", "1e300"));
    let (code, out, err) = urdyn(&["dynamics", &heavy, "--q", "0.3,0.2"]);
    assert_eq!(code, 0, "{err}");
    let m_rows: Vec<&str> = out
        .lines()
        .skip_while(|l| !l.starts_with("M"))
        .skip(2)
        .take(2)
        .collect();
    assert!(
        m_rows[1].split_whitespace().skip(1).all(|c| c != "0"),
        "{out}"
    );
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn impossible_inertia_is_refused_by_the_dynamics_commands() {
    let d = scratch("impossible");
    let urdf = write(
        &d,
        "neg.urdf",
        r#"<robot name="neg"><link name="base"/>
<link name="bad"><inertial><mass value="1"/><inertia ixx="-1" ixy="0" ixz="0" iyy="-1" iyz="0" izz="-1"/></inertial></link>
<joint name="j" type="continuous"><parent link="base"/><child link="bad"/><axis xyz="1 0 0"/></joint></robot>"#,
    );
    let states = write(&d, "s.json", r#"{"states": [{"q": [0.1], "qd": [1]}]}"#);
    for args in [
        vec!["dynamics", urdf.as_str(), "--qd", "1"],
        vec!["eval", urdf.as_str(), "--input", states.as_str()],
        vec![
            "simulate",
            urdf.as_str(),
            "--duration",
            "0.1",
            "--dt",
            "0.1",
        ],
        vec!["bench", urdf.as_str(), "--batches", "1", "--batch-ms", "1"],
    ] {
        refused(&args, "body 'bad': inertia is physically impossible");
    }
    // Asked for explicitly, the numbers are computed (and are what the inertia says).
    let (code, out, err) = urdyn(&[
        "eval",
        &urdf,
        "--input",
        &states,
        "--allow-impossible-inertia",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"kinetic_energy\":-0.5"), "{out}");
    // check reports it as an error (exit 1), inspect and fk still work.
    assert_eq!(urdyn(&["check", &urdf]).0, 1);
    assert_eq!(urdyn(&["fk", &urdf]).0, 0);
    // A link impossible on its own, fixed to a heavy body that stays physical (TIAGo's
    // antenna): check flags the link, the dynamics commands compute.
    let antenna = write(
        &d,
        "antenna.urdf",
        r#"<robot name="a"><link name="base"/>
<link name="arm"><inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<link name="antenna"><inertial><mass value="0.01"/><inertia ixx="-3.5e-8" ixy="0" ixz="0" iyy="3.5e-8" iyz="0" izz="9e-8"/></inertial></link>
<joint name="j" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="1 0 0"/></joint>
<joint name="fix" type="fixed"><parent link="arm"/><child link="antenna"/></joint></robot>"#,
    );
    assert_eq!(urdyn(&["check", &antenna]).0, 1);
    let (code, _, err) = urdyn(&["dynamics", &antenna]);
    assert_eq!(code, 0, "{err}");
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn plots_of_huge_ranges_are_refused_not_hung() {
    let d = scratch("plots");
    // Joint origins at ±1.7e308: the drawing's extent is not finite.
    let huge = write(
        &d,
        "huge.urdf",
        r#"<robot name="huge"><link name="a"/><link name="b"/><link name="c"/>
<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1.7e308 0 0"/><axis xyz="0 1 0"/></joint>
<joint name="j2" type="continuous"><parent link="b"/><child link="c"/><origin xyz="-1.7e308 0 1.7e308"/><axis xyz="0 1 0"/></joint></robot>"#,
    );
    refused(
        &["draw", &huge, "-o", d.join("h.svg").to_str().unwrap()],
        "beyond",
    );
    // A slider pushed to 1e300 by a constant force: the plot is refused, no file is written.
    let slider = write(
        &d,
        "slider.urdf",
        r#"<robot name="s"><link name="a"/><link name="b"><inertial><mass value="1e-300"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
<joint name="x" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/><limit lower="-1e308" upper="1e308" effort="1" velocity="1"/></joint></robot>"#,
    );
    let csv = d.join("s.csv");
    let svg = d.join("s.svg");
    let (code, _, err) = urdyn(&[
        "simulate",
        &slider,
        "--gravity",
        "0,0,0",
        "--tau",
        "1",
        "--duration",
        "1",
        "--dt",
        "0.5",
        "-o",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("beyond"), "{err}");
    assert!(!csv.exists() && !svg.exists());
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn big_inputs_take_linear_time_or_a_stated_limit() {
    let d = scratch("linear");
    // 160 000 distinct unknown tags: the import report's counts are kept in an index.
    let mut text = String::from(r#"<robot name="t"><link name="a"/>"#);
    for i in 0..160_000 {
        text += &format!("<tag{i}/>");
    }
    text += "</robot>";
    let tags = write(&d, "tags.urdf", &text);
    let start = std::time::Instant::now();
    let (code, out, err) = urdyn(&["inspect", &tags]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("<tag159999>"));
    // Generous for a debug build on a loaded machine; the old linear search took > 120 s.
    assert!(start.elapsed().as_secs() < 60, "{:?}", start.elapsed());
    // draw: a star of 20 000 links is refused with the limit; 5 000 links draw in linear time.
    let star = |n: usize| {
        let mut s = String::from(r#"<robot name="star"><link name="base"/>"#);
        for i in 0..n {
            s += &format!(
                r#"<link name="l{i}"/><joint name="j{i}" type="continuous"><parent link="base"/><child link="l{i}"/><origin xyz="{} 0 0"/><axis xyz="0 1 0"/></joint>"#,
                i as f64 * 1e-3
            );
        }
        s + "</robot>"
    };
    let big = write(&d, "big.urdf", &star(20_000));
    refused(
        &["draw", &big, "-o", d.join("b.svg").to_str().unwrap()],
        "at most 10000",
    );
    let ok = write(&d, "ok.urdf", &star(5_000));
    let start = std::time::Instant::now();
    let (code, _, err) = urdyn(&["draw", &ok, "-o", d.join("o.svg").to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(start.elapsed().as_secs() < 60, "{:?}", start.elapsed());
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn prefixed_elements_are_not_urdf_elements() {
    let d = scratch("xacro");
    let only = write(
        &d,
        "only.urdf",
        r#"<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:link name="a"/></robot>"#,
    );
    let (code, _, err) = urdyn(&["inspect", &only]);
    assert_eq!(code, 2, "{err}");
    let mixed = write(
        &d,
        "mixed.urdf",
        r#"<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/><xacro:link name="b"/></robot>"#,
    );
    let (code, out, err) = urdyn(&["inspect", &mixed]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("<xacro:link>"), "{out}");
    assert!(!out.contains("'b'"), "{out}");
    // A default namespace changes nothing.
    let default = write(
        &d,
        "default.urdf",
        r#"<robot name="x" xmlns="urn:x"><link name="a"/></robot>"#,
    );
    assert_eq!(urdyn(&["inspect", &default]).0, 0);
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn random_states_stay_finite_with_huge_limits() {
    let d = scratch("limits");
    let urdf = write(
        &d,
        "wide.urdf",
        r#"<robot name="w"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<link name="c"><inertial><origin xyz="0.3 0 0"/><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="x" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/><limit lower="-1.7e308" upper="1.7e308" effort="1" velocity="1"/></joint>
<joint name="r" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/></joint></robot>"#,
    );
    let (code, out, err) = urdyn(&["compare", &urdf, "--states", "20"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("agree"), "{out}");
    let (code, _, err) = urdyn(&["bench", &urdf, "--batches", "1", "--batch-ms", "1"]);
    assert_eq!(code, 0, "{err}");
    std::fs::remove_dir_all(d).unwrap();
}

#[cfg(unix)]
#[test]
fn closed_stdout_is_an_error_and_a_full_stderr_is_not_a_panic() {
    // Standard output closed (`>&-`): an error (exit 2), not a silent exit 0.
    for args in [
        vec!["dynamics".to_string(), robot("planar_3r.urdf")],
        vec![
            "eval".into(),
            robot("planar_2r.urdf"),
            "--input".into(),
            "-".into(),
        ],
    ] {
        let script = format!(
            "exec {} \"$@\" >&- <<'EOF'\n{STATES}\nEOF",
            env!("CARGO_BIN_EXE_urdyn")
        );
        let o = Command::new("sh")
            .arg("-c")
            .arg(&script)
            .arg("sh")
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(String::from_utf8_lossy(&o.stderr).contains("standard output is not open"));
    }
    // An error with standard error on a full device: exit 2, never a panic (101).
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args(["inspect", "/nonexistent.urdf"])
        .stderr(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

/// A chain of `n` continuous joints alternating between the y and z axes.
fn chain(n: usize) -> String {
    let mut s = String::from(r#"<robot name="chain"><link name="l0"/>"#);
    for i in 1..=n {
        s += &format!(
            r#"<link name="l{i}"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
<joint name="j{i}" type="continuous"><parent link="l{}"/><child link="l{i}"/><origin xyz="0.2 0 0"/><axis xyz="0 {} {}"/></joint>"#,
            i - 1,
            i % 2,
            1 - i % 2
        );
    }
    s + "</robot>"
}

#[cfg(unix)]
#[test]
fn eval_memory_is_flat_in_the_number_of_states_for_large_results() {
    let d = scratch("evalmem");
    let urdf = write(&d, "chain.urdf", &chain(40));
    let q = vec!["0.3"; 40].join(",");
    let mut states = String::from(r#"{"states": ["#);
    for i in 0..1000 {
        states += &format!(r#"{}{{"q": [{q}]}}"#, if i > 0 { "," } else { "" });
    }
    states += "]}";
    let input = write(&d, "states.json", &states);
    let out = d.join("out.json");
    // Every quantity (40 000 numbers a state, 40 MB of JSON trees per 1000 states the old
    // way): under a 1.5 GB address-space limit it must finish, not abort.
    let script = format!(
        "ulimit -v 1500000; exec {} eval {urdf} --input {input} -o {} --threads 2",
        env!("CARGO_BIN_EXE_urdyn"),
        out.display()
    );
    let o = Command::new("sh").arg("-c").arg(&script).output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["states"].as_array().unwrap().len(), 1000);
    assert_eq!(v["states"][999]["M"].as_array().unwrap().len(), 40);
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn long_links_give_exact_inertias_and_derive_refuses_overflow() {
    let d = scratch("longlinks");
    for l in ["1", "1e5", "1e8", "1e10"] {
        let urdf = write(&d, &format!("arm{l}.urdf"), &long_arm(l, "1"));
        let (code, out, err) = urdyn(&["dynamics", &urdf, "--q", "0.3,0.2", "--format", "json"]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let m22 = v["M"][1][1].as_f64().unwrap();
        assert!((m22 - 1.25).abs() <= 1e-15, "L = {l}: M22 = {m22}");
    }
    // The numeric closed form keeps M22 = 5/4 next to a 1e16 M11 (T was pruned as a whole).
    let urdf = write(&d, "arm.urdf", &long_arm("1e8", "1"));
    let (code, out, err) = urdyn(&["derive", &urdf]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("M22 = 5/4"), "{out}");
    // L = 1e160: L² overflows; derive refuses instead of printing M = 0.
    let urdf = write(&d, "arm160.urdf", &long_arm("1e160", "1"));
    refused(&["derive", &urdf], "the closed form overflows");
    std::fs::remove_dir_all(d).unwrap();
}

/// A planar 2R arm named `name` whose links weigh `mass` kg.
fn arm_with(name: &str, mass: &str) -> String {
    format!(
        r#"<robot name="{name}"><link name="base"/>
        <link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="{mass}"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
        <link name="l2"><inertial><origin xyz="0.4 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
        <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
        <joint name="j2" type="continuous"><origin xyz="1 0 0"/><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/></joint></robot>"#
    )
}

/// `codegen --out` replaces only files that open with its own banner: a README that merely
/// mentions "generated by urdyn" (even in its first line) is left alone, and the run fails.
#[test]
fn codegen_replaces_only_files_with_its_own_banner() {
    let d = scratch("codegen-banner");
    let urdf = write(&d, "arm.urdf", &arm_with("arm", "1"));
    let out = d.join("out");
    std::fs::create_dir(&out).unwrap();
    let readme = "# My notes: this folder is generated by urdyn codegen, see below\n";
    std::fs::write(out.join("README.md"), readme).unwrap();
    let outs = out.to_str().unwrap();
    refused(
        &["codegen", &urdf, "--out", outs],
        "was not written by urdyn codegen",
    );
    assert_eq!(
        std::fs::read_to_string(out.join("README.md")).unwrap(),
        readme
    );
    assert!(!out.join("Cargo.toml").exists());
    // Its own files it replaces.
    std::fs::remove_file(out.join("README.md")).unwrap();
    for _ in 0..2 {
        let (code, _, err) = urdyn(&["codegen", &urdf, "--out", outs, "--algorithms", "rnea"]);
        assert_eq!(code, 0, "{err}");
    }
    std::fs::remove_dir_all(d).unwrap();
}

/// A 100 000-character robot name: short file names and symbols, a success, a one-line
/// report; the C compiles.
#[test]
fn huge_robot_names_make_short_identifiers() {
    let d = scratch("codegen-long");
    let name = "r".repeat(100_000);
    let urdf = write(&d, "arm.urdf", &arm_with(&name, "1"));
    let out = d.join("gen");
    let (code, _, err) = urdyn(&[
        "codegen",
        &urdf,
        "--out",
        out.to_str().unwrap(),
        "--lang",
        "c",
        "--algorithms",
        "rnea",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.len() < 2_000, "{}", err.len());
    let files: Vec<String> = entries(&out);
    assert_eq!(files.len(), 2, "{files:?}");
    assert!(files.iter().all(|f| f.len() <= 70), "{files:?}");
    std::fs::remove_dir_all(d).unwrap();
}

/// `derive --emit c -o NAME`: a header name `#include "…"` cannot hold is refused before
/// anything is written; an ordinary one is used as is.
#[test]
fn derive_refuses_header_names_include_cannot_hold() {
    let d = scratch("derive-include");
    for bad in ["my\"robot.c", "a\nb.c", "x??/.c", "rob ot.c"] {
        let out = d.join(bad);
        refused(
            &[
                "derive",
                &robot("planar_2r.urdf"),
                "--emit",
                "c",
                "-o",
                out.to_str().unwrap(),
            ],
            "#include",
        );
        assert!(entries(&d).is_empty(), "{:?}", entries(&d));
    }
    let out = d.join("arm-2.c");
    let (code, _, err) = urdyn(&[
        "derive",
        &robot("planar_2r.urdf"),
        "--emit",
        "c",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::read_to_string(&out)
            .unwrap()
            .contains("#include \"arm-2.h\"")
    );
    std::fs::remove_dir_all(d).unwrap();
}

/// What simulate writes is finite or the run fails (exit 2, naming the step): a 1e307 kg
/// body overflows the energies, a floating base at z = 1e308 the potential energy.
#[test]
fn simulate_refuses_results_that_overflow() {
    let d = scratch("simulate-inf");
    let heavy = write(&d, "heavy.urdf", &arm_with("heavy", "1e307"));
    let csv = d.join("out.csv");
    let (code, out, err) = urdyn(&[
        "simulate",
        &heavy,
        "--q0",
        "0.3,0",
        "--qd0",
        "1e3,0",
        "--duration",
        "0.01",
        "--dt",
        "1e-3",
        "--output",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(err.contains("energy") && err.contains("step 0"), "{err}");
    assert!(!csv.exists());
    let (code, out, err) = urdyn(&[
        "simulate",
        &robot("branched.urdf"),
        "--floating-base",
        "--q0",
        &format!("0,0,1e308,0,0,0,1,{}", vec!["0"; 6].join(",")),
        "--duration",
        "0.01",
        "--dt",
        "1e-3",
        "--output",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!csv.exists());
    std::fs::remove_dir_all(d).unwrap();
}

/// `eval -o -` prints nothing of a result that fails half-way (it is spooled, then written).
#[test]
fn eval_to_stdout_prints_nothing_when_a_later_state_fails() {
    let mut states = String::from(r#"{"states": ["#);
    for i in 0..2000 {
        states += &format!(r#"{{"q": [{}, 0.5], "qd": [0.1, 0.2]}},"#, i as f64 * 1e-3);
    }
    states += r#"{"q": [0.1, 0.2], "qd": [1e200, 1e200]}]}"#;
    let (code, out, err) = urdyn_in(
        &["eval", &robot("planar_2r.urdf"), "--input", "-", "-o", "-"],
        Some(states.as_bytes()),
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        out.is_empty(),
        "{} bytes printed: {}",
        out.len(),
        &out[..out.len().min(200)]
    );
}

/// Quaternion norms far from 1 are reported as they are, not as 0 or inf.
#[test]
fn quaternion_norms_are_reported_exactly() {
    let zeros = vec!["0"; 6].join(",");
    for (quat, shown) in [
        ("1e-200,1e-200,1e-200,1e-200", "2e-200"),
        ("1e200,1e200,1e200,1e200", "2e200"),
    ] {
        refused(
            &[
                "dynamics",
                &robot("branched.urdf"),
                "--floating-base",
                "--q",
                &format!("0,0,0,{quat},{zeros}"),
            ],
            &format!("norm {shown}"),
        );
    }
}

/// A subnormal mass or inertia is refused at load, naming the link.
#[test]
fn subnormal_inertias_are_refused_naming_the_link() {
    let d = scratch("subnormal");
    let urdf = write(&d, "tiny.urdf", &arm_with("tiny", "1e-310"));
    refused(
        &["dynamics", &urdf, "--q", "0,0"],
        "link 'l1' has a subnormal mass",
    );
    std::fs::remove_dir_all(d).unwrap();
}

/// The proximal solver's iterations are bounded (1 to 10000).
#[test]
fn proximal_iterations_are_bounded() {
    let d = scratch("maxiter");
    let text = std::fs::read_to_string(robot("four_bar.constraints.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    for n in [0u64, 10_001, 1_000_000_000] {
        let mut v = v.clone();
        v["proximal"] = serde_json::json!({"mu": 1e-8, "max_iter": n, "tolerance": 1e-10});
        let c = write(&d, "c.json", &v.to_string());
        refused(
            &[
                "simulate",
                &robot("four_bar.urdf"),
                "--constraints",
                &c,
                "--duration",
                "0.01",
                "--dt",
                "1e-3",
            ],
            "max_iter",
        );
    }
    std::fs::remove_dir_all(d).unwrap();
}
