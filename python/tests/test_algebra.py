"""Matrices, the aircraft, charpoly, expand, sqf (exact and approximate), gcd and approximate
gcd, cross-checked against SymPy and python-flint (expected values from them, from closed
forms, or from the problem statement — never from this module's own output)."""

import math
import random
from fractions import Fraction

import mpmath
import pytest

import hensel_lab as hl

sympy = pytest.importorskip("sympy")
flint = pytest.importorskip("flint")
X = sympy.Symbol("x")


def random_matrix(rng, n, den=7, size=9):
    return [[Fraction(rng.randint(-size, size), rng.randint(1, den)) for _ in range(n)] for _ in range(n)]


def coeffs_high_first(p, var="x"):
    """The coefficients of a univariate Poly, highest degree first (exact Fractions)."""
    d = p.degree(var)
    by_exp = dict(p.terms())
    idx = p.vars.index(var) if p.vars else 0
    out = [Fraction(0)] * (d + 1)
    for e, c in by_exp.items():
        k = e[idx] if e else 0
        out[d - k] = Fraction(c)
    return out


def sympy_coeffs(expr):
    return [Fraction(int(c.p), int(c.q)) for c in sympy.Poly(expr, X).all_coeffs()]


# ---- charpoly ----------------------------------------------------------------------------

@pytest.mark.parametrize("method", ["berkowitz", "hessenberg", "modular", "interpolation", "blocks", "minors", "auto"])
def test_charpoly_matches_sympy_and_flint(method):
    rng = random.Random(15)
    for n in (1, 3, 5):
        rows = random_matrix(rng, n)
        ours = coeffs_high_first(hl.Matrix(rows).charpoly(method=method))
        theirs = [Fraction(int(c.p), int(c.q)) for c in sympy.Matrix(rows).charpoly(X).all_coeffs()]
        assert ours == theirs
        fl = flint.fmpq_mat(n, n, [flint.fmpq(x.numerator, x.denominator) for r in rows for x in r]).charpoly()
        assert ours == [Fraction(int(c.p), int(c.q)) for c in reversed(fl.coeffs())]


def test_charpoly_with_blocks_factors_a_triangular_matrix():
    c = hl.charpoly("3 3\na, 1, 0\n0, 2, 0\n0, 0, 3\n")
    a = sympy.Symbol("a")
    assert c.definition == "det(x*I - A)"
    expected = sympy.expand((X - a) * (X - 2) * (X - 3))
    assert sympy.expand(sympy.sympify(str(c.poly).replace("^", "**")) - expected) == 0
    assert sorted(str(f) for f in c.factors) == ["x - 2", "x - 3", "x - a"]
    assert c.vars == ["x", "a"]
    names = [b[0] for b in c.blocks]
    assert names == ["block 1", "block 2", "block 3"]
    assert c.to_dict(strings=True)["blocks"][0]["poly"]["text"] == str(c.factors[0])


def test_charpoly_of_a_parametric_matrix_against_sympy():
    m = hl.Matrix([["a", "1/2", 0], ["b - 1", "3*a + b", 1], [2, 0, "a*b"]])
    a, b = sympy.symbols("a b")
    sm = sympy.Matrix([[a, sympy.Rational(1, 2), 0], [b - 1, 3 * a + b, 1], [2, 0, a * b]])
    expected = sympy.expand(sm.charpoly(X).as_expr())
    for method in ("berkowitz", "modular", "interpolation", "blocks", "minors", "auto"):
        got = sympy.sympify(str(m.charpoly(method=method)).replace("^", "**"))
        assert sympy.expand(got - expected) == 0, method


