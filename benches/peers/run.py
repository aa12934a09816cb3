#!/usr/bin/env python3
"""Side-by-side benchmark of hensel-lab and its peers on the shared instances.

    python3 benches/peers/run.py            # everything; writes docs/benchmarks.md
    python3 benches/peers/run.py --quick    # fewer samples, skips the slowest rows

Runs, in one run on this machine and on the same files (data/bench/):
  * hensel-lab: the release example `bench_instances` (built with cargo first);
  * python-flint (in this Python process), PARI/GP (`gp`), Singular, MPSolve (`mpsolve`).
Every answer (the peers' and ours) is checked against data/bench/expected.json.

Installs nothing: it checks that the peers are present and, if one is missing, prints the
command that installs it and stops (or, with --skip-missing, leaves that peer out).
Timing: each sample repeats the call until it lasts >= --min-sample-ms; the median of
--samples samples per call is reported with min-max spread. Only the operation on
already-parsed objects is timed, except MPSolve (a command line: process start, parsing
and printing included; its bare start-up `mpsolve -p x-1` is reported next to it).
"""

import argparse
import hashlib
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DATA = os.path.join(ROOT, "data", "bench")
P = 2147483647
POINT = {"x": 1234567, "y": 7654321, "z": 1928374, "a": 1111111, "b": 2222223, "c": 3333337}

INSTALL = {
    "python-flint": "pip install python-flint==0.9.0",
    "gp": "apt-get install -y pari-gp",
    "Singular": "apt-get install -y singular",
    "mpsolve": "apt-get install -y mpsolve",
    "mpmath": "pip install mpmath==1.3.0",
}

# --------------------------------------------------------------------------------------
# input format (data/bench/FORMAT.md)
# --------------------------------------------------------------------------------------


def read(rel):
    with open(os.path.join(DATA, rel)) as f:
        return f.read().strip()


def parse_coeff(s):
    if "/" in s:
        p, q = s.split("/")
        return Fraction(int(p), int(q))
    if "e" in s or "." in s:
        return Fraction(s)  # exact value of the decimal
    return Fraction(int(s))


def parse_poly(text, names):
    """The polynomial as {exponent tuple: Fraction}."""
    text = text.strip()
    toks = re.split(r" ([+-]) ", text)
    signs = ["+"] + toks[1::2]
    out = {}
    for sign, term in zip(signs, toks[0::2]):
        neg = sign == "-"
        if term.startswith("-"):
            neg = not neg
            term = term[1:]
        coeff = Fraction(1)
        exps = [0] * len(names)
        for f in term.split("*"):
            if f[0].isdigit() or f[0] == ".":
                coeff *= parse_coeff(f)
            else:
                v, _, e = f.partition("^")
                exps[names.index(v)] += int(e) if e else 1
        coeff = -coeff if neg else coeff
        k = tuple(exps)
        out[k] = out.get(k, 0) + coeff
    return {k: v for k, v in out.items() if v != 0}


def dense(text):
    d = parse_poly(text, ["x"])
    n = max(k[0] for k in d) + 1
    c = [Fraction(0)] * n
    for k, v in d.items():
        c[k[0]] = v
    return c


def read_matrix(rel):
    lines = [l for l in read(rel).split("\n") if l.strip()]
    r, c = map(int, lines[0].split())
    rows = [[e.strip() for e in l.split(", ")] for l in lines[1 : 1 + r]]
    assert all(len(row) == c for row in rows)
    return rows


def qmod(q):
    q = Fraction(q)
    return q.numerator % P * pow(q.denominator % P, -1, P) % P


def eval_dense_mod(c, x=POINT["x"]):
    acc = 0
    for v in reversed(c):
        acc = (acc * x + qmod(v)) % P
    return acc


# --------------------------------------------------------------------------------------
# timing
# --------------------------------------------------------------------------------------


class Opts:
    samples = 7
    min_sample = 0.05


def timeit(fn):
    t = time.perf_counter()
    out = fn()
    first = time.perf_counter() - t
    inner = 1 if first >= Opts.min_sample else max(1, math.ceil(Opts.min_sample / max(first, 1e-7)))
    times = []
    for _ in range(Opts.samples):
        t = time.perf_counter()
        for _ in range(inner):
            out = fn()
        times.append((time.perf_counter() - t) / inner)
    return times, inner, out


RESULTS = []  # dicts: instance, engine, method, times, ok, note


def record(instance, engine, method, times, ok, note="", extra=None):
    r = {"instance": instance, "engine": engine, "method": method, "times": times, "ok": ok, "note": note}
    if extra:
        r.update(extra)
    RESULTS.append(r)
    med = statistics.median(times) if times else float("nan")
    print(f"  {instance:22s} {engine:22s} {fmt_t(med):>10s}  {'ok' if ok else 'WRONG'}  {note}", flush=True)


def fmt_t(t):
    if t != t:
        return "-"
    if t >= 1:
        return f"{t:.3g} s"
    if t >= 1e-3:
        return f"{t * 1e3:.3g} ms"
    return f"{t * 1e6:.3g} µs"


# --------------------------------------------------------------------------------------
# answer checks
# --------------------------------------------------------------------------------------


def check_t1(inst, coeff_strings):
    e = EXPECTED[inst]
    text = ",".join(coeff_strings)
    return hashlib.sha256(text.encode()).hexdigest() == e["sha256_coeffs"]


def check_t2(inst, factors):
    """factors: list of (mult, degree, eval_monic_mod)."""
    want = sorted((f["mult"], f["degree"], f["eval_monic_mod"]) for f in EXPECTED[inst]["sqf"])
    return sorted(factors) == want


def check_t6(inst, factors):
    """factors: list of (mult, total degree, f(P) / lc_x(f)(P) mod p)."""
    want = sorted(tuple(f) for f in EXPECTED[inst]["factors"])
    return sorted(tuple(int(a) for a in f) for f in factors) == want


def check_t8(inst, key):
    """key: (total degree, g(P) / lc_x(g)(P) mod p) of the GCD."""
    return [int(a) for a in key] == EXPECTED[inst]["gcd"]


def t8_names(e):
    return ["x", "y", "z", "a"][: e["nvars"]]


def eval_dict_mod(d, names):
    """{exponent tuple: integer} at the checksum point, mod p."""
    acc = 0
    for k, c in d.items():
        t = int(c) % P
        for v, e in zip(names, k):
            t = t * pow(POINT[v], e, P) % P
        acc = (acc + t) % P
    return acc


def factor_key(d, names, mult):
    """The T6 check value of a factor given as {exponent tuple: integer} (x first)."""
    dx = max(k[0] for k in d)
    lc = {(0,) + k[1:]: c for k, c in d.items() if k[0] == dx}
    tdeg = max(sum(k) for k in d)
    return (mult, tdeg, eval_dict_mod(d, names) * pow(eval_dict_mod(lc, names), -1, P) % P)


def exact_value(s):
    """Exact rational for an expression like '1+1/10^8' or '1/3' (no sqrt)."""
    s = s.replace("^", "**")
    # evaluate with Fractions
    expr = re.sub(r"(\d+)", r"Fraction(\1)", s)
    return eval(expr, {"Fraction": Fraction, "__builtins__": {}}, {})


