//! Every command of the README's "Two commands" and "Tour" blocks runs verbatim (with `urdyn`
//! = this crate's binary) in a temporary copy of the files it reads, exits 0, and leaves that
//! copy unchanged: no tracked file is overwritten and nothing is left behind.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The shell lines of the first ```sh block after `heading`, continuations joined, comments
/// dropped.
fn sh_block(readme: &str, heading: &str) -> Vec<String> {
    let start = readme.find(heading).expect("heading in README");
    let rest = &readme[start..];
    let open = rest.find("```sh\n").expect("sh block") + 6;
    let close = rest[open..].find("```").expect("closed block") + open;
    let mut lines = Vec::new();
    let mut current = String::new();
    for line in rest[open..close].lines() {
        let line = line.trim();
        if line.starts_with('#') || line.is_empty() {
            continue;
        }
        if let Some(cont) = line.strip_suffix('\\') {
            current += cont;
            continue;
        }
        current += line;
        let cmd = match current.find("  #") {
            Some(i) => current[..i].trim().to_string(),
            None => current.trim().to_string(),
        };
        lines.push(cmd);
        current.clear();
    }
    lines
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let target = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

fn snapshot(dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            snapshot(&e.path(), out);
        } else {
            out.insert(e.path(), std::fs::read(e.path()).unwrap());
        }
    }
}

#[test]
fn readme_commands_run_verbatim_and_leave_the_tree_clean() {
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let mut commands = sh_block(&readme, "## Two commands");
    commands.retain(|c| c.starts_with("cargo run --release -p urdyn-cli -- "));
    assert_eq!(commands.len(), 1, "the main command: {commands:?}");
    let main = commands[0].replacen("cargo run --release -p urdyn-cli -- ", "urdyn ", 1);
    let tour = sh_block(&readme, "## Tour");
    assert!(tour.len() >= 10, "{tour:?}");
    let dir = std::env::temp_dir().join(format!("urdyn-readme-{}", std::process::id()));
    for sub in ["robots", "examples", "tests/fixtures"] {
        copy_dir(&repo().join(sub), &dir.join(sub));
    }
    let mut before = BTreeMap::new();
    snapshot(&dir, &mut before);
    for cmd in std::iter::once(&main).chain(&tour) {
        let words: Vec<&str> = cmd.split_whitespace().collect();
        assert_eq!(words[0], "urdyn", "{cmd}");
        let out = Command::new(env!("CARGO_BIN_EXE_urdyn"))
            .args(&words[1..])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "`{cmd}` failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let mut after = BTreeMap::new();
    snapshot(&dir, &mut after);
    assert!(
        before == after,
        "README commands changed or added files: {:?}",
        after
            .keys()
            .filter(|k| before.get(*k) != after.get(*k))
            .collect::<Vec<_>>()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every `$ urdyn …` line in a ```text block of `docs/*.md` is run from the repository root;
/// the lines after it (to the next `$` line or the block's end) are its output, stdout then
/// stderr, exactly, where a line `...` stands for any number of lines. A shown error line means
/// exit status 2, otherwise 0. So the documented output cannot drift from the binary's.
#[test]
fn documented_output_matches_the_binary() {
    let mut checked = 0;
    for entry in std::fs::read_dir(repo().join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "md") {
            continue;
        }
        let doc = std::fs::read_to_string(&path).unwrap();
        for block in doc.split("```text\n").skip(1) {
            let block = &block[..block.find("```").expect("closed block")];
            let mut sessions: Vec<(String, Vec<&str>)> = Vec::new();
            for line in block.lines() {
                if let Some(cmd) = line.strip_prefix("$ ") {
                    sessions.push((cmd.to_string(), Vec::new()));
                } else if let Some((_, shown)) = sessions.last_mut() {
                    shown.push(line);
                }
            }
            for (cmd, shown) in sessions {
                let words: Vec<&str> = cmd.split_whitespace().collect();
                assert_eq!(words[0], "urdyn", "{}: {cmd}", path.display());
                let out = Command::new(env!("CARGO_BIN_EXE_urdyn"))
                    .args(&words[1..])
                    .current_dir(repo())
                    .output()
                    .unwrap();
                let text = String::from_utf8(out.stdout).unwrap()
                    + &String::from_utf8(out.stderr).unwrap();
                let actual: Vec<&str> = text.lines().collect();
                let expected_code = if shown.iter().any(|l| l.starts_with("error: ")) {
                    2
                } else {
                    0
                };
                assert_eq!(
                    out.status.code(),
                    Some(expected_code),
                    "{}: {cmd}\n{text}",
                    path.display()
                );
                assert!(
                    matches_with_ellipsis(&shown, &actual),
                    "{}: the output of `{cmd}` is not what the document shows.\nshown:\n{}\nactual:\n{text}",
                    path.display(),
                    shown.join("\n")
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 4, "only {checked} documented commands found");
}

/// Whether `actual` is `shown` with each `...` line standing for zero or more lines.
fn matches_with_ellipsis(shown: &[&str], actual: &[&str]) -> bool {
    match shown.split_first() {
        None => actual.is_empty(),
        Some((&"...", rest)) => {
            (0..=actual.len()).any(|k| matches_with_ellipsis(rest, &actual[k..]))
        }
        Some((line, rest)) => {
            actual.first() == Some(line) && matches_with_ellipsis(rest, &actual[1..])
        }
    }
}

#[test]
fn ellipsis_matching_is_strict_about_shown_lines() {
    assert!(matches_with_ellipsis(
        &["a", "...", "d"],
        &["a", "b", "c", "d"]
    ));
    assert!(matches_with_ellipsis(&["...", "c"], &["a", "b", "c"]));
    assert!(
        !matches_with_ellipsis(&["b", "..."], &["a", "b"]),
        "a first line omitted without ..."
    );
    assert!(!matches_with_ellipsis(&["a", "c"], &["a", "b", "c"]));
    assert!(!matches_with_ellipsis(&["a"], &["a", "b"]));
}