def test_aircraft_charpoly_at_rational_parameters_against_flint():
    aircraft = hl.Aircraft()
    point = {"alpha_m0": Fraction(1, 1000), "e_plus": Fraction(1, 10), "f_plus": Fraction(-1, 230)}
    c = aircraft.charpoly(at=point)
    assert [b[0] for b in c.blocks] == ["Lat", "Lon"]
    assert c.blocks[1][1] == ["u_x", "u_z", "theta", "omega_theta"]
    # the same point substituted into every entry of A, then an independent charpoly
    m = aircraft.matrix()
    assert m.dim == (9, 9) and m.vars == ["alpha_m0", "e_plus", "f_plus"]
    entries = []
    for row in m.to_list():
        for e in row:
            v = e.eval(point) if isinstance(e, hl.Poly) else e
            entries.append(flint.fmpq(Fraction(v).numerator, Fraction(v).denominator))
    det = flint.fmpq_mat(9, 9, entries).charpoly()  # det(X*I - A) = X * C
    fl = [Fraction(int(x.p), int(x.q)) for x in reversed(det.coeffs())]
    assert fl[-1] == 0
    assert coeffs_high_first(c.poly, "X") == fl[:-1]
    # the product of the block factors is C
    prod = c.factors[0] * c.factors[1]
    assert prod == c.poly
    # without blocks, Berkowitz on the whole matrix, divided by X
    whole = aircraft.charpoly(blocks=False, method="berkowitz", at=point)
    assert whole.poly == c.poly and whole.factors == []


def test_aircraft_files_and_constants():
    a = hl.Aircraft()
    assert a.constants()["Lp"] == Fraction(11, 10)  # the paper's L' = 1.1
    text = open(__file__.replace("python/tests/test_algebra.py", "data/aircraft/paper.toml")).read()
    b = hl.Aircraft.from_toml_text(text)
    assert b.constants() == a.constants()
    assert set(a.to_dict()["constants"]["derived"]) == set(a.constants())
    with pytest.raises(hl.InvalidInput, match="format"):
        hl.Aircraft.from_toml_text(text.replace("format = 1", "format = 2"))
    with pytest.raises(hl.EngineIOError):
        hl.Aircraft.from_toml("/nonexistent/aircraft.toml")
    sym = a.matrix(symbolic=True)
    assert "Lp" in sym.vars


# ---- Matrix values -----------------------------------------------------------------------

@pytest.mark.parametrize(
    "field,value,check",
    [
        ("q", Fraction(-7, 3), lambda v: v == Fraction(-7, 3)),
        ("f64", 0.1, lambda v: isinstance(v, float) and v == 0.1),
        # a 53-bit mpf is held exactly at 200 bits
        ("mpfr:200", mpmath.mpf(1) / 3, lambda v: isinstance(v, mpmath.mpf) and v == mpmath.mpf(1) / 3),
        ("complex-f64", complex(1.5, -0.25), lambda v: v == complex(1.5, -0.25)),
        ("complex-mpfr:113", mpmath.mpc("0.5", "-2"), lambda v: v == mpmath.mpc("0.5", "-2")),
        ("ball:128", Fraction(1, 4), lambda v: v.mid == mpmath.mpf("0.25") and v.rad == 0),
        ("ball-f64", 0.375, lambda v: v.mid == 0.375 and v.contains("0.375")),
    ],
)
def test_matrix_entries_round_trip_at_every_field(field, value, check):
    m = hl.Matrix([[value, 0], [1, value]], field=field)
    assert m.field == field
    got = m[0, 0]
    assert check(got)
    assert hl.Matrix(m.to_list(), field=field) == m
    assert m[-1, -1] == got or field.startswith("ball")
    with pytest.raises(IndexError):
        m[2, 0]


def test_mpfr_matrix_entries_are_exact_binary_values():
    x = mpmath.mpf(2) ** -300 * 3  # exactly representable at any precision >= 2
    m = hl.Matrix([[x]], field="mpfr:64")
    assert m[0, 0] == x
    third = hl.Matrix([["1/3"]], field="mpfr:64")[0, 0]
    with mpmath.workprec(64):
        assert third == mpmath.mpf(1) / 3  # one correct rounding of 1/3 at 64 bits


def test_matrix_errors():
    with pytest.raises(hl.InvalidInput, match="row 2"):
        hl.Matrix([[1, 2], [3]])
    with pytest.raises(hl.ParseError) as e:
        hl.Matrix("2 2\n1, 2\n3,\n")
    assert (e.value.line, e.value.column) == (3, 3)
    with pytest.raises(hl.InvalidInput, match="characteristic variable"):
        hl.Matrix([["x", 1], [0, 1]]).charpoly()
    with pytest.raises(hl.InvalidInput, match="square"):
        hl.Matrix([[1, 2]]).charpoly()
    with pytest.raises(hl.InvalidInput, match="method"):
        hl.Matrix([[1]]).charpoly(method="lu")
    with pytest.raises(hl.InvalidInput, match="exact"):
        hl.Matrix([[1]], field="f64").charpoly(method="modular")


