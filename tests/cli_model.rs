//! `model` and `charpoly` end to end.

mod common;

use common::{fixture, hensel, json_of};

#[test]
fn charpoly_json_has_poly_and_factors() {
    let v = json_of(&["charpoly", "--json"]);
    let f = fixture();
    let ours = hensel_lab::poly::parse_exact(v["poly"]["text"].as_str().unwrap()).unwrap();
    let theirs = hensel_lab::poly::parse_exact(f["charpoly"].as_str().unwrap()).unwrap();
    assert!(ours.eq_exact(&theirs));
    let factors = v["factors"].as_array().unwrap();
    assert_eq!(factors.len(), 2);
    let names: Vec<&str> = v["blocks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["name"].as_str().unwrap())
        .collect();
    assert!(names.contains(&"Lat") && names.contains(&"Lon"));
}

#[test]
fn charpoly_at_a_point_is_exact() {
    let v = json_of(&[
        "charpoly",
        "--at",
        "alpha_m0=1/1000,e_plus=0,f_plus=0",
        "--json",
    ]);
    let f = fixture();
    let p = hensel_lab::poly::parse_exact(v["poly"]["text"].as_str().unwrap()).unwrap();
    let u = p.to_univariate(p.vars().require("X").unwrap());
    for (i, s) in f["c_at_am_0.001"]["exact"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
    {
        let q = hensel_lab::poly::parse_exact(s.as_str().unwrap())
            .unwrap()
            .constant_term();
        assert_eq!(u.coeff(8 - i).constant_term(), q);
    }
    let out = hensel()
        .args(["charpoly", "--at", "beta=1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("beta"));
}

#[test]
fn model_shows_constants_and_matrix() {
    let v = json_of(&["model", "--json"]);
    assert_eq!(v["constant_set"], "paper");
    let c = &v["constants"][0];
    assert_eq!(c["name"], "Lp");
    assert_eq!(c["used"], "11/10");
    assert_eq!(v["matrix"][0][0]["text"], "-39/5000"); // −2D'
    assert_eq!(v["matrix"][6][8]["text"], "-883/100*alpha_m0"); // −am·Q'_o
    let d = json_of(&["model", "--constants", "derived", "--json"]);
    assert_eq!(d["constants"][0]["used"], d["constants"][0]["derived"]);
    let s = json_of(&["model", "--symbolic", "--json"]);
    assert_eq!(s["matrix"][6][1]["text"], "alpha_m0*Ap + Qvv"); // misprint 1 corrected: A', not L'
}

#[test]
fn aircraft_file_errors_name_the_field() {
    let dir = std::env::temp_dir().join(format!("hensel-model-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    let text = hensel_lab::model::PAPER_AIRCRAFT_TOML
        .replace("inertia_yaw = 4.8e7", "inertia_yaw = \"heavy\"");
    std::fs::write(&path, text).unwrap();
    let out = hensel()
        .args(["model", "--aircraft", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("physical.inertia_yaw"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn charpoly_of_a_matrix_file() {
    let dir = std::env::temp_dir().join(format!("hensel-mat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("m.txt");
    // [[a, 1], [1, a]]: det(xI − A) = (x − a)^2 − 1
    std::fs::write(&path, "2 2\na, 1\n1, a\n").unwrap();
    let v = json_of(&["charpoly", "--matrix", path.to_str().unwrap(), "--json"]);
    let p = hensel_lab::poly::parse_exact(v["poly"]["text"].as_str().unwrap()).unwrap();
    let expected = hensel_lab::poly::parse_exact("(x - a)^2 - 1").unwrap();
    assert!(p.eq_exact(&expected));
    let v = json_of(&[
        "charpoly",
        "--matrix",
        path.to_str().unwrap(),
        "--var",
        "t",
        "--json",
    ]);
    assert!(v["poly"]["text"].as_str().unwrap().contains("t^2"));
    std::fs::write(&path, "2 2\na, 1\n1, (a\n").unwrap();
    let out = hensel()
        .args(["charpoly", "--matrix", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 3, column 6"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn help_on_model_and_charpoly() {
    for sub in ["model", "charpoly"] {
        let out = hensel().args([sub, "--help"]).output().unwrap();
        assert!(out.status.success());
    }
}