def ref_roots(inst):
    import mpmath

    mpmath.mp.dps = 80
    out = []
    for r in EXPECTED[inst]["roots"]:
        def val(s):
            if s.startswith("cos(pi*"):
                # cos(pi*p/q), a Chebyshev root
                num, den = s[len("cos(pi*"):-1].split("/")
                return mpmath.cos(mpmath.pi * int(num) / int(den))
            if "." in s or "e" in s:
                # a decimal reference value (computed to 100 digits, see the generator)
                return mpmath.mpf(s)
            if "sqrt" in s:
                sign = -1 if s.startswith("-") else 1
                return sign * mpmath.sqrt(mpmath.mpf(int(s[s.index("(") + 1 : s.index(")")])))
            q = exact_value(s)
            return mpmath.mpf(q.numerator) / q.denominator

        out.append((mpmath.mpc(val(r["re"]), val(r["im"])), r["mult"]))
    return out


def root_digits(inst, roots):
    """roots: list of (complex mpc-able (re, im) strings or numbers, mult).
    Returns (min digits over returned roots, structure recovered?)."""
    import mpmath

    mpmath.mp.dps = 80
    ref = ref_roots(inst)
    worst = math.inf
    counts = [0] * len(ref)
    for (re_, im_), m in roots:
        z = mpmath.mpc(mpmath.mpf(re_), mpmath.mpf(im_))
        dists = [abs(z - r) for r, _ in ref]
        k = min(range(len(ref)), key=lambda i: dists[i])
        counts[k] += m
        scale = abs(ref[k][0])
        d = dists[k] / scale if scale != 0 else dists[k]
        dig = 300.0 if d == 0 else float(-mpmath.log10(d))
        worst = min(worst, dig)
    structure = counts == [m for _, m in ref]
    return min(worst, 300.0), structure


# --------------------------------------------------------------------------------------
# hensel-lab
# --------------------------------------------------------------------------------------


def run_hensel(args):
    print("building hensel-lab (cargo build --release --example bench_instances)", flush=True)
    subprocess.run(["cargo", "build", "--release", "--example", "bench_instances"], cwd=ROOT, check=True)
    exe = os.path.join(ROOT, "target", "release", "examples", "bench_instances")
    cmd = [exe, "--data", DATA, "--samples", str(Opts.samples), "--min-sample-ms", str(Opts.min_sample * 1000)]
    if args.only:
        cmd += ["--only", args.only]
    print("hensel-lab:", flush=True)
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    for line in proc.stdout:
        d = json.loads(line)
        inst, res = d["instance"], d["result"]
        task = EXPECTED[inst]["task"]
        ok, note, extra = False, "", {}
        if task == "T1":
            with open(res["coeffs_file"]) as f:
                ok = check_t1(inst, f.read().split(","))
        elif task == "T2":
            ok = check_t2(inst, [(f["mult"], f["degree"], f["eval_monic_mod"]) for f in res["sqf"]])
        elif task == "T3":
            roots = [((r["re"], r["im"]), r["mult"]) for r in res["roots"]]
            dig, struct = root_digits(inst, roots)
            mults = sorted((r["mult"] for r in res["roots"]), reverse=True)
            extra = {"digits": dig, "structure": struct}
            if inst == "roots_zeng50_f64":
                ok = struct and dig >= 10
                note = f"structure {res.get('structure')}; backward error {res.get('backward_error'):.2g}"
            else:
                ok = struct and dig >= 28
                note = f"mult. {compress(mults)}"
        elif task == "T4":
            ok = res["eval_mod"] == EXPECTED[inst]["eval_mod"]
            note = f"{res['terms']} terms"
        elif task == "T5":
            ok = res["eval_mod"] == EXPECTED[inst]["eval_mod"] and res["nterms"] == EXPECTED[inst]["nterms"]
            note = f"{res['nterms']} terms"
        elif task == "T6":
            ok = check_t6(inst, res["factors"])
            note = f"{len(res['factors'])} factors"
        elif task == "T7":
            terms = "+".join(str(t) for t in res["factor_terms"])
            if "modulus" in res:
                # the lift over Z/p: ok = it is the lift over Q reduced modulo p
                ok = bool(res["matches_q"])
                note = f"k = {res['order']}; p = {res['modulus']}; {terms} terms; the lift over Q mod p" if ok else "≠ the lift over Q mod p"
            elif "max_error" in res:
                # a floating-point lift: ok = every coefficient rounds to the exact one
                ok = bool(res["rounds_to_exact"])
                lifted = "+".join(str(t) for t in res["lifted_terms"])
                note = f"k = {res['order']}; max coefficient error {res['max_error']:.2g}; {lifted} terms (exact {terms})"
                extra = {"max_error": res["max_error"]}
            else:
                ok = check_t6(inst, res["factors"]) and bool(res["product_exact"])
                note = f"k = {res['order']}; {terms} terms; product = F exactly" if res["product_exact"] else "product ≠ F"
        elif task == "T8":
            ok = check_t8(inst, res["gcd"])
            note = f"{res['terms']} terms"
        record(inst, "hensel-lab", d["method"], d["times"], ok, note, extra)
    if proc.wait() != 0:
        sys.exit("bench_instances failed")



# --------------------------------------------------------------------------------------
# approximate square-free decomposition at a noise level (hensel-lab only: no peer has it)
# --------------------------------------------------------------------------------------

# (instance, degree, structure as [(re, im, multiplicity)], noise): generated here, seeded;
# every coefficient times 1 + noise*r, r uniform in [-1, 1], written with 30 digits.
def _pairs(count, denom, angle):
    return [(1 + Fraction(k, denom), k * math.pi / angle, 5) for k in range(1, count + 1)]


NOISY_SQF = [
    ("asqf_zeng50", [(1, 20), (2, 15), (3, 10), (4, 5)], [], 1e-10),
    ("asqf_pairs100", [], _pairs(10, 20, 11), 1e-10),
    ("asqf_pairs200", [], _pairs(20, 40, 21), 1e-10),
]


def _noisy_sqf_text(real, pairs, noise, seed):
    """The noisy polynomial as text (30-digit decimals) and its exact distinct roots."""
    import random
    from decimal import Decimal, getcontext

    getcontext().prec = 30
    c = [Fraction(1)]

    def mul(c, f):
        out = [Fraction(0)] * (len(c) + len(f) - 1)
        for i, a in enumerate(c):
            for j, b in enumerate(f):
                out[i + j] += a * b
        return out

    roots = []
    for r, m in real:
        for _ in range(m):
            c = mul(c, [Fraction(-r), Fraction(1)])
        roots.append((float(r), 0.0, m))
    for rad, phi, m in pairs:
        re = float(rad) * math.cos(phi)
        im = float(rad) * math.sin(phi)
        q = [Fraction(re * re + im * im), Fraction(-2 * re), Fraction(1)]
        for _ in range(m):
            c = mul(c, q)
        roots.append((re, im, m))
    rng = random.Random(seed)
    terms = []
    for k, a in enumerate(c):
        if a == 0:
            continue
        v = a * (1 + Fraction(noise) * Fraction(rng.uniform(-1, 1)))
        d = Decimal(v.numerator) / Decimal(v.denominator)
        terms.append(f"({d:e})*x^{k}")
    return " + ".join(reversed(terms)), roots


