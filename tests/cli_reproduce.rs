//! `reproduce`: the report is written atomically, never over a directory that is not a
//! previous report, and its statuses are the expected ones.

use assert_cmd::Command;

#[test]
fn reproduce_writes_the_report() {
    let base = std::env::temp_dir().join(format!("hensel-reproduce-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&base).unwrap();
    let out = base.join("out");
    let run = |dir: &std::path::Path| {
        Command::cargo_bin("hensel-lab")
            .unwrap()
            .args(["reproduce", "--out", dir.to_str().unwrap()])
            .output()
            .unwrap()
    };
    let r = run(&out);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let items = json["items"].as_array().unwrap();
    assert!(items.len() >= 50);
    for i in items {
        for k in ["id", "paper", "ours", "status", "note"] {
            assert!(i[k].is_string(), "{k} missing in {i}");
        }
        assert!(["reproduced", "differs", "misprint"].contains(&i["status"].as_str().unwrap()));
    }
    let status = |id: &str| {
        items
            .iter()
            .find(|i| i["id"] == id)
            .map(|i| i["status"].as_str().unwrap().to_string())
    };
    assert_eq!(status("4.1/roots/0.0002192").as_deref(), Some("misprint"));
    assert_eq!(status("4.16/X*am").as_deref(), Some("reproduced"));
    assert_eq!(
        status("4.1/series(-0.003371)/f^3").as_deref(),
        Some("reproduced")
    );
    assert!(
        std::fs::read_to_string(out.join("report.md"))
            .unwrap()
            .contains("| 4.1/C(X,0.001,0,0)/X^3 | 1.491 |")
    );
    // a second run replaces the previous report
    assert!(run(&out).status.success());
    // a directory that is not a report is never overwritten
    let foreign = base.join("mine");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("notes.txt"), "keep me").unwrap();
    let r = run(&foreign);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(foreign.join("notes.txt")).unwrap(),
        "keep me"
    );
    std::fs::remove_dir_all(&base).unwrap();
}
