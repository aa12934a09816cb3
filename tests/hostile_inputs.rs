//! The hostile-input matrix: every case of `tests/fixtures/hostile_inputs.toml` (the format
//! is described at its top) replayed against the binary, each in a fresh scratch directory.
//! Checked for every case: the expected exit code (always 0, 1 or 2), the expected message,
//! no "panicked" on stderr, no temporary left behind.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

#[derive(Deserialize)]
struct Matrix {
    case: Vec<Case>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    name: String,
    args: Vec<String>,
    exit: Option<i32>,
    message: String,
    stderr: Option<String>,
    stdin: Option<String>,
    stdout: Option<String>,
    #[allow(dead_code)]
    note: Option<String>,
    #[serde(default)]
    files: BTreeMap<String, String>,
    #[serde(default)]
    files_hex: BTreeMap<String, String>,
    #[serde(default)]
    dirs: Vec<String>,
    #[serde(default)]
    fifos: Vec<String>,
    #[serde(default)]
    symlinks: BTreeMap<String, String>,
    #[serde(default)]
    absent: Vec<String>,
    aircraft_file: Option<String>,
    #[serde(default)]
    aircraft_set: BTreeMap<String, String>,
    #[serde(default)]
    aircraft_remove: Vec<String>,
}

/// The paper's aircraft file with `set` (key = new TOML value) and `remove` applied to its
/// top-level `key = value` lines.
fn edited_aircraft(set: &BTreeMap<String, String>, remove: &[String]) -> String {
    let mut seen: Vec<&str> = Vec::new();
    let mut out = String::new();
    for line in hensel_lab::model::PAPER_AIRCRAFT_TOML.lines() {
        let key = line.split('=').next().unwrap_or("").trim();
        if remove.iter().any(|r| r == key) {
            seen.push(key);
            continue;
        }
        if let Some(v) = set.get(key) {
            seen.push(key);
            out += &format!("{key} = {v}\n");
        } else {
            out += line;
            out += "\n";
        }
    }
    for k in set.keys().chain(remove.iter()) {
        assert!(
            seen.contains(&k.as_str()),
            "no key {k} in the paper's aircraft"
        );
    }
    out
}

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

fn set_up(case: &Case, dir: &Path) {
    for d in &case.dirs {
        std::fs::create_dir_all(dir.join(d)).unwrap();
    }
    for (name, text) in &case.files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    for (name, bytes) in &case.files_hex {
        std::fs::write(dir.join(name), hex(bytes)).unwrap();
    }
    for f in &case.fifos {
        let made = Command::new("mkfifo").arg(dir.join(f)).status().unwrap();
        assert!(made.success());
    }
    for (name, target) in &case.symlinks {
        std::os::unix::fs::symlink(target, dir.join(name)).unwrap();
    }
    if let Some(a) = &case.aircraft_file {
        std::fs::write(
            dir.join(a),
            edited_aircraft(&case.aircraft_set, &case.aircraft_remove),
        )
        .unwrap();
    }
}

/// Runs the case; returns (exit code, stdout, stderr).
fn run(case: &Case, dir: &Path, bin: &Path) -> (Option<i32>, String, String) {
    let mode = case.stdout.as_deref().unwrap_or("pipe");
    let mut cmd = if mode == "closed-fd" {
        let mut c = Command::new("sh");
        c.arg("-c").arg("exec \"$0\" \"$@\" >&-").arg(bin);
        c
    } else {
        Command::new(bin)
    };
    cmd.args(&case.args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stderr(Stdio::piped());
    match mode {
        "full" => {
            cmd.stdout(
                std::fs::OpenOptions::new()
                    .write(true)
                    .open("/dev/full")
                    .unwrap(),
            );
        }
        "closed-fd" => {}
        _ => {
            cmd.stdout(Stdio::piped());
        }
    }
    let mut child = cmd.spawn().unwrap();
    let stdin_text = case.stdin.clone().unwrap_or_default();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(stdin_text.as_bytes());
    });
    let mut stdout = String::new();
    if let Some(mut out) = child.stdout.take() {
        if mode == "closed-pipe" {
            let mut first = [0u8; 10];
            let _ = out.read_exact(&mut first);
            drop(out);
        } else {
            let mut bytes = Vec::new();
            let _ = out.read_to_end(&mut bytes);
            stdout = String::from_utf8_lossy(&bytes).into_owned();
        }
    }
    let mut stderr = String::new();
    if let Some(mut err) = child.stderr.take() {
        let mut bytes = Vec::new();
        let _ = err.read_to_end(&mut bytes);
        stderr = String::from_utf8_lossy(&bytes).into_owned();
    }
    let status = child.wait().unwrap();
    let _ = writer.join();
    (status.code(), stdout, stderr)
}

/// Names in `dir` (recursively) that look like a temporary of ours.
fn temporaries(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return found;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.contains(".hensel-tmp-") || name.contains(".hensel-old-") {
            found.push(e.path());
        }
        if e.file_type().map(|t| t.is_dir()).unwrap_or(false) {
            found.extend(temporaries(&e.path()));
        }
    }
    found
}

#[test]
fn every_hostile_input_gets_its_expected_exit_code_and_message() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/hostile_inputs.toml"),
    )
    .unwrap();
    let matrix: Matrix = toml::from_str(&text).unwrap();
    assert!(matrix.case.len() >= 100, "{} cases", matrix.case.len());
    let bin = assert_cmd::cargo::cargo_bin("hensel-lab");
    let base = std::env::temp_dir().join(format!("hensel-hostile-{}", std::process::id()));
    let mut failures = Vec::new();
    let mut names = std::collections::HashSet::new();
    for (i, case) in matrix.case.iter().enumerate() {
        assert!(
            names.insert(&case.name),
            "duplicate case name {}",
            case.name
        );
        let dir = base.join(i.to_string());
        std::fs::create_dir_all(&dir).unwrap();
        set_up(case, &dir);
        let (code, stdout, stderr) = run(case, &dir, &bin);
        let mut wrong = Vec::new();
        match (case.exit, code) {
            (Some(want), Some(got)) if want == got => {}
            (None, Some(0 | 1)) => {}
            (want, got) => wrong.push(format!("exit {got:?}, expected {want:?}")),
        }
        let shown = if case.exit == Some(0) {
            &stdout
        } else {
            &stderr
        };
        if !shown.contains(&case.message) {
            wrong.push(format!("no {:?} in the output", case.message));
        }
        if let Some(s) = &case.stderr
            && !stderr.contains(s.as_str())
        {
            wrong.push(format!("no {s:?} on stderr"));
        }
        if stderr.contains("panicked") {
            wrong.push("a panic".into());
        }
        for a in &case.absent {
            if std::fs::symlink_metadata(dir.join(a)).is_ok() {
                wrong.push(format!("{a} still exists"));
            }
        }
        let left = temporaries(&dir);
        if !left.is_empty() {
            wrong.push(format!("temporaries left: {left:?}"));
        }
        if !wrong.is_empty() {
            failures.push(format!(
                "{} ({:?}): {}\n    stderr: {}",
                case.name,
                case.args,
                wrong.join("; "),
                stderr.trim().chars().take(300).collect::<String>()
            ));
        }
    }
    let _ = std::fs::remove_dir_all(&base);
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        matrix.case.len(),
        failures.join("\n")
    );
}