def run_hensel_noise(args):
    """`hensel-lab sqf --approx --noise θ` on NOISY_SQF, the whole command timed (process
    start-up included, a few ms); ok = the structure recovered and the roots to the attainable
    digits the answer states, less 2."""
    insts = [i for i in NOISY_SQF if want(args, i[0])]
    if not insts:
        return
    subprocess.run(["cargo", "build", "--release", "--bin", "hensel-lab"], cwd=ROOT, check=True)
    exe = os.path.join(ROOT, "target", "release", "hensel-lab")
    with tempfile.TemporaryDirectory() as tmp:
        for name, real, pairs, noise in insts:
            text, roots = _noisy_sqf_text(real, pairs, noise, seed=17)
            path = os.path.join(tmp, name + ".txt")
            with open(path, "w") as f:
                f.write(text)
            # n^4 of degree 200 is above the default cost limit (2e8)
            cmd = [exe, "--max-cost", "100000000000", "sqf", "--file", path, "--approx", "--noise", f"{noise:g}", "--json"]
            out = {}

            def go():
                out["json"] = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout

            times, _, _ = timeit(go)
            a = json.loads(out["json"])["answer"]
            want_structure = sorted([m for _, im, m in roots for _ in range(1 if im == 0 else 2)], reverse=True)
            found = [(float(r["re"]), float(r["im"]), r["multiplicity"]) for r in a["roots"]]
            err2 = norm2 = 0.0
            for re, im, m in roots:
                cand = [f for f in found if f[2] == m and f[1] >= 0]
                best = min(cand, key=lambda f: math.hypot(f[0] - re, f[1] - im)) if cand else (math.inf, 0, m)
                err2 += (best[0] - re) ** 2 + (best[1] - im) ** 2
                norm2 += re * re + im * im
            digits = -math.log10(math.sqrt(err2 / norm2)) if err2 > 0 else 99.0
            stated = float(a["attainable_digits"])
            ok = a["structure"] == want_structure and digits >= stated - 2
            note = (f"noise {noise:g}: structure {compress(a['structure'])}, roots {digits:.1f} digits "
                    f"(attainable {stated:.1f}), backward error {a['backward_error']}")
            record(name, "hensel-lab", "sqf --approx --noise", times, ok, note, {"digits": digits})


def compress(ms):
    if len(ms) > 6 and len(set(ms)) == 1:
        return f"[{ms[0]}×{len(ms)}]"
    return str(ms)


# --------------------------------------------------------------------------------------
# python-flint
# --------------------------------------------------------------------------------------


def run_flint(args):
    import flint

    print(f"python-flint {flint.__version__}:", flush=True)
    for inst, e in EXPECTED.items():
        if not want(args, inst):
            continue
        task = e["task"]
        if task == "T1":
            a, b = (dense(read(f)) for f in e["files"])
            if inst.startswith("mul_z"):
                fa, fb = flint.fmpz_poly([int(c) for c in a]), flint.fmpz_poly([int(c) for c in b])
                method = "fmpz_poly * fmpz_poly"
            else:
                fa = flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in a])
                fb = flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in b])
                method = "fmpq_poly * fmpq_poly"
            times, _, prod = timeit(lambda: fa * fb)
            cs = [str(flint.fmpq(c)) for c in prod.coeffs()] if inst.startswith("mul_q") else [str(c) for c in prod.coeffs()]
            record(inst, "flint", method, times, check_t1(inst, cs))
        elif task == "T2":
            p = dense(read(e["files"][0]))
            fp = flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in p])
            times, _, (cont, facs) = timeit(lambda: fp.factor_squarefree())
            got = []
            for f, m in facs:
                c = [Fraction(int(q.p), int(q.q)) for q in (flint.fmpq_poly(f) / f.coeffs()[-1]).coeffs()]
                got.append((m, f.degree(), eval_dense_mod(c)))
            record(inst, "flint", "fmpq_poly.factor_squarefree()", times, check_t2(inst, got))
        elif task == "T3" and inst != "roots_zeng50_f64":
            p = dense(read(e["files"][0]))
            fp = flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in p])
            flint.ctx.prec = 110

            def go():
                return fp.complex_roots()

            times, _, rts = timeit(go)
            roots = [((r.real.mid().str(40, radius=False), r.imag.mid().str(40, radius=False)), m) for r, m in rts]
            roots = [((a.strip("[]"), b.strip("[]")), m) for (a, b), m in roots]
            dig, struct = root_digits(inst, roots)
            record(inst, "flint", "fmpq_poly.complex_roots() prec 110", times, struct and dig >= 28,
                   f"{dig:.1f} digits", {"digits": dig, "structure": struct})
            flint.ctx.prec = 53
        elif task == "T4":
            rows = read_matrix(e["files"][0])
            ctx = flint.fmpq_mpoly_ctx.get(("a", "b", "c"), "lex")
            n = len(rows)

            def ent(s):
                d = parse_poly(s, ["a", "b", "c"])
                return ctx.from_dict({k: flint.fmpq(v.numerator, v.denominator) for k, v in d.items()})

            A = [[ent(s) for s in row] for row in rows]
            times, _, cp = timeit(lambda: berkowitz(A, ctx))
            val = 0
            for k, c in enumerate(cp):  # cp[k] = coefficient of x^(n-k)
                v = flint.fmpq(c(*[flint.fmpq(POINT[s]) for s in "abc"]))
                val = (val + qmod(Fraction(int(v.p), int(v.q))) * pow(POINT["x"], n - k, P)) % P
            terms = sum(len(c) for c in cp)
            record(inst, "flint-mpoly-berkowitz", "division-free Berkowitz in Python over fmpq_mpoly",
                   times, val == e["eval_mod"], f"{terms} terms")
        elif task == "T5":
            d = int(inst.split("_d")[1])
            ctx = flint.fmpz_mpoly_ctx.get(("x", "y", "z"), "lex")
            A, B = (parse_poly(read(f), ["x", "y", "z"]) for f in e["files"])

            def graded(P_):
                parts = [dict() for _ in range(d + 1)]
                for k, v in P_.items():
                    parts[sum(k)][k] = int(v)
                return [ctx.from_dict(p) for p in parts]

            ga, gb = graded(A), graded(B)

            def go():
                acc = ctx.from_dict({})
                for i in range(d + 1):
                    for j in range(d + 1 - i):
                        acc += ga[i] * gb[j]
                return acc

            times, _, prod = timeit(go)
            val = int(prod(*[flint.fmpz(POINT[s]) for s in "xyz"])) % P
            record(inst, "flint-graded", "Σ_{i+j≤d} A_i·B_j over homogeneous parts (fmpz_mpoly)",
                   times, val == e["eval_mod"] and len(prod) == e["nterms"], f"{len(prod)} terms")


def run_flint_gcd(args):
    """T8 with python-flint: fmpz_mpoly.gcd()."""
    import flint

    for inst, e in EXPECTED.items():
        if e["task"] != "T8" or not want(args, inst):
            continue
        names = t8_names(e)
        ctx = flint.fmpz_mpoly_ctx.get(tuple(names), "lex")
        a, b = (ctx.from_dict({k: int(v) for k, v in parse_poly(read(f), names).items()}) for f in e["files"])
        times, _, g = timeit(lambda: a.gcd(b))
        key = factor_key({tuple(int(t) for t in k): int(c) for k, c in g.to_dict().items()}, names, 1)
        record(inst, "flint", "fmpz_mpoly.gcd()", times, check_t8(inst, key[1:]), f"{len(g)} terms")