# ---- expand ------------------------------------------------------------------------------

def test_expand_exact_and_rounded():
    p = hl.expand("(x + 1/3)^5 - x*y")
    y = sympy.Symbol("y")
    expected = sympy.expand((X + sympy.Rational(1, 3)) ** 5 - X * y)
    assert sympy.expand(sympy.sympify(str(p).replace("^", "**")) - expected) == 0
    q = hl.expand("(x + 1/3)^2", "mpfr:64")
    with mpmath.workprec(64):
        assert dict(q.terms())[(1,)] == mpmath.mpf(2) / 3
    c = hl.expand("(x + I)^2", "complex-f64")
    assert dict(c.terms())[(1,)] == 2j
    assert hl.expand("y*x + x", vars=["y", "x"]).vars == ["y", "x"]
    assert hl.expand(hl.Poly("x/3"), "f64").terms() == [((1,), 1 / 3)]
    with pytest.raises(hl.ParseError):
        hl.expand("(x + 1")


# ---- sqf ---------------------------------------------------------------------------------

def test_exact_sqf_matches_sympy_and_flint():
    rng = random.Random(16)
    for _ in range(6):
        factors = [(rng.randint(-5, 5), rng.randint(1, 4)) for _ in range(3)]
        lead = Fraction(rng.randint(1, 9), rng.randint(1, 5))
        expr = sympy.Rational(lead.numerator, lead.denominator)
        for root, mult in factors:
            expr *= (X - root) ** mult
        expr = sympy.expand(expr + (0 if rng.random() < 0.7 else X))
        d = hl.sqf(str(expr).replace("**", "^"))
        lc, theirs = sympy.sqf_list(expr)
        assert d.leading == Fraction(int(sympy.Poly(expr, X).LC().p), int(sympy.Poly(expr, X).LC().q))
        ours = sorted((m, coeffs_high_first(f)) for f, m in d.factors)
        monic = []
        for f, m in theirs:
            fp = sympy.Poly(f, X).monic()
            monic.append((m, [Fraction(int(c.p), int(c.q)) for c in fp.all_coeffs()]))
        assert ours == sorted(monic)
        fl = flint.fmpq_poly([flint.fmpq(int(c.p), int(c.q)) for c in reversed(sympy.Poly(expr, X).all_coeffs())])
        _, fl_factors = fl.factor_squarefree()
        fl_monic = sorted((m, [Fraction(int(c.p), int(c.q)) for c in reversed((f / f.coeffs()[-1]).coeffs())]) for f, m in fl_factors)
        assert ours == fl_monic
        assert d.degree == sympy.degree(expr, X)


def test_exact_sqf_text_and_dict():
    d = hl.sqf("3*(x - 1)^3*(x + 2)")
    assert str(d) == "3 * (x + 2) * (x - 1)^3"
    s = d.to_dict(strings=True)
    assert s["leading"] == "3" and s["factors"][1]["multiplicity"] == 3
    assert d.to_dict()["leading"] == 3
    assert hl.sqf("x^2*y + y", at={"y": 2}).multiplicities == [1]
    with pytest.raises(hl.InvalidInput, match="several variables"):
        hl.sqf("x*y")
    with pytest.raises(hl.InvalidInput, match="zero"):
        hl.sqf("0")
    with pytest.raises(hl.InvalidInput, match="approx"):
        hl.sqf("x^2", tol=1e-3)


