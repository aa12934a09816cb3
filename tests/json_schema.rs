//! Every subcommand's `--json` output against its JSON Schema in `docs/schema/` (schema
//! `hensel-lab/1`, documented in `docs/json.md`), the Python loader of `docs/json.md` on the
//! same outputs, and the canonical order of terms and roots at f64 and at 1000 bits.

mod common;

use common::hensel;
use jsonschema::{Registry, Validator};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

fn schema_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/schema")
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The validator of `docs/schema/<name>.json`, with `common.json` registered under its `$id`
/// (nothing is fetched).
fn validator(name: &str) -> Validator {
    let common = read_json(&schema_dir().join("common.json"));
    let id = common["$id"].as_str().unwrap().to_string();
    let registry = Registry::new()
        .add(id, common)
        .and_then(|r| r.prepare())
        .unwrap_or_else(|e| panic!("common.json: {e}"));
    let schema = read_json(&schema_dir().join(format!("{name}.json")));
    jsonschema::options()
        .with_registry(&registry)
        .build(&schema)
        .unwrap_or_else(|e| panic!("schema {name}: {e}"))
}

fn violations(v: &Validator, doc: &Value) -> Vec<String> {
    v.iter_errors(doc)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect()
}

/// Runs the binary and parses its one JSON document.
fn run_json(args: &[&str]) -> Value {
    let out = hensel().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

/// One invocation per subcommand and per shape of output (exact, float, complex, ball; exact
/// and approximate sqf and gcd), with the schema it must satisfy.
fn cases(report_dir: &Path) -> Vec<(&'static str, Vec<String>)> {
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    // a damage sweep (closed-form evaluator: fast), its two shards merged, and the plot
    let sweep_dir = sweep_dir();
    std::fs::create_dir_all(&sweep_dir).unwrap();
    let spec = sweep_dir.join("tail.toml");
    std::fs::write(
        &spec,
        "format = 1\nalpha_m0 = \"1/1000\"\n[pilot]\ne_plus = [-2, 2]\nf_plus = [-1, 1]\n[[axis]]\nname = \"tail\"\nscale = [\"Php\", \"Pvp\", \"Qh\", \"Qv\", \"Qvv\"]\nfrom = 1\nto = 0.5\nsteps = 4\n",
    )
    .unwrap();
    let sp = |name: &str| sweep_dir.join(name).display().to_string();
    let sweep = |extra: &[&str]| {
        let mut v = s(&[
            "sweep",
            &sp("tail.toml"),
            "--evaluator",
            "half-plane",
            "--json",
        ]);
        v.extend(extra.iter().map(|x| x.to_string()));
        v
    };
    let sweep_cases = vec![
        ("sweep", sweep(&["--plot", &sp("tail.svg")])),
        ("sweep", sweep(&["--shard", "0/2"])),
        ("sweep", sweep(&["--shard", "1/2"])),
        (
            "sweep-merge",
            s(&[
                "sweep",
                "merge",
                &sp("merged.sqlite"),
                &sp("tail.shard-0-of-2.sqlite"),
                &sp("tail.shard-1-of-2.sqlite"),
                "--json",
            ]),
        ),
        (
            "sweep-plot",
            s(&[
                "sweep",
                "plot",
                &sp("merged.sqlite"),
                "--out",
                &sp("merged.svg"),
                "--json",
            ]),
        ),
    ];
    let mut all = vec![
        ("expand", s(&["expand", "(x + 1/3)^2 - x*y", "--json"])),
        (
            "expand",
            s(&["expand", "(x + 1/3)^2", "--field", "mpfr:100", "--json"]),
        ),
        (
            "expand",
            s(&[
                "expand",
                "(1/3 + I)*x - 2",
                "--field",
                "complex-f64",
                "--json",
            ]),
        ),
        (
            "expand",
            s(&["expand", "(x + 1/3)^2", "--field", "ball:64", "--json"]),
        ),
        (
            "expand",
            s(&["expand", "x/3 - 2", "--field", "q-num", "--json"]),
        ),
        ("model", s(&["model", "--json"])),
        ("charpoly", s(&["charpoly", "--json"])),
        (
            "stability",
            s(&[
                "stability",
                "--at",
                "alpha_m0=1/1000",
                "--grid",
                "4",
                "--uncertainty",
                "1",
                "--series-orders",
                "1,2",
                "--json",
            ]),
        ),
        (
            "stability",
            s(&[
                "stability",
                "--at",
                "alpha_m0=1/1000",
                "--region",
                "e_plus=1..2,f_plus=-1..-1/2",
                "--grid",
                "2",
                "--json",
            ]),
        ),
        (
            "series",
            s(&[
                "series",
                "X^2 - 3*X + 2 - u",
                "--params",
                "u",
                "--root",
                "1",
                "--order",
                "4",
                "--field",
                "q",
                "--collisions",
                "1",
                "--json",
            ]),
        ),
        (
            "series",
            s(&[
                "series",
                "X^2 - 3*X + 2 - u",
                "--params",
                "u",
                "--root",
                "1",
                "--order",
                "6",
                "--field",
                "ball:80",
                "--verdict-at",
                "u=1/10",
                "--json",
            ]),
        ),
        (
            "series",
            s(&[
                "series",
                "X^2 + 1 + u",
                "--params",
                "u",
                "--root=0.1 + 1*I",
                "--order",
                "3",
                "--field",
                "complex-mpfr:80",
                "--json",
            ]),
        ),
        (
            "hensel",
            s(&[
                "hensel",
                "(X - 1 - u)*(X + 2 + u^2)",
                "--params",
                "u",
                "--factors",
                "X - 1; X + 2",
                "--order",
                "3",
                "--field",
                "ball:64",
                "--json",
            ]),
        ),
        (
            "hensel-series",
            s(&[
                "hensel-series",
                "(X - b^2 - a*b)*(X^2 - a*(1 + b + a)^2)",
                "--params",
                "a,b",
                "--order",
                "2",
                "--field",
                "ball:128",
                "--json",
            ]),
        ),
        (
            "hensel-series",
            s(&[
                "hensel-series",
                "(X^2-u^2)*(X-u) - u^6 + X^3 - u^2 - u^3*X",
                "--params",
                "u",
                "--order",
                "3",
                "--field",
                "q",
                "--json",
            ]),
        ),
        (
            "hensel-series",
            s(&[
                "hensel-series",
                "(X^2-u^2)*(X-u) - u^6",
                "--params",
                "u",
                "--order",
                "3",
                "--field",
                "q",
                "--json",
            ]),
        ),
        (
            "hensel-series",
            s(&[
                "hensel-series",
                "(X^2-3*u^2)^3 + u^7",
                "--params",
                "u",
                "--order",
                "2",
                "--field",
                "q",
                "--json",
            ]),
        ),
        (
            "hensel-series",
            s(&[
                "hensel-series",
                "X^2 + a",
                "--params",
                "a",
                "--order",
                "2",
                "--field",
                "complex-f64",
                "--json",
            ]),
        ),
        (
            "hensel-factors",
            s(&[
                "hensel-factors",
                "(X - u)*(X - 2*u)*(X - u^2) + u^7",
                "--params",
                "u",
                "--order",
                "2",
                "--json",
            ]),
        ),
        (
            "hensel-factors",
            s(&[
                "hensel-factors",
                "(X - u - v)*(X^2 - u*v) + u^2*v^2",
                "--params",
                "u,v",
                "--factors",
                "Y - u - v; Y^2 - u*v",
                "--order",
                "2",
                "--field",
                "ball:128",
                "--json",
            ]),
        ),
        (
            "perturb",
            s(&[
                "perturb",
                "--at",
                "alpha_m0=1/1000",
                "--order",
                "1",
                "--json",
            ]),
        ),
        ("sqf", s(&["sqf", "(x - 1)^3*(x + 2)", "--json"])),
        (
            "sqf",
            s(&[
                "sqf",
                "(x - 1)^2*(x + 1)",
                "--approx",
                "--prec",
                "80",
                "--json",
            ]),
        ),
        (
            "sqf",
            s(&[
                "sqf",
                "x^4 - x^3 - 3*x^2 + 5*x - 2.000000001",
                "--approx",
                "--json",
                "--noise",
            ]),
        ),
        ("factor", s(&["factor", "2*x^4 - 2", "--json"])),
        ("factor", s(&["factor", "(x*y + 1)*(x - y^2)^2", "--json"])),
        ("gcd", s(&["gcd", "x^2 - 1", "x^2 + 2*x + 1", "--json"])),
        (
            "gcd",
            s(&[
                "gcd",
                "x^2 - 1",
                "x^2 + 2.000001*x + 1",
                "--tol",
                "1e-4",
                "--field",
                "f64",
                "--json",
            ]),
        ),
        // complex coefficients (`I` the imaginary unit in the complex fields)
        (
            "gcd",
            s(&[
                "gcd",
                "(x - I)*(x - 2) + 1/10^9*x",
                "(x - I)*(x + 3*I)",
                "--tol",
                "1e-6",
                "--field",
                "complex-mpfr:96",
                "--json",
            ]),
        ),
        (
            "sqf",
            s(&[
                "sqf",
                "(x - I)^3*(x + 1/2)^2 + 1/10^12*x",
                "--approx",
                "--noise",
                "1e-10",
                "--field",
                "complex-f64",
                "--json",
            ]),
        ),
        ("roots", s(&["roots", "x^3 - 2", "--json"])),
        ("roots", s(&["roots", "x^4 + 1", "--f64", "--json"])),
        // a cluster f64 cannot split: the output names isolating_precision_bits
        (
            "roots",
            s(&[
                "roots",
                "((x-1)^2+1)*((x-1-1/1000000000)^2+1)",
                "--f64",
                "--json",
            ]),
        ),
        (
            "study-cancellation",
            s(&[
                "study",
                "cancellation",
                "--stage",
                "sqf",
                "(X - 1)^2*(X + 2)",
                "--precisions",
                "f64,q",
                "--json",
            ]),
        ),
        ("study-problem-a", s(&["study", "problem-a", "--json"])),
        (
            "reproduce",
            vec![
                "reproduce".into(),
                "--quick".into(),
                "--out".into(),
                report_dir.display().to_string(),
                "--json".into(),
            ],
        ),
    ];
    all.extend(sweep_cases);
    all
}

/// The directory of the sweep cases.
fn sweep_dir() -> PathBuf {
    std::env::temp_dir().join(format!("hensel-json-schema-sweep-{}", std::process::id()))
}

/// Every subcommand's output, run once (the reproduce report goes to a temporary directory).
fn outputs() -> Vec<(&'static str, Vec<String>, Value)> {
    let dir = std::env::temp_dir().join(format!("hensel-json-schema-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let got = cases(&dir)
        .into_iter()
        .map(|(schema, args)| {
            let refs: Vec<&str> = args.iter().map(String::as_str).collect();
            let v = run_json(&refs);
            (schema, args, v)
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(sweep_dir());
    got
}

#[test]
fn every_subcommand_output_matches_its_schema_and_loads_in_python() {
    let outs = outputs();
    // every subcommand with --json is covered
    let covered: std::collections::BTreeSet<&str> = outs.iter().map(|o| o.0).collect();
    let files: std::collections::BTreeSet<String> = std::fs::read_dir(schema_dir())
        .unwrap()
        .map(|e| {
            e.unwrap()
                .file_name()
                .to_string_lossy()
                .replace(".json", "")
        })
        .filter(|n| n != "common")
        .collect();
    assert_eq!(
        covered
            .iter()
            .map(|s| s.to_string())
            .collect::<std::collections::BTreeSet<_>>(),
        files
    );
    for (name, args, doc) in &outs {
        let v = validator(name);
        let errs = violations(&v, doc);
        assert!(errs.is_empty(), "{args:?} against {name}.json: {errs:#?}");
        let command = args[0].clone()
            + if args[0] == "study"
                || (args[0] == "sweep" && ["merge", "plot"].contains(&args[1].as_str()))
            {
                " ".to_string() + &args[1]
            } else {
                String::new()
            }
            .as_str();
        assert_eq!(doc["command"], command.as_str(), "{args:?}");
    }
    python_loader(&outs);
}

/// The schemas reject what they must: a missing envelope, a float where a number string is
/// required, an old-style polynomial string, a complex number as text.
#[test]
fn schemas_reject_floats_and_missing_envelopes() {
    let expand = validator("expand");
    let good = json!({
        "schema": "hensel-lab/1", "command": "expand", "field": "mpfr:100", "precision_bits": 100,
        "poly": {"vars": ["x"], "terms": [{"exp": [1], "coeff": "3.3333333333333333333333333333346e-1"}], "text": "x"},
        "accuracy": {"exact": false, "relative_error_bound": "3.94430e-31", "method": "m"},
    });
    assert!(
        violations(&expand, &good).is_empty(),
        "{:?}",
        violations(&expand, &good)
    );
    let mut no_envelope = good.clone();
    no_envelope.as_object_mut().unwrap().remove("schema");
    assert!(!expand.is_valid(&no_envelope));
    let mut other_version = good.clone();
    other_version["schema"] = json!("hensel-lab/2");
    assert!(!expand.is_valid(&other_version));
    let mut no_bits = good.clone();
    no_bits.as_object_mut().unwrap().remove("precision_bits");
    assert!(!expand.is_valid(&no_bits));
    let mut float_coeff = good.clone();
    float_coeff["poly"]["terms"][0]["coeff"] = json!(0.3333333333333333);
    assert!(!expand.is_valid(&float_coeff));
    let mut float_bound = good.clone();
    float_bound["accuracy"]["relative_error_bound"] = json!(3.9443e-31);
    assert!(!expand.is_valid(&float_bound));
    let mut float_anywhere = good.clone();
    float_anywhere["extra"] = json!({"deep": [1.5]});
    assert!(!expand.is_valid(&float_anywhere));
    let mut string_poly = good.clone();
    string_poly["poly"] = json!("x");
    assert!(!expand.is_valid(&string_poly));
    let mut text_complex = good.clone();
    text_complex["poly"]["terms"][0]["coeff"] = json!("(1 + 2*I)");
    assert!(!expand.is_valid(&text_complex));
    // the roots schema: numbers as strings
    let roots = validator("roots");
    let root = json!({"re": "1.2599210498948731647672106072782e0", "im": "0", "radius": "1.2e-31",
        "multiplicity": 1, "kind": "isolated", "is_real": true, "certified_digits": "31.2", "certified": true});
    let doc = json!({"schema": "hensel-lab/1", "command": "roots", "field": "mpfr:128", "precision_bits": 128,
        "var": "x", "degree": 1, "target_digits": 30, "all_certified": true, "method": "m", "roots": [root]});
    assert!(roots.is_valid(&doc), "{:?}", violations(&roots, &doc));
    let mut float_re = doc.clone();
    float_re["roots"][0]["re"] = json!(1.2599210498948732);
    assert!(!roots.is_valid(&float_re));
}

/// The order of terms depends only on the exponents: identical at f64 and at 1000 bits.
#[test]
fn term_order_is_the_same_at_f64_and_1000_bits() {
    let exps = |v: &Value| -> Vec<Value> {
        v["poly"]["terms"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["exp"].clone())
            .collect()
    };
    let text = "3*x*y^2 + x^3 - 1/3 + y + x^2*y - 7/11*x";
    let f = run_json(&["expand", text, "--field", "f64", "--json"]);
    let m = run_json(&["expand", text, "--field", "mpfr:1000", "--json"]);
    // total degree descending, then lexicographic descending: worked out by hand
    let expected = json!([[3, 0], [2, 1], [1, 2], [1, 0], [0, 1], [0, 0]]);
    assert_eq!(Value::Array(exps(&f)), expected);
    assert_eq!(Value::Array(exps(&m)), expected);
}

/// The canonical root order of docs/json.md is the same at f64 and at 1000 bits.
#[test]
fn root_order_is_the_same_at_f64_and_1000_bits() {
    // roots of x^4 + 1: e^{±iπ/4}, e^{±3iπ/4}; the canonical order is by real part, then the
    // negative imaginary part first
    let key = |v: &Value| -> Vec<(i32, i32)> {
        v["roots"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                let re: f64 = r["re"].as_str().unwrap().parse().unwrap();
                let im: f64 = r["im"].as_str().unwrap().parse().unwrap();
                (re.signum() as i32, im.signum() as i32)
            })
            .collect()
    };
    let rf = run_json(&["roots", "x^4 + 1", "--f64", "--json"]);
    let rm = run_json(&["roots", "x^4 + 1", "--prec", "1000", "--json"]);
    // the documented order: real part ascending, within a pair the negative imaginary part first
    let documented = vec![(-1, -1), (-1, 1), (1, -1), (1, 1)];
    assert_eq!(key(&rm), documented, "1000 bits");
    assert_eq!(key(&rf), documented, "f64");
}

/// What the test asks of a loaded document: the envelope, and no number left as a string.
const CHECK: &str = r#"
def check_loaded(doc):
    assert doc["schema"] == SCHEMA and doc["command"], doc.get("command")
    def walk(v, key=None):
        if isinstance(v, Poly):
            for c in v.terms.values():
                assert not isinstance(c, str), (v.text, c)
                walk(c)
        elif isinstance(v, str):
            assert key in TEXT_KEYS or not NUMBER.match(v), (key, v)
        elif isinstance(v, dict):
            for k, x in v.items():
                walk(x, k)
        elif isinstance(v, (list, tuple)):
            for x in v:
                walk(x)
        else:
            assert v is None or isinstance(v, (bool, int, float, Fraction)), (key, v)
    walk(doc)
"#;

/// The loader of docs/json.md, extracted from the doc and run by python3 on every output.
fn python_loader(outs: &[(&'static str, Vec<String>, Value)]) {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/json.md"))
        .unwrap();
    let start = doc
        .find("```python\n")
        .expect("docs/json.md has a ```python block")
        + "```python\n".len();
    let end = start + doc[start..].find("```").unwrap();
    let loader = &doc[start..end];
    if std::process::Command::new("python3")
        .arg("--version")
        .output()
        .is_err()
    {
        println!("python3 not found: the loader of docs/json.md is not run");
        return;
    }
    let dir = std::env::temp_dir().join(format!("hensel-json-loader-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let script = dir.join("loader.py");
    std::fs::write(
        &script,
        format!(
            "{loader}\n{CHECK}\nimport sys\nfor path in sys.argv[1:]:\n    with open(path) as f:\n        doc = load(f.read())\n    check_loaded(doc)\nprint('loaded', len(sys.argv) - 1)\n"
        ),
    )
    .unwrap();
    let mut paths = Vec::new();
    for (i, (_, _, v)) in outs.iter().enumerate() {
        let p = dir.join(format!("out{i}.json"));
        std::fs::write(&p, v.to_string()).unwrap();
        paths.push(p);
    }
    let out = std::process::Command::new("python3")
        .arg(&script)
        .args(&paths)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        out.status.success(),
        "the loader of docs/json.md failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        format!("loaded {}", outs.len())
    );
}