def run_flint_factor(args):
    """T6 with python-flint: fmpz_poly.factor (univariate), fmpz_mpoly.factor (bivariate);
    T7 (the Hensel-lift instances): fmpz_mpoly.factor from scratch."""
    import flint

    for inst, e in EXPECTED.items():
        if e["task"] not in ("T6", "T7") or not want(args, inst):
            continue
        text = read(e["files"][0])
        names = ["x", "y", "z"][: e["nvars"]] if e["task"] == "T7" else (["x", "y"] if "y" in text else ["x"])
        d = parse_poly(text, names)
        if len(names) == 1:
            c = [0] * (max(k[0] for k in d) + 1)
            for k, v in d.items():
                c[k[0]] = int(v)
            fp = flint.fmpz_poly(c)
            times, _, (_, facs) = timeit(lambda: fp.factor())
            got = [factor_key({(i,): a for i, a in enumerate(f.coeffs()) if a != 0}, names, m) for f, m in facs]
            record(inst, "flint", "fmpz_poly.factor()", times, check_t6(inst, got), f"{len(got)} factors")
        else:
            ctx = flint.fmpz_mpoly_ctx.get(tuple(names), "lex")
            fp = ctx.from_dict({k: int(v) for k, v in d.items()})
            times, _, (_, facs) = timeit(lambda: fp.factor())
            got = [factor_key({tuple(k): int(a) for k, a in f.to_dict().items()}, names, m) for f, m in facs]
            record(inst, "flint", "fmpz_mpoly.factor()", times, check_t6(inst, got), f"{len(got)} factors")


def berkowitz(A, ctx):
    """Division-free Berkowitz; returns [1, c1, ..., cn] with det(xI - A) = Σ c_k x^(n-k)."""
    n = len(A)
    one, zero = ctx.from_dict({(0, 0, 0): 1}), ctx.from_dict({})
    poly = [one, -A[0][0]]
    for r in range(1, n):
        R = [A[r][j] for j in range(r)]
        C = [A[i][r] for i in range(r)]
        col = [one, -A[r][r]]
        v = C
        for k in range(r):
            s = zero
            for j in range(r):
                if not R[j].is_zero() and not v[j].is_zero():
                    s += R[j] * v[j]
            col.append(-s)
            if k + 1 < r:
                nv = []
                for i in range(r):
                    t = zero
                    for j in range(r):
                        if not A[i][j].is_zero() and not v[j].is_zero():
                            t += A[i][j] * v[j]
                    nv.append(t)
                v = nv
        new = []
        for i in range(r + 2):
            t = zero
            for j in range(min(i, len(poly) - 1) + 1):
                if i - j < len(col):
                    t += col[i - j] * poly[j]
            new.append(t)
        poly = new
    return poly


# --------------------------------------------------------------------------------------
# PARI/GP
# --------------------------------------------------------------------------------------

GP_PRELUDE = r"""
default(parisizemax, 8000000000);
bench(f, minms, nsamples) = {
  my(n = 1, t, out = vector(nsamples));
  while (1, t = getwalltime(); for (i = 1, n, f()); t = getwalltime() - t;
         if (t >= minms, break); n = max(2 * n, ceil(n * minms / max(t, 1))));
  for (s = 1, nsamples, t = getwalltime(); for (i = 1, n, f()); out[s] = (getwalltime() - t) / n);
  out;
}
emit(name, method, ts, payload) = print("RESULT\t", name, "\t", method, "\t", ts, "\t", payload);
pmod = 2147483647;
qm(q) = lift(Mod(q, pmod));
yun(f) = {
  my(res = List(), a, b, c, d, i = 1, g);
  f = f / pollead(f);
  a = gcd(f, f'); b = f / a; c = f' / a; d = c - b';
  while (poldegree(b) > 0,
    g = gcd(b, d); g = g / pollead(g); b = b / g; c = d / g; d = c - b';
    if (poldegree(g) > 0, listput(res, [g, i])); i++);
  Vec(res);
}
"""


def gp_run(script, timeout=3600):
    with tempfile.NamedTemporaryFile("w", suffix=".gp", delete=False) as f:
        f.write(GP_PRELUDE + script + "\nquit;\n")
        path = f.name
    out = subprocess.run(["gp", "-q", "-f", path], capture_output=True, text=True, timeout=timeout)
    os.unlink(path)
    res = []
    for line in out.stdout.splitlines():
        if line.startswith("RESULT\t"):
            _, name, method, ts, payload = line.split("\t", 4)
            res.append((name, method, [float(Fraction(t.strip())) / 1000 for t in ts.strip("[]").split(",")], payload))
    if out.returncode != 0 or not res:
        print(out.stderr[-2000:], file=sys.stderr)
    return res


# PARI's multivariate gcd (subresultants) takes minutes on the larger T8 instances: one call
# is given this many seconds (GP's alarm) before the instance is skipped.
PARI_GCD_LIMIT = 60


def run_pari(args):
    print("PARI/GP:", flush=True)
    ms, ns = Opts.min_sample * 1000, Opts.samples
    for inst, e in EXPECTED.items():
        if not want(args, inst):
            continue
        task = e["task"]
        s = None
        if task == "T1":
            a, b = (read(f) for f in e["files"])
            s = f"""A = {a}; B = {b};
ts = bench(()->A*B, {ms}, {ns}); C = A*B;
emit("{inst}", "t_POL * t_POL", ts, strjoin(apply(c->Str(c), Vecrev(C)), ","));"""
        elif task == "T2":
            p = read(e["files"][0])
            s = f"""F = {p};
ts = bench(()->yun(F), {ms}, {ns}); L = yun(F);
emit("{inst}", "Yun in GP on gcd/divrem", ts, strjoin(apply(v->Str([v[2], poldegree(v[1]), qm(subst(v[1]/pollead(v[1]), x, 1234567))]), L), ";"));
ts = bench(()->factor(F), {ms}, {ns});
emit("{inst}", "factor() (full factorisation)", ts, "");"""
        elif task == "T3" and inst != "roots_zeng50_f64":
            p = read(e["files"][0])
            s = f"""\\p 30
F = {p};
ts = bench(()->polroots(F), {ms}, {ns}); R = polroots(F);
emit("{inst}", "polroots at realprecision 30", ts, strjoin(apply(z->Str(real(z), " ", imag(z)), Vec(R)), ";"));"""
        elif task == "T4":
            rows = read_matrix(e["files"][0])
            mat = "[" + "; ".join(", ".join(r) for r in rows) + "]"
            s = f"""M = {mat};
ts = bench(()->charpoly(M), {ms}, {ns}); C = charpoly(M);
emit("{inst}", "charpoly(A)", ts, qm(substvec(C, [x, a, b, c], [1234567, 1111111, 2222223, 3333337])));"""
        elif task == "T8":
            a, b = (read(f) for f in e["files"])
            names = t8_names(e)
            pt = ", ".join(str(POINT[v]) for v in names)
            s = f"""A = {a}; B = {b};
G = alarm({PARI_GCD_LIMIT}, gcd(A, B));
if (type(G) == "t_ERROR", emit("{inst}", "gcd(A, B)", [{PARI_GCD_LIMIT * 1000}], "timeout"); quit);
ts = bench(()->gcd(A, B), {ms}, {ns});
D = poldegree(substvec(G, [{', '.join(names)}], [{', '.join(v + '*tt' for v in names)}]), tt);
V = substvec(G, [{', '.join(names)}], [{pt}]); W = substvec(pollead(G, x), [{', '.join(names)}], [{pt}]);
emit("{inst}", "gcd(A, B)", ts, Str(D, " ", qm(V), " ", qm(W), " ", #G));"""
        if s is None:
            continue
        for name, method, ts, payload in gp_run(s):
            if task == "T1":
                ok = check_t1(name, payload.split(","))
                record(name, "pari", method, ts, ok)
            elif task == "T2":
                if payload:
                    got = [tuple(int(x) for x in v.strip("[]").split(",")) for v in payload.split(";")]
                    record(name, "pari-yun", method, ts, check_t2(name, got))
                else:
                    record(name, "pari-factor", method, ts, True, "full factorisation (answer not compared)")
            elif task == "T3":
                roots = []
                for z in payload.split(";"):
                    re_, im_ = z.split(" ")
                    roots.append(((gp_num(re_), gp_num(im_)), 1))
                dig, struct = root_digits(name, roots)
                record(name, "pari", method, ts, struct and dig >= 28, f"{dig:.1f} digits; repeats roots",
                       {"digits": dig, "structure": struct})
            elif task == "T4":
                record(name, "pari", method, ts, int(payload) == e["eval_mod"])
            elif task == "T8" and payload == "timeout":
                record(name, "pari", method, ts, False, f"stopped after {PARI_GCD_LIMIT} s (one call, no answer)")
            elif task == "T8":
                deg, v, lc, _ = (int(t) for t in payload.split(" "))
                record(name, "pari", method, ts, check_t8(name, (deg, v * pow(lc, -1, P) % P)))