@pytest.mark.parametrize("field", ["f64", "mpfr:53", "mpfr:200", "q"])
def test_approx_sqf_recovers_multiplicities_from_f64_coefficients(field):
    # (x - 1)^3 (x - 2)^2 with every coefficient rounded to f64 (here exact) and one
    # perturbed by 2^-40: a polynomial with only simple roots near a [3, 2] structure
    coeffs = [float(c) for c in sympy.Poly(sympy.expand((X - 1) ** 3 * (X - 2) ** 2), X).all_coeffs()]
    coeffs[-1] += 2.0 ** -40
    poly = hl.Poly.from_dict({5 - k: c for k, c in enumerate(coeffs)}, ["x"])
    ladder = hl.sqf(poly, approx=True, field=field, tol=1e-6)
    assert ladder.field == field
    top = ladder[0]
    assert top.multiplicities == [3, 2]
    centres = sorted(float(complex(c).real) for c in top.refined_centres)
    assert abs(centres[0] - 1) < 1e-4 and abs(centres[1] - 2) < 1e-4
    assert 0 < top.backward_error < 1e-6
    assert sorted(m for _, m in top.factors) == [2, 3]
    assert all(c.is_real for c in top.centres)
    d = ladder.to_dict(strings=True)
    assert d["structures"][0]["multiplicities"] == [3, 2]
    assert isinstance(d["structures"][0]["backward_error"], str)
    if ladder.rounding_floor < top.backward_error / 1000:
        # a tolerance below the distance to the structure: no multiple root within it
        assert len(hl.sqf(poly, approx=True, field=field, tol=top.backward_error / 100)) == 0
    else:
        # at 53 bits the distance is below the rounding floor: indistinguishable from exact
        assert field in ("f64", "mpfr:53")


def test_sqf_of_the_aircraft_uses_its_constants():
    point = {"alpha_m0": Fraction(1, 1000), "e_plus": 0, "f_plus": 0}
    a = hl.Aircraft()
    for which in ("paper", "derived"):
        c = a.charpoly(constants=which, at=point).poly
        d = hl.sqf(a, constants=which, at=point)
        product = hl.Poly(str(d.leading))
        for f, m in d.factors:
            product = product * f**m
        assert d.var == "X" and product == c
    with pytest.raises(hl.InvalidInput, match="several variables"):
        hl.sqf(a)  # the parameters need values
    with pytest.raises(hl.InvalidInput, match="Aircraft"):
        hl.sqf("x^2", constants="paper")


def test_approx_sqf_options_and_errors():
    p = "(x - 1)^2*(x + 3)"
    assert hl.sqf(p, approx=True, scale=False).scaled is False
    assert hl.sqf(p, approx=True, weights="normwise").weights == "normwise"
    assert hl.sqf(p, approx=True, tol="1e-400").tolerance < mpmath.mpf("1e-399")
    assert hl.sqf(hl.Aircraft(), approx=True, at={"alpha_m0": 0, "e_plus": 0, "f_plus": "1/230"}, field="f64").var == "X"
    assert hl.sqf(p, approx=True, prec=100).field == "mpfr:100"
    with pytest.raises(hl.InvalidInput, match="prec"):
        hl.sqf(p, approx=True, prec=100, field="f64")
    with pytest.raises(hl.InvalidInput, match="complex-f64"):
        hl.sqf(p, approx=True, field="complex-f64")
    with pytest.raises(hl.InvalidInput, match="weights"):
        hl.sqf(p, approx=True, weights="l1")
    with pytest.raises(hl.InvalidInput, match="tol"):
        hl.sqf(p, approx=True, tol=-1)
    with pytest.raises(hl.InvalidInput, match="degree"):
        hl.sqf("x - 1", approx=True)


# ---- gcd ---------------------------------------------------------------------------------

def test_exact_gcd_matches_sympy_and_flint():
    rng = random.Random(17)
    for _ in range(5):
        common = sympy.Poly([rng.randint(-4, 4) for _ in range(3)] + [1], X).as_expr()
        a = sympy.expand(common * sympy.Poly([rng.randint(-4, 4) for _ in range(3)], X).as_expr())
        b = sympy.expand(common * sympy.Poly([rng.randint(-4, 4) for _ in range(4)], X).as_expr())
        g = hl.gcd(str(a).replace("**", "^"), str(b).replace("**", "^"))
        expected = sympy.Poly(sympy.gcd(a, b), X).monic()
        assert coeffs_high_first(g.gcd) == [Fraction(int(c.p), int(c.q)) for c in expected.all_coeffs()]
        fa = flint.fmpq_poly([int(c) for c in reversed(sympy.Poly(a, X).all_coeffs())])
        fb = flint.fmpq_poly([int(c) for c in reversed(sympy.Poly(b, X).all_coeffs())])
        fg = fa.gcd(fb)
        assert coeffs_high_first(g.gcd) == [Fraction(int(c.p), int(c.q)) for c in reversed(fg.coeffs())]
        ca, cb = g.cofactors
        assert ca * g.gcd == hl.Poly(str(a).replace("**", "^")) and cb * g.gcd == hl.Poly(str(b).replace("**", "^"))


