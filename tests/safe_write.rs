//! Safe writes (`hensel_lab::safe_write`): only regular files and recognised report
//! directories are replaced, everything else is refused with its kind named; writes are
//! atomic with unique temporaries that never survive; stale temporaries of dead runs are
//! removed; the destination is checked before computing; an interruption leaves nothing.

use assert_cmd::Command;
use hensel_lab::safe_write::{OutputFile, PathKind, ReportDir};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const MARKER: &str = ".hensel-lab-report";

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hensel-safe-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The names in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn message(r: hensel_lab::Result<impl std::fmt::Debug>) -> String {
    r.expect_err("expected a refusal").to_string()
}

fn mkfifo(path: &Path) {
    let ok = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap()
        .success();
    assert!(ok, "mkfifo {}", path.display());
}

#[test]
fn a_file_is_written_whole_and_replaced_only_with_force() {
    let dir = scratch("file");
    let f = dir.join("a.csv");
    OutputFile::prepare(&f, false)
        .unwrap()
        .write(b"one\n")
        .unwrap();
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "one\n");
    let e = message(OutputFile::prepare(&f, false));
    assert!(e.contains("exists; pass --force"), "{e}");
    OutputFile::prepare(&f, true)
        .unwrap()
        .write(b"two\n")
        .unwrap();
    assert_eq!(std::fs::read_to_string(&f).unwrap(), "two\n");
    // nothing but the file: the temporaries and the writability probe are gone
    assert_eq!(listing(&dir), ["a.csv"]);
    assert!(hensel_lab::safe_write::registered_temporaries().is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn replacing_keeps_the_permissions_of_the_file() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("perm");
    let f = dir.join("a.csv");
    std::fs::write(&f, "old").unwrap();
    std::fs::set_permissions(&f, std::fs::Permissions::from_mode(0o640)).unwrap();
    OutputFile::prepare(&f, true)
        .unwrap()
        .write(b"new")
        .unwrap();
    let mode = std::fs::metadata(&f).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn force_never_replaces_a_symlink_fifo_device_or_directory() {
    let dir = scratch("special");
    let target = dir.join("target.csv");
    std::fs::write(&target, "keep").unwrap();
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let dangling = dir.join("dangling.csv");
    std::os::unix::fs::symlink(dir.join("nowhere"), &dangling).unwrap();
    let fifo = dir.join("fifo");
    mkfifo(&fifo);
    let sub = dir.join("sub");
    std::fs::create_dir(&sub).unwrap();
    let cases: [(&Path, &str); 5] = [
        (&link, "is a symbolic link"),
        (&dangling, "is a symbolic link"),
        (&fifo, "is a FIFO"),
        (Path::new("/dev/null"), "is a character device"),
        (&sub, "is a directory"),
    ];
    for (path, kind) in cases {
        let e = message(OutputFile::prepare(path, true));
        assert!(
            e.contains(kind) && e.contains(&path.display().to_string()),
            "{}: {e}",
            path.display()
        );
    }
    // the link, the FIFO and the link's target are untouched
    assert_eq!(PathKind::of(&link).unwrap(), PathKind::Symlink);
    assert_eq!(PathKind::of(&fifo).unwrap(), PathKind::Fifo);
    assert_eq!(
        PathKind::of(Path::new("/dev/null")).unwrap(),
        PathKind::CharDevice
    );
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "keep");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_destination_that_changes_during_the_computation_is_refused_at_write_time() {
    let dir = scratch("race");
    let f = dir.join("a.csv");
    let prepared = OutputFile::prepare(&f, true).unwrap();
    std::os::unix::fs::symlink(dir.join("elsewhere"), &f).unwrap();
    let e = message(prepared.write(b"x"));
    assert!(e.contains("symbolic link"), "{e}");
    assert!(!dir.join("elsewhere").exists());
    assert_eq!(listing(&dir), ["a.csv"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_parent_must_exist_be_a_directory_and_accept_files() {
    let dir = scratch("parent");
    let e = message(OutputFile::prepare(&dir.join("no/such/a.csv"), false));
    assert!(e.contains("does not exist"), "{e}");
    std::fs::write(dir.join("plain"), "").unwrap();
    let e = message(OutputFile::prepare(&dir.join("plain/a.csv"), false));
    assert!(e.contains("not a directory"), "{e}");
    let e = message(ReportDir::prepare(&dir.join("no/out"), MARKER));
    assert!(e.contains("does not exist"), "{e}");
    // a directory that refuses new entries: /proc accepts no files, even for root
    let e = message(OutputFile::prepare(
        Path::new("/proc/hensel-lab.csv"),
        false,
    ));
    assert!(e.contains("cannot write into the output directory"), "{e}");
    let e = message(ReportDir::prepare(Path::new("/proc/hensel-out"), MARKER));
    assert!(e.contains("cannot write into the output directory"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn stale_temporaries_of_dead_runs_are_removed_and_live_ones_kept() {
    let dir = scratch("stale");
    // pid 2^22 + 1 is above Linux's largest pid (4194304): certainly not running
    let dead = 4_194_305u32;
    let stale = [
        format!(".a.csv.hensel-tmp-{dead}-0-0badf00d"),
        format!(".out.hensel-old-{dead}-7-deadbeef"),
        format!(".a.csv.tmp-{dead}"),
        format!(".a.csv.old-{dead}"),
    ];
    for s in &stale {
        std::fs::write(dir.join(s), "partial").unwrap();
    }
    std::fs::create_dir(dir.join(format!(".out.hensel-tmp-{dead}-1-00000001"))).unwrap();
    std::fs::write(
        dir.join(format!(".out.hensel-tmp-{dead}-1-00000001/report.md")),
        "half",
    )
    .unwrap();
    // a running process (pid 1) and a look-alike that is not ours stay
    let kept = [
        ".a.csv.hensel-tmp-1-0-0badf00d".to_string(),
        format!(".other.tmp-{dead}"),
        "notes.txt".to_string(),
    ];
    for k in &kept {
        std::fs::write(dir.join(k), "x").unwrap();
    }
    let prepared = OutputFile::prepare(&dir.join("a.csv"), false).unwrap();
    assert_eq!(prepared.notes().len(), 5, "{:?}", prepared.notes());
    for n in prepared.notes() {
        assert!(n.contains(&format!("left by process {dead}")), "{n}");
    }
    let mut expected = kept.to_vec();
    expected.sort();
    assert_eq!(listing(&dir), expected);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_report_directory_replaces_only_a_previous_report() {
    let dir = scratch("report");
    let out = dir.join("out");
    let fill = |text: &'static str| {
        move |tmp: &Path| -> hensel_lab::Result<()> {
            std::fs::write(tmp.join("report.md"), text).unwrap();
            Ok(())
        }
    };
    ReportDir::prepare(&out, MARKER)
        .unwrap()
        .write(fill("first"))
        .unwrap();
    assert_eq!(listing(&out), [MARKER, "report.md"]);
    ReportDir::prepare(&out, MARKER)
        .unwrap()
        .write(fill("second"))
        .unwrap();
    assert_eq!(
        std::fs::read_to_string(out.join("report.md")).unwrap(),
        "second"
    );
    assert_eq!(listing(&dir), ["out"]);
    // a failing fill leaves the previous report and no temporary
    let failed = ReportDir::prepare(&out, MARKER).unwrap().write(|tmp| {
        std::fs::write(tmp.join("report.md"), "partial").unwrap();
        Err(hensel_lab::Error::invalid("disk full (simulated)"))
    });
    assert!(failed.is_err());
    assert_eq!(
        std::fs::read_to_string(out.join("report.md")).unwrap(),
        "second"
    );
    assert_eq!(listing(&dir), ["out"]);
    // not a report: a plain directory, a file, a symlink to a report, a FIFO
    let plain = dir.join("plain");
    std::fs::create_dir(&plain).unwrap();
    std::fs::write(plain.join("mine.txt"), "mine").unwrap();
    let e = message(ReportDir::prepare(&plain, MARKER));
    assert!(e.contains("not a hensel-lab report directory"), "{e}");
    let link = dir.join("link");
    std::os::unix::fs::symlink(&out, &link).unwrap();
    let e = message(ReportDir::prepare(&link, MARKER));
    assert!(e.contains("is a symbolic link"), "{e}");
    let fifo = dir.join("fifo");
    mkfifo(&fifo);
    let e = message(ReportDir::prepare(&fifo, MARKER));
    assert!(e.contains("is a FIFO"), "{e}");
    let e = message(ReportDir::prepare(&plain.join("mine.txt"), MARKER));
    assert!(e.contains("is a regular file"), "{e}");
    // a marker that is not a regular file does not make a report
    let fake = dir.join("fake");
    std::fs::create_dir_all(fake.join(MARKER)).unwrap();
    let e = message(ReportDir::prepare(&fake, MARKER));
    assert!(e.contains("not a hensel-lab report directory"), "{e}");
    assert_eq!(listing(&plain), ["mine.txt"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn hensel() -> Command {
    Command::cargo_bin("hensel-lab").unwrap()
}

#[test]
fn reproduce_refuses_a_bad_out_at_once() {
    let dir = scratch("cli-out");
    std::fs::write(dir.join("file"), "mine").unwrap();
    std::fs::create_dir(dir.join("plain")).unwrap();
    std::os::unix::fs::symlink(dir.join("plain"), dir.join("link")).unwrap();
    mkfifo(&dir.join("fifo"));
    let report = dir.join("report");
    std::fs::create_dir(&report).unwrap();
    std::fs::write(report.join(MARKER), "").unwrap();
    let cases = [
        ("file", "is a regular file"),
        ("plain", "not a hensel-lab report directory"),
        ("link", "is a symbolic link"),
        ("fifo", "is a FIFO"),
        ("no/such/dir", "does not exist"),
        (".", "not a hensel-lab report directory"),
    ];
    for (out, expected) in cases {
        let started = Instant::now();
        let r = hensel()
            .current_dir(&dir)
            .args(["reproduce", "--quick", "--out", out])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{out}: {err}");
        assert!(err.contains(expected), "{out}: {err}");
        // refused before the computation, which takes seconds
        assert!(started.elapsed() < Duration::from_secs(3), "{out}: slow");
    }
    // `--out .` inside a report (or `..` from inside one) is refused, no hidden report nests
    for (cwd, out) in [(&report, "."), (&report, "../report")] {
        let r = hensel()
            .current_dir(cwd)
            .args(["reproduce", "--quick", "--out", out])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{out}: {err}");
        assert!(err.contains("current directory"), "{out}: {err}");
    }
    assert_eq!(listing(&report), [MARKER]);
    assert_eq!(std::fs::read_to_string(dir.join("file")).unwrap(), "mine");
    assert_eq!(
        listing(&dir),
        ["fifo", "file", "link", "plain", "report"],
        "nothing else was created"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn study_csv_refuses_special_files_before_computing() {
    let dir = scratch("cli-csv");
    std::fs::write(dir.join("m.txt"), "2 2\na, 1/3\n1, a + 1/7\n").unwrap();
    mkfifo(&dir.join("fifo"));
    std::os::unix::fs::symlink(dir.join("m.txt"), dir.join("link.csv")).unwrap();
    for (csv, expected) in [
        ("fifo", "is a FIFO"),
        ("link.csv", "is a symbolic link"),
        ("/dev/null", "is a character device"),
        ("no/a.csv", "does not exist"),
        ("m.txt", "exists; pass --force"),
    ] {
        let r = hensel()
            .current_dir(&dir)
            .args([
                "study",
                "cancellation",
                "--stage",
                "charpoly",
                "--matrix",
                "m.txt",
                "--precisions",
                "f64,q",
                "--csv",
                csv,
            ])
            .args(if csv == "m.txt" {
                vec![]
            } else {
                vec!["--force"]
            })
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{csv}: {err}");
        assert!(err.contains(expected), "{csv}: {err}");
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("m.txt")).unwrap(),
        "2 2\na, 1/3\n1, a + 1/7\n"
    );
    assert_eq!(listing(&dir), ["fifo", "link.csv", "m.txt"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// SIGINT during the computation of (the full) `reproduce`: exit 130 (128 + 2), no report, no
/// temporary; SIGTERM likewise with 143.
#[test]
fn an_interrupted_reproduce_leaves_nothing() {
    for (signal, code) in [("-INT", 130), ("-TERM", 143)] {
        let dir = scratch(&format!("interrupt{signal}"));
        let bin = assert_cmd::cargo::cargo_bin("hensel-lab");
        let child = std::process::Command::new(bin)
            .current_dir(&dir)
            .args(["reproduce", "--out", "out"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // the handler is installed before the work starts; the full work takes many seconds
        std::thread::sleep(Duration::from_millis(700));
        let killed = std::process::Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(code), "{signal}: {err}");
        assert!(err.contains("interrupted"), "{signal}: {err}");
        assert!(listing(&dir).is_empty(), "{signal}: {:?}", listing(&dir));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn a_panic_while_writing_a_report_leaves_no_temporary() {
    let dir = scratch("panic");
    let out = dir.join("out");
    let target = ReportDir::prepare(&out, MARKER).unwrap();
    let unwound = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        target.write(|tmp| {
            std::fs::write(tmp.join("report.md"), "partial").unwrap();
            panic!("a bug in the report writer (simulated)");
        })
    }));
    assert!(unwound.is_err());
    assert!(listing(&dir).is_empty(), "{:?}", listing(&dir));
    // the writer is usable afterwards (the lock is not left poisoned for good)
    ReportDir::prepare(&out, MARKER)
        .unwrap()
        .write(|tmp| {
            std::fs::write(tmp.join("report.md"), "whole").unwrap();
            Ok(())
        })
        .unwrap();
    assert_eq!(listing(&out), [MARKER, "report.md"]);
    assert!(hensel_lab::safe_write::registered_temporaries().is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}