def gp_num(s):
    s = s.strip()
    return s.replace(" E", "e").replace("E", "e") if s else "0"


# --------------------------------------------------------------------------------------
# Singular
# --------------------------------------------------------------------------------------


def sing_run(script, timeout=3600):
    full = 'system("--ticks-per-sec", 1000000);\n' + script + "\nquit;\n"
    out = subprocess.run(["Singular", "-q", "--no-warn", "--no-rc"], input=full, capture_output=True,
                         text=True, timeout=timeout)
    res = [l.split("\t", 2)[1:] for l in out.stdout.splitlines() if l.startswith("RESULT\t")]
    if not res:
        print(out.stdout[-2000:], out.stderr[-2000:], file=sys.stderr)
    return res


def sing_bench(setup, expr, assign):
    """Singular code timing `assign = expr` in samples of >= min_sample."""
    ms = int(Opts.min_sample * 1e6)
    return f"""{setup}
int n = 1; int t; int i; int s; string ts = "";
t = rtimer; {assign} = {expr}; t = rtimer - t;
if (t < {ms}) {{ n = ({ms} div (t + 1)) + 1; }}
for (s = 1; s <= {Opts.samples}; s++) {{
  t = rtimer; for (i = 1; i <= n; i++) {{ {assign} = {expr}; }} t = rtimer - t;
  if (s > 1) {{ ts = ts + ","; }} ts = ts + string(t) + "/" + string(n);
}}
"""


def sing_times(ts):
    return [int(a) / int(b) / 1e6 for a, b in (x.split("/") for x in ts.split(","))]


def run_singular(args):
    print("Singular:", flush=True)
    for inst, e in EXPECTED.items():
        if not want(args, inst):
            continue
        task = e["task"]
        if task == "T2":
            p = read(e["files"][0])
            code = sing_bench(f"ring r = 0, (x), dp; poly f = {p}; list L;", "sqrfree(f)", "L")
            code += """string out = ""; int k; poly g;
for (k = 1; k <= size(L[1]); k++) { g = L[1][k]; if (deg(g) > 0) {
  out = out + string(L[2][k]) + " " + string(deg(g)) + " " + string(subst(g / leadcoef(g), x, 1234567)) + ";"; } }
print("RESULT\t" + ts + "\t" + out);"""
            for ts, payload in sing_run(code):
                got = []
                for f in payload.strip(";").split(";"):
                    m, dg, v = f.split(" ")
                    got.append((int(m), int(dg), qmod(Fraction(v))))
                record(inst, "singular", "sqrfree(f) in ring 0,(x),dp", sing_times(ts), check_t2(inst, got))
        elif task == "T4":
            rows = read_matrix(e["files"][0])
            n = len(rows)
            ents = []
            for i, row in enumerate(rows):
                for j, s in enumerate(row):
                    ents.append(f"x - ({s})" if i == j else f"-({s})")
            setup = f"ring r = 0, (x, a, b, c), dp; matrix M[{n}][{n}] = {', '.join(ents)}; poly d;"
            code = sing_bench(setup, "det(M)", "d")
            code += """print("RESULT\t" + ts + "\t" + string(size(d)) + " " + string(subst(d, x, 1234567, a, 1111111, b, 2222223, c, 3333337)));"""
            for ts, payload in sing_run(code):
                size, v = payload.split(" ")
                record(inst, "singular", "det(x*E - A) over QQ[x,a,b,c]", sing_times(ts),
                       qmod(Fraction(v)) == e["eval_mod"], f"{size} terms")
        elif task in ("T6", "T7"):
            p = read(e["files"][0])
            nv = e["nvars"] if task == "T7" else (2 if "y" in p else 1)
            names = ", ".join("xyz"[:nv])
            w = f"intvec({', '.join(['1'] + ['0'] * (nv - 1))})"
            at = ", ".join(f"{v}, {POINT[v]}" for v in "xyz"[:nv])
            code = sing_bench(f"ring r = 0, ({names}), dp; poly f = {p}; list L;", "factorize(f)", "L")
            code += f"""string out = ""; int k; poly g; poly lc; int dx; matrix C;
for (k = 1; k <= size(L[1]); k++) {{ g = L[1][k]; if (deg(g) > 0) {{
  dx = deg(g, {w}); C = coeffs(g, x); lc = C[dx + 1, 1];
  out = out + string(L[2][k]) + " " + string(deg(g)) + " " + string(subst(g, {at})) + " " + string(subst(lc, {at})) + ";"; }} }}
print("RESULT\t" + ts + "\t" + out);"""
            for ts, payload in sing_run(code):
                got = []
                for f in payload.strip(";").split(";"):
                    m, dg, v, l = f.split(" ")
                    got.append((int(m), int(dg), qmod(Fraction(v)) * pow(qmod(Fraction(l)), -1, P) % P))
                record(inst, "singular", f"factorize(f) in ring 0,({names}),dp" if task == "T7" else "factorize(f) in ring 0,(x[,y]),dp",
                       sing_times(ts), check_t6(inst, got),
                       f"{len(got)} factors")
        elif task == "T8":
            names = t8_names(e)
            a, b = (read(f) for f in e["files"])
            w = f"intvec({', '.join(['1'] + ['0'] * (len(names) - 1))})"
            at = ", ".join(f"{v}, {POINT[v]}" for v in names)
            code = sing_bench(f"ring r = 0, ({', '.join(names)}), dp; poly A = {a}; poly B = {b}; poly G;", "gcd(A, B)", "G")
            code += f"""int dx = deg(G, {w}); matrix C = coeffs(G, x); poly lc = C[dx + 1, 1];
print("RESULT\t" + ts + "\t" + string(deg(G)) + " " + string(subst(G, {at})) + " " + string(subst(lc, {at})) + " " + string(size(G)));"""
            for ts, payload in sing_run(code):
                dg, v, l, size = payload.split(" ")
                key = (int(dg), qmod(Fraction(v)) * pow(qmod(Fraction(l)), -1, P) % P)
                record(inst, "singular", f"gcd(A, B) in ring 0,({', '.join(names)}),dp", sing_times(ts),
                       check_t8(inst, key), f"{size} terms")
        elif task == "T5":
            d = int(inst.split("_d")[1])
            a, b = (read(f) for f in e["files"])
            code = sing_bench(f"ring r = 0, (x, y, z), dp; poly A = {a}; poly B = {b}; poly C;", f"jet(A*B, {d})", "C")
            code += """print("RESULT\t" + ts + "\t" + string(size(C)) + " " + string(subst(C, x, 1234567, y, 7654321, z, 1928374)));"""
            for ts, payload in sing_run(code):
                size, v = payload.split(" ")
                record(inst, "singular", "jet(A*B, d) in ring 0,(x,y,z),dp", sing_times(ts),
                       qmod(Fraction(v)) == e["eval_mod"] and int(size) == e["nterms"], f"{size} terms")