def test_exact_multivariate_gcd_matches_sympy():
    x, y, z = sympy.symbols("x y z")
    a = sympy.expand((x * y - z + 2) * (x + y ** 2) ** 2)
    b = sympy.expand((x * y - z + 2) * (x + y ** 2) * (z - 1))
    g = hl.gcd(str(a).replace("**", "^"), str(b).replace("**", "^"))
    got = sympy.sympify(str(g).replace("^", "**"))
    expected = sympy.gcd(a, b)
    assert sympy.simplify(got / expected).is_number
    assert g.to_dict(strings=True)["normalisation"].startswith("leading coefficient")
    assert str(hl.gcd("0", "0")) == "0"


def test_approx_gcd_finds_the_planted_factor():
    a = "(x - 1)*(x - 2) + 1/1000000000*x"
    b = "(x - 1)*(x + 3)"
    for field in ("q", "f64", "mpfr:100"):
        r = hl.approx_gcd(a, b, tol=1e-6, field=field)
        assert r.degree == 1 and r.field == field
        root = -float(r.gcd.to_dict()[(0,)])
        assert abs(root - 1) < 1e-8
        assert r.backward_error <= mpmath.mpf("1e-6")
        assert r.attempts[-1][0] == 1
        assert r.to_dict(strings=True)["degree"] == 1
        assert hl.approx_gcd(a, b, tol=1e-13, field=field).degree == 0
    exact = hl.approx_gcd("(x - 1)^2*(x + 3)", "(x - 1)*(x + 5)", tol=1e-10)
    assert exact.degree == 1 and exact.backward_error == 0 and str(exact.gcd) == "x - 1"
    with pytest.raises(hl.InvalidInput):
        hl.approx_gcd("x*y", "x", tol=1e-3)
    with pytest.raises(hl.InvalidInput, match="q-num"):
        hl.approx_gcd("x", "x", tol=1e-3, field="q-num")
    with pytest.raises(hl.InvalidInput, match="tol"):
        hl.approx_gcd("x", "x", tol="-1")


def test_approx_gcd_over_the_complex_fields():
    """`I` is the imaginary unit in the complex fields. The degree-1 ε-GCD is the nearest
    common root: the pair with the common root z nearest to (f, g) is at distance
    (|f(z)|²/‖(1, z, z²)‖² + |g(z)|²/‖(1, z, z²)‖²)^(1/2), minimised here by mpmath's
    Newton iteration on the gradient, independently of the module."""
    mpmath.mp.dps = 30
    # (x - i)(x - 2) + 1e-9·x = x² - (2 + i)x + 2i + 1e-9·x
    f = [mpmath.mpc(0, 2), mpmath.mpc(-2, -1) + mpmath.mpf(10) ** -9, mpmath.mpc(1)]
    g = [mpmath.mpc(3, 0), mpmath.mpc(0, 2), mpmath.mpc(1)]  # (x - i)(x + 3i) = x² + 2i x + 3

    def ev(c, z):
        return c[0] + c[1] * z + c[2] * z * z

    data = math.sqrt(sum(abs(c) ** 2 for c in f + g))

    def dist2(x, y):
        z = mpmath.mpc(x, y)
        s = 1 + abs(z) ** 2 + abs(z) ** 4
        return (abs(ev(f, z)) ** 2 + abs(ev(g, z)) ** 2) / s

    # Newton on the gradient, central differences at 30 digits
    x, y, h = mpmath.mpf("0.00000000005"), mpmath.mpf(1), mpmath.mpf(10) ** -10
    for _ in range(20):
        gx = (dist2(x + h, y) - dist2(x - h, y)) / (2 * h)
        gy = (dist2(x, y + h) - dist2(x, y - h)) / (2 * h)
        hxx = (dist2(x + h, y) - 2 * dist2(x, y) + dist2(x - h, y)) / h**2
        hyy = (dist2(x, y + h) - 2 * dist2(x, y) + dist2(x, y - h)) / h**2
        hxy = (dist2(x + h, y + h) - dist2(x + h, y - h) - dist2(x - h, y + h)
               + dist2(x - h, y - h)) / (4 * h**2)
        det = hxx * hyy - hxy * hxy
        x, y = x - (hyy * gx - hxy * gy) / det, y - (hxx * gy - hxy * gx) / det
    z_ref = complex(x, y)
    beta_ref = float(mpmath.sqrt(dist2(x, y))) / data
    a = "(x - I)*(x - 2) + 1/1000000000*x"
    b = "(x - I)*(x + 3*I)"
    for field in ("complex-f64", "complex-mpfr:100"):
        r = hl.approx_gcd(a, b, tol=1e-6, field=field)
        assert r.degree == 1 and r.field == field
        c = r.gcd.to_dict()
        root = -complex(c[(0,)]) / complex(c[(1,)])
        assert abs(root - z_ref) < 1e-8, (field, root, z_ref)
        assert abs(float(r.backward_error) - beta_ref) <= 1e-3 * beta_ref
        assert r.to_dict(strings=True)["degree"] == 1
        assert hl.approx_gcd(a, b, tol=beta_ref / 10, field=field).degree == 0