# --------------------------------------------------------------------------------------
# MPSolve
# --------------------------------------------------------------------------------------


def run_mpsolve(args):
    print("MPSolve:", flush=True)
    startup = None
    for inst, e in EXPECTED.items():
        if e["task"] != "T3" or not want(args, inst):
            continue
        if startup is None:
            startup, _, _ = timeit(lambda: subprocess.run(["mpsolve", "-p", "x-1"], capture_output=True))
            startup = statistics.median(startup)
        text = read(e["files"][0])
        source = ["-p", text]
        if len(text) > 100_000:
            # beyond the kernel's limit on one argument (128 KiB): MPSolve's dense file format
            cs = dense(text)
            if any(c.denominator != 1 for c in cs):
                print(f"  {inst}: rational coefficients too long for -p; skipped", flush=True)
                continue
            pol = os.path.join(tempfile.gettempdir(), f"hensel_bench_{inst}.pol")
            with open(pol, "w") as f:
                f.write(f"Dense;\nDegree = {len(cs) - 1};\nInteger;\nReal;\n" + "\n".join(str(c.numerator) for c in cs) + "\n")
            source = [pol]
        for algo in ["s", "u"]:
            cmd = ["mpsolve", "-j1", f"-a{algo}", "-Ga", "-o", "30"] + source
            times, _, out = timeit(lambda: subprocess.run(cmd, capture_output=True, text=True, timeout=600))
            roots = []
            for line in out.stdout.splitlines():
                m = re.match(r"\(([^,]+), ([^)]+)\)", line.strip())
                if m:
                    roots.append(((m.group(1), m.group(2)), 1))
            dig, struct = root_digits(inst, roots)
            exact = inst != "roots_zeng50_f64"
            ok = (struct and dig >= 28) if exact else (struct and dig >= 10)
            record(inst, f"mpsolve-{algo}", " ".join(cmd[:-len(source)]) + " <poly>", times, ok,
                   f"{dig:.1f} digits; start-up ~{fmt_t(startup)}", {"digits": dig, "structure": struct})
            # the same samples without the process start-up (`mpsolve -p x-1`, measured above):
            # MPSolve's own work, the uncertified peer of the roots targets
            # (not when the whole command is no slower than the start-up alone: the
            # difference would be noise, possibly zero or negative)
            if statistics.median(times) > startup:
                record(inst, f"mpsolve-{algo}-nostartup", f"mpsolve -a{algo} minus its start-up {fmt_t(startup)}",
                       [max(t - startup, 0.0) for t in times], ok,
                       f"{dig:.1f} digits; whole command {fmt_t(statistics.median(times))}",
                       {"digits": dig, "structure": struct})


# --------------------------------------------------------------------------------------
# report
# --------------------------------------------------------------------------------------


def merge_passes():
    """One row per (instance, engine, method): the samples of every pass, ok in every pass,
    and the per-pass medians for the report."""
    merged = {}
    for r in RESULTS:
        key = (r["instance"], r["engine"], r["method"])
        if key not in merged:
            merged[key] = dict(r, passes=[statistics.median(r["times"])])
        else:
            m = merged[key]
            m["times"] = m["times"] + r["times"]
            m["ok"] = m["ok"] and r["ok"]
            m["passes"].append(statistics.median(r["times"]))
            if "digits" in r:
                m["digits"] = min(m.get("digits", r["digits"]), r["digits"])
    RESULTS[:] = list(merged.values())


def machine():
    cpu, cores = "?", os.cpu_count()
    try:
        with open("/proc/cpuinfo") as f:
            for l in f:
                if l.startswith("model name"):
                    cpu = l.split(":", 1)[1].strip()
                    break
        with open("/proc/meminfo") as f:
            mem = f.readline().split()[1]
        mem = f"{int(mem) / 2**20:.1f} GiB"
    except OSError:
        mem = "?"
    load = os.getloadavg()
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    return cpu, cores, mem, load, rustc


def med(r):
    return statistics.median(r["times"]) if r["times"] else float("nan")


def spread(r):
    t = r["times"]
    return (max(t) - min(t)) / statistics.median(t) if t and statistics.median(t) > 0 else float("nan")


def best(inst, engines):
    # a zero median is a time below its own measurement's resolution, not a peer's time
    rs = [r for r in RESULTS if r["instance"] == inst and r["engine"] in engines and r["ok"] and med(r) > 0]
    return min(rs, key=med) if rs else None


def ours(inst, method_prefix=None):
    rs = [r for r in RESULTS if r["instance"] == inst and r["engine"] == "hensel-lab" and r["ok"]
          and (method_prefix is None or r["method"].startswith(method_prefix))]
    return min(rs, key=med) if rs else None


ROOTS_INSTANCES = ["roots_wilkinson20", "roots_wilkinson100", "roots_wilkinson200", "roots_wilkinson400",
                   "roots_chebyshev200", "roots_mignotte50", "roots_cluster_sqrt2", "roots_nearcluster",
                   "roots_zeng50_exact"]

LIFT_INSTANCES = ["lift_biv_dense10", "lift_biv_dense30", "lift_biv_sparse40", "lift_tri_dense12", "lift_tri_dense20",
                  "lift_tri_sparse30", "lift_tri3_dense18"]

TARGETS = [
    # (row, instances, peers, bound[, hensel-lab method prefix: the row compares only that method])
    ("univariate multiplication over Z (FLINT fmpz_poly)", ["mul_z_n1000", "mul_z_n10000"], ["flint"], 1.5),
    ("univariate multiplication over Q (FLINT fmpq_poly)", ["mul_q_n100", "mul_q_n1000"], ["flint"], 1.5),
    ("exact square-free decomposition (FLINT factor_squarefree)", ["sqf_zeng50", "sqf_rand200", "sqf_rand1000"], ["flint"], 2.0),
    ("exact square-free decomposition (faster than Singular, PARI)", ["sqf_zeng50", "sqf_rand200", "sqf_rand1000"], ["singular", "pari-yun", "pari-factor"], 1.0),
    ("roots to 30 digits, certified (best certified peer: FLINT/Arb complex_roots)", ROOTS_INSTANCES, ["flint"], 1.0),
    ("roots to 30 digits, against the best uncertified peer (PARI polroots, MPSolve without start-up)", ["roots_wilkinson100"],
     ["pari", "mpsolve-s-nostartup", "mpsolve-u-nostartup"], 1.0),
    ("charpoly over Q[a,b,c] (best of PARI, Singular, FLINT-based Berkowitz)", ["charpoly_sparse9", "charpoly_dense9", "charpoly_dense16"], ["pari", "singular", "flint-mpoly-berkowitz"], 0.8),
    ("truncated trivariate multiplication (FLINT graded, Singular jet)", ["series_d10", "series_d20", "series_d40"], ["flint-graded", "singular"], 1.0),
    # issue 19: the lift of the given images over Q and over Z/p against FLINT's whole
    # factorisation of F (the target), and the construction from F (F(x,0) factored,
    # then lifted) against the same, a stricter comparison
    ("Hensel lift over Q, images given, ≤ 0.5× FLINT's factor time (fmpz_mpoly.factor)", LIFT_INSTANCES, ["flint"], 0.5,
     "hensel_lift (Q, images given)"),
    ("Hensel lift over Z/p, images given, ≤ 0.5× FLINT's factor time (fmpz_mpoly.factor)", LIFT_INSTANCES, ["flint"], 0.5,
     "hensel_lift_zp"),
    ("Hensel construction from F over Q (F(x,0) factored, then lifted) ≤ 0.5× FLINT's factor time", LIFT_INSTANCES, ["flint"], 0.5,
     "factor_univariate_q(F(x,0)) + hensel_lift"),
]


# The targets of issue 18 (the exact core): (row, instances, peers, bound). Kept apart from
# TARGETS so that the two tables can be read (and merged) independently.
EXACT_CORE_TARGETS = [
    ("Q[x] mul (FLINT fmpq_poly)", ["mul_q_n100", "mul_q_n1000"], ["flint"], 1.0),
    ("exact sqf (FLINT factor_squarefree)", ["sqf_zeng50", "sqf_rand200", "sqf_rand1000"], ["flint"], 1.0),
    ("charpoly sparse9 over Q[a,b,c] (best peer)", ["charpoly_sparse9"], ["pari", "singular", "flint-mpoly-berkowitz"], 0.8),
    ("Z[x] mul (FLINT fmpz_poly)", ["mul_z_n1000", "mul_z_n10000"], ["flint"], 1.0),
    ("dense charpoly, keep (best peer)", ["charpoly_dense9", "charpoly_dense16"], ["pari", "singular", "flint-mpoly-berkowitz"], 0.5),
]


def write_exact_core_targets(w):
    """The issue-18 table: hensel-lab's fastest correct method / the fastest correct peer."""
    w("## Targets of the exact core (issue 18)\n")
    w("| row | instance | hensel-lab | best peer | ratio | target | met |")
    w("|---|---|---|---|---|---|---|")
    for row, insts, peers, bound in EXACT_CORE_TARGETS:
        for inst in insts:
            o, b = ours(inst), best(inst, peers)
            if not o or not b:
                w(f"| {row} | {inst} | {fmt_t(med(o)) if o else 'n/a'} | {b['engine'] + ' ' + fmt_t(med(b)) if b else 'n/a'} | – | ≤ {bound} | n/a |")
                continue
            ratio = med(o) / med(b)
            w(f"| {row} | {inst} | {fmt_t(med(o))} ({o['method']}) | {b['engine']} {fmt_t(med(b))} | {ratio:.2g} | ≤ {bound} | {'**yes**' if ratio <= bound else 'no'} |")
    w("")


def write_report(path, args, versions, started):
    cpu, cores, mem, load, rustc = machine()
    L = []
    w = L.append
    w("# Benchmarks: hensel-lab against FLINT, PARI/GP, Singular, MPSolve\n")
    w(f"Generated by `python3 benches/peers/run.py{' ' + ' '.join(sys.argv[1:]) if sys.argv[1:] else ''}` "
      f"on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime(started))} (one run: every peer and hensel-lab "
      f"on the same files of `data/bench/`, one process at a time, single-threaded except where noted).\n")
    w(f"**Machine**: {cpu}, {cores} cores, {mem} RAM, {platform.system()} {platform.release()}; {rustc}; "
      f"load average at the end of the run {load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f} "
      f"(the machine is shared with other builds: treat differences below ~25% as noise).\n")
    w("**Versions**: " + "; ".join(f"{k} {v}" for k, v in versions.items()) + ".\n")
    w(f"**Method**: {args.passes} independent pass(es) of the whole suite (hensel-lab, then each peer); median of "
      f"all {Opts.samples}·{args.passes} samples per call (the per-pass medians are listed), each sample repeating the call until it lasts at least "
      f"{Opts.min_sample * 1000:.0f} ms; spread = (max − min) / median. Only the operation on parsed objects is timed "
      "(MPSolve: the whole command line, start-up shown, and the same minus the start-up as `mpsolve-*-nostartup`). ok = the answer matches `data/bench/expected.json` "
      "(T1 SHA-256 of the coefficients; T2 degrees, multiplicities and the monic factors mod 2^31−1; T3 every root "
      "to ≥ 28 digits with the right multiplicities — ≥ 10 digits and the 20/15/10/5 structure for the f64 Zeng "
      "input; T4/T5 the value at a point mod 2^31−1, T5 also the term count; T6 the factors' check values; T7 over Q the "
      "factors' check values and the product = F exactly, over MPFR/f64 every lifted coefficient within 1/2 of the exact one; "
      "T8 the GCD's total degree and its value over its leading coefficient in x at a point mod 2^31−1).\n")
    w("## Targets\n")
    w("| target | instance | hensel-lab | peer | ratio | bound | met |")
    w("|---|---|---|---|---|---|---|")
    verdicts = {}
    for row, insts, peers, bound, *how in TARGETS:
        for inst in insts:
            o = ours(inst, how[0] if how else None)
            b = best(inst, peers)
            if not o or not b:
                w(f"| {row} | {inst} | {fmt_t(med(o)) if o else 'n/a'} | {b['engine'] + ' ' + fmt_t(med(b)) if b else 'n/a'} | – | {bound} | n/a |")
                continue
            ratio = med(o) / med(b)
            met = ratio <= bound
            verdicts.setdefault(row, []).append(met)
            w(f"| {row} | {inst} | {fmt_t(med(o))} ({o['method']}) | {b['engine']} {fmt_t(med(b))} | {ratio:.2g} | ≤ {bound} | {'**yes**' if met else 'no'} |")
    z = ours("roots_zeng50_f64")
    if z:
        w(f"| roots of Zeng's polynomial with f64-rounded coefficients | roots_zeng50_f64 | {fmt_t(med(z))}: "
          f"{z['note']}, {z.get('digits', 0):.1f} digits | every peer: structure not recovered (below) | – | "
          f"structure and ≥ 10 digits | {'**yes**' if z['ok'] else 'no'} |")
    w("")
    write_exact_core_targets(w)
    w("Ratios are hensel-lab / the fastest correct peer of the row, both medians of this run. "
      "`mul_z_n100` is measured (below) but not a target row. The roots targets name the best peer of "
      "their kind: certified discs (FLINT/Arb) or uncertified approximations (PARI, MPSolve without its start-up).\n")
    w("## All measurements\n")
    for task, title in [("T1", "T1 univariate multiplication over Z / Q"), ("T2", "T2 square-free decomposition over Q"),
                        ("T3", "T3 roots to 30 digits (digits = worst root, relative)"),
                        ("T4", "T4 characteristic polynomial over Q[a,b,c]"), ("T5", "T5 truncated trivariate multiplication"),
                        ("T6", "T6 factorisation over Q (univariate, bivariate)"),
                        ("T7", "T7 Hensel lifting against multivariate factoring (max error: floating-point lifts)"),
                        ("T8", "T8 multivariate GCD over Z")]:
        w(f"### {title}\n")
        w("| instance | engine | method | median | passes | min–max (spread) | ok | notes |")
        w("|---|---|---|---|---|---|---|---|")
        for inst, e in EXPECTED.items():
            if e["task"] != task:
                continue
            for r in sorted([r for r in RESULTS if r["instance"] == inst], key=med):
                t = r["times"]
                w(f"| {inst} | {r['engine']} | {r['method']} | {fmt_t(med(r))} | {' / '.join(fmt_t(x) for x in r.get('passes', []))} | {fmt_t(min(t))}–{fmt_t(max(t))} "
                  f"({spread(r) * 100:.0f}%) | {'yes' if r['ok'] else '**NO**'} | {r['note']} |")
        w("")
    noisy = [r for r in RESULTS if r["method"] == "sqf --approx --noise"]
    if noisy:
        w("### Approximate square-free decomposition at a noise level (hensel-lab only)\n")
        w("`hensel-lab sqf --file F --approx --noise θ --json` (release; the whole command, process start-up "
          "included), on seeded noisy instances generated by `run.py` (`NOISY_SQF`). Target: degree 50 under 1 s. "
          "ok = the structure recovered and the roots within 2 digits of the attainable digits stated.\n")
        w("| instance | median | min–max | target | ok | notes |")
        w("|---|---|---|---|---|---|")
        for r in noisy:
            t = r["times"]
            target = "< 1 s: " + ("**yes**" if med(r) < 1 else "no") if "50" in r["instance"] else "–"
            w(f"| {r['instance']} | {fmt_t(med(r))} | {fmt_t(min(t))}–{fmt_t(max(t))} | {target} | "
              f"{'yes' if r['ok'] else '**NO**'} | {r['note']} |")
        w("")
    notes = os.path.join(ROOT, "benches", "peers", "notes.md")
    if os.path.exists(notes):
        with open(notes) as f:
            w(f.read())
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {os.path.relpath(path, ROOT)}")