def test_structure_at_a_noise_level_over_the_complex_fields():
    """(x − i)³(x − 2 + i)² with (1 + i)·1e-12·x² added: at noise 1e-10 the structure
    [3, 2] with its roots near i and 2 − i (the perturbation moves them by far less than
    1e-6), over complex f64 and complex MPFR; no tolerance ladder there."""
    p = "(x - I)^3*(x - 2 + I)^2 + (1 + I)/10^12*x^2"
    for field in ("complex-f64", "complex-mpfr:128"):
        a = hl.sqf(p, approx=True, noise=1e-10, field=field)
        assert a.answer.structure == [3, 2], field
        assert a.ladder is None
        got = {m: complex(float(z.re), float(z.im)) for z, m in a.answer.roots}
        assert abs(got[3] - 1j) < 1e-6 and abs(got[2] - (2 - 1j)) < 1e-6, got
        assert a.answer.backward_error <= mpmath.mpf("1e-10")
        assert a.to_dict(strings=True)["ladder"] is None
    with pytest.raises(hl.InvalidInput):
        hl.sqf(p, approx=True, field="complex-f64")


# ---- numeric fields ----------------------------------------------------------------------

def test_f64_charpoly_against_numpy():
    np = pytest.importorskip("numpy")
    rng = np.random.default_rng(15)
    a = rng.standard_normal((6, 6))
    expected = np.poly(a)  # characteristic polynomial, highest degree first
    m = hl.Matrix(a.tolist(), field="f64")
    for method in ("berkowitz", "hessenberg", "minors", "auto"):
        p = m.charpoly(method=method)
        got = [dict(p.terms()).get((6 - k,), 0.0) for k in range(7)]
        assert np.allclose(got, expected, rtol=1e-9, atol=1e-9), method


def test_ball_charpoly_contains_the_exact_coefficients():
    rows = [[Fraction(1, 3), 2, 0], [1, Fraction(-5, 7), 1], [0, 3, 4]]
    exact = [Fraction(int(c.p), int(c.q)) for c in sympy.Matrix(rows).charpoly(X).all_coeffs()]
    for field in ("ball:64", "ball-f64"):
        c = hl.charpoly(hl.Matrix(rows, field=field))
        coeffs = dict(c.poly.terms())
        for k, e in enumerate(exact):
            ball = coeffs.get((3 - k,))
            if ball is None:
                assert e == 0
            else:
                assert ball.contains(e), (field, k, ball, e)
    assert hl.Matrix(rows).change_field("ball:64") == hl.Matrix(rows, field="ball:64")


def test_to_dict_values_keep_the_json_shape():
    d = hl.sqf("(x - 1)^2*(x + 3)").to_dict()
    assert d["factors"][1]["multiplicity"] == 2 and isinstance(d["factors"][1]["poly"], hl.Poly)
    s = hl.sqf("(x - 1)^2*(x + 3)", approx=True, field="f64")[0].to_dict()
    assert s["factors"][0]["multiplicity"] == 1 and isinstance(s["factors"][0]["poly"], hl.Poly)
    g = hl.approx_gcd("(x - 1)*(x - 2)", "(x - 1)*(x + 3)", tol=1e-8, field="f64").to_dict()
    assert isinstance(g["attempts"][0]["sigma"], mpmath.mpf)
    assert isinstance(g["cofactors"], list) and len(g["cofactors"]) == 2