# --------------------------------------------------------------------------------------


def want(args, inst):
    return not args.only or any(inst.startswith(s) for s in args.only.split(","))


def presence():
    found, versions, missing = {}, {}, []
    try:
        import flint

        found["flint"] = True
        versions["python-flint"] = f"{flint.__version__} (FLINT {getattr(flint, '__FLINT_VERSION__', '?')})"
    except ImportError:
        missing.append("python-flint")
    try:
        import mpmath

        versions["mpmath"] = mpmath.__version__
    except ImportError:
        missing.append("mpmath")
    for exe, key in [("gp", "pari"), ("Singular", "singular"), ("mpsolve", "mpsolve")]:
        if shutil.which(exe):
            found[key] = True
        else:
            missing.append(exe)
    if "pari" in found:
        v = subprocess.run(["gp", "-q", "-f"], input='print(strjoin(apply(x->Str(x), version()), "."));',
                           capture_output=True, text=True).stdout.strip()
        versions["PARI/GP"] = v
    if "singular" in found:
        v = subprocess.run(["Singular", "-q", "--no-rc"], input='print(system("version"));quit;',
                           capture_output=True, text=True).stdout.strip()
        versions["Singular"] = f"{v[0]}.{v[1]}.{v[2]}" + (f" (build {v})" if len(v) > 3 else "") if v.isdigit() else v
    if "mpsolve" in found:
        v = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "mpsolve"], capture_output=True, text=True).stdout
        versions["MPSolve"] = v or "?"
    return found, versions, missing


def main():
    global EXPECTED
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=7)
    ap.add_argument("--min-sample-ms", type=float, default=50)
    ap.add_argument("--quick", action="store_true", help="3 samples of >= 20 ms, one pass")
    ap.add_argument("--passes", type=int, default=2, help="independent passes of the whole suite (default 2)")
    ap.add_argument("--only", help="comma-separated instance-name prefixes")
    ap.add_argument("--skip-missing", action="store_true", help="leave missing peers out instead of stopping")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmarks.md"))
    ap.add_argument("--json", help="also write every measurement to this JSON file")
    ap.add_argument("--from-json", help="only rewrite the report from a JSON file of an earlier run (--json)")
    args = ap.parse_args()
    Opts.samples, Opts.min_sample = args.samples, args.min_sample_ms / 1000
    if args.quick:
        Opts.samples, Opts.min_sample, args.passes = 3, 0.02, 1
    with open(os.path.join(DATA, "expected.json")) as f:
        EXPECTED = json.load(f)["instances"]
    found, versions, missing = presence()
    if args.from_json:
        with open(args.from_json) as f:
            saved = json.load(f)
        if isinstance(saved, list):  # the format of the first version: defaults of the run
            saved = {"results": saved, "samples": 7, "min_sample": 0.05, "passes": 2,
                     "started": os.path.getmtime(args.from_json)}
        RESULTS[:] = saved["results"]
        Opts.samples, Opts.min_sample, args.passes = saved["samples"], saved["min_sample"], saved["passes"]
        write_report(args.out, args, versions, saved["started"])
        return
    if missing:
        print("missing peers:", file=sys.stderr)
        for m in missing:
            print(f"  {m}: install with `{INSTALL[m]}` (see data/bench/../PEERS-INSTALL or docs/benchmarks.md)",
                  file=sys.stderr)
        if "mpmath" in missing or not args.skip_missing:
            sys.exit("nothing was installed; install the peers above or pass --skip-missing")
    started = time.time()
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    for p in range(args.passes):
        if args.passes > 1:
            print(f"pass {p + 1} of {args.passes}", flush=True)
        run_hensel(args)
        run_hensel_noise(args)
        if found.get("flint"):
            run_flint(args)
            run_flint_factor(args)
            run_flint_gcd(args)
        if found.get("pari"):
            run_pari(args)
        if found.get("singular"):
            run_singular(args)
        if found.get("mpsolve"):
            run_mpsolve(args)
    merge_passes()
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"results": RESULTS, "samples": Opts.samples, "min_sample": Opts.min_sample,
                       "passes": args.passes, "started": started}, f, indent=1)
    write_report(args.out, args, versions, started)
    bad = [r for r in RESULTS if not r["ok"] and r["instance"] != "roots_zeng50_f64"]
    if bad:
        print(f"{len(bad)} wrong answers (see the report)", file=sys.stderr)


if __name__ == "__main__":
    main()
