"""Type stubs of hensel_lab._native (re-exported by hensel_lab)."""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import mpmath

__version__: str

#: Any number the module reads exactly: int, float, complex, Fraction, Decimal, mpmath
#: mpf/mpc, SymPy and NumPy numbers, or text in the command line's number grammar.
Number = Union[int, float, complex, Fraction, str, "mpmath.mpf", "mpmath.mpc", Any]
#: The Python value of a field element: Fraction (q), float (f64), mpmath.mpf (mpfr:BITS),
#: complex (complex-f64), mpmath.mpc (complex-mpfr:BITS), Ball (ball:BITS, ball-f64).
Value = Union[Fraction, float, "mpmath.mpf", complex, "mpmath.mpc", "Ball"]
#: A polynomial argument: a Poly, or text parsed exactly.
PolyLike = Union["Poly", str]

# ---- core: values, polynomials, roots --------------------------------------------------

class Ball:
    """A real ball [mid - rad, mid + rad] from the ball fields ("ball:BITS", "ball-f64")."""

    @property
    def mid(self) -> Union["mpmath.mpf", float]:
        """The midpoint (exact binary value)."""
    @property
    def rad(self) -> Union["mpmath.mpf", float]:
        """The radius: a rigorous upper bound of the error (inf when unbounded)."""
    def contains(self, x: Number) -> bool:
        """True when x lies in the ball, decided exactly."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]:
        """{"mid", "rad"} as Fractions, or as decimal strings that still enclose the ball."""

class Poly:
    """A multivariate polynomial with coefficients in one field.

    Poly("x^2 - 2*x*y + 1/3", field="q") parses the command line's syntax; every number is
    read exactly and rounded once into the field.
    """

    def __init__(self, text: str, field: str = "q", vars: Optional[Sequence[str]] = None) -> None: ...
    @staticmethod
    def from_dict(terms: Mapping[Union[Tuple[int, ...], int], Number], vars: Sequence[str], field: str = "q") -> Poly:
        """From {exponent tuple: coefficient} and the variable names."""
    @staticmethod
    def from_sympy(expr: Any, field: str = "q", gens: Optional[Sequence[Any]] = None) -> Poly:
        """From a SymPy expression or sympy.Poly (needs SymPy)."""
    @property
    def field(self) -> str:
        """The field's name ("q", "mpfr:256", ...)."""
    @property
    def vars(self) -> List[str]:
        """The variable names, in order."""
    def degree(self, var: Optional[str] = None) -> int:
        """Total degree, or the degree in var (0 if absent); -1 for the zero polynomial."""
    def terms(self, strings: bool = False) -> List[Tuple[Tuple[int, ...], Any]]:
        """[(exponents, coefficient)], highest first; exact strings with strings=True."""
    def to_dict(self, strings: bool = False) -> Dict[Tuple[int, ...], Any]:
        """{exponent tuple: coefficient}."""
    def change_field(self, field: str) -> Poly:
        """The same polynomial over another field (one correct rounding per coefficient)."""
    def subs(self, values: Mapping[str, Union[Number, Poly]]) -> Poly:
        """Substitutes numbers or polynomials for variables."""
    def eval(self, values: Union[Mapping[str, Number], Sequence[Number]]) -> Value:
        """The value at a point (every variable given)."""
    def diff(self, var: str) -> Poly:
        """The partial derivative in var."""
    def is_zero(self) -> bool: ...
    def __add__(self, other: Union[Poly, Number]) -> Poly: ...
    def __radd__(self, other: Number) -> Poly: ...
    def __sub__(self, other: Union[Poly, Number]) -> Poly: ...
    def __rsub__(self, other: Number) -> Poly: ...
    def __mul__(self, other: Union[Poly, Number]) -> Poly: ...
    def __rmul__(self, other: Number) -> Poly: ...
    def __neg__(self) -> Poly: ...
    def __pow__(self, n: int, modulo: None = None) -> Poly: ...
    def __eq__(self, other: object) -> bool: ...
    def __len__(self) -> int: ...
    def __reduce__(self) -> Any:
        """Pickling keeps the exact coefficients (and ball radii)."""

class Disc:
    """A certified disc |z - centre| <= radius holding `multiplicity` roots."""

    @property
    def centre(self) -> Union["mpmath.mpc", complex]: ...
    @property
    def radius(self) -> Union["mpmath.mpf", float]: ...
    @property
    def multiplicity(self) -> int: ...
    @property
    def kind(self) -> str:
        """"isolated" or "cluster"."""
    @property
    def is_real(self) -> bool: ...
    @property
    def certified(self) -> bool: ...
    @property
    def certified_digits(self) -> Union[int, str]:
        """Digits the printed disc certifies (a floor), or "exact"."""
    @property
    def re_text(self) -> str: ...
    @property
    def im_text(self) -> str: ...
    @property
    def radius_text(self) -> str: ...
    def contains(self, z: Number) -> bool:
        """True when z lies in the disc, decided exactly."""
    def to_dict(self) -> Dict[str, Any]: ...

def get_limits() -> Dict[str, int]:
    """The resource limits in force ({"max_order": 1000, ...})."""

def set_limits(**limits: int) -> Dict[str, int]:
    """Changes resource limits for the process (keywords of get_limits); returns them."""

def roots(poly: PolyLike, *, digits: Optional[int] = None, field: Optional[str] = None, var: Optional[str] = None) -> List[Disc]:
    """Certified roots of a univariate polynomial (exact input; I is the imaginary unit)."""

# ---- series roots, perturbation, Hensel lift, Hensel series (pyseries) -------------------

#: Values of variables: a dict {name: number} or the command line's text "a=1/1000,b=0".
Assignments = Union[Mapping[str, Number], str]
#: The aircraft as a polynomial source: True (the paper's, embedded) or a TOML file's path.
AircraftSource = Union["Aircraft", bool, str, Any]  # Any: an os.PathLike

class SeriesRoot:
    """The Taylor series root X(u) = zeta + sum_d h_d(u - u0) at a simple root, truncated at
    total degree `order`, with the diagnostics of `hensel-lab series`."""

    @property
    def field(self) -> str:
        """The field of the computation (a non-real root switches to the complex version)."""
    @property
    def root(self) -> Value:
        """The root zeta of F(X, u0), refined to the working precision."""
    @property
    def derivative(self) -> Value:
        """F_X(zeta, u0), non-zero for a simple root."""
    @property
    def params(self) -> List[str]: ...
    @property
    def point(self) -> List[Fraction]:
        """The expansion point u0."""
    @property
    def order(self) -> int: ...
    @property
    def series(self) -> Poly:
        """The truncated series as a Poly in the parameters (t = u - u0)."""
    @property
    def polynomial(self) -> Poly:
        """The polynomial F that was expanded (exact; `at` substituted)."""
    def coefficients(self) -> List[Value]:
        """The coefficients of t^0 ... t^k (one parameter only)."""
    def homogeneous_parts(self) -> List[Poly]:
        """h_0 = zeta, h_1, ..., h_k."""
    def eval(self, at: Union[Mapping[str, Number], Sequence[Number]]) -> Value:
        """The truncated series at a parameter point u (original parameters)."""
    @property
    def degree_norms(self) -> List["mpmath.mpf"]:
        """Max-norm of h_d per degree (exact)."""
    @property
    def degree_norms_l1(self) -> List["mpmath.mpf"]:
        """l1-norm of h_d per degree (exact)."""
    @property
    def radius_estimate(self) -> Optional[float]:
        """The radius of convergence estimated from the l1 norms."""
    @property
    def radius_along(self) -> List[Tuple[List[Fraction], Optional[float]]]:
        """(direction, radius estimate) per direction."""
    @property
    def cross_check_difference(self) -> "mpmath.mpf":
        """Max-norm of the difference to term-by-term lifting."""
    @property
    def newton_time(self) -> float:
        """Seconds spent in the Newton iteration."""
    @property
    def collisions(self) -> List[Dict[str, Any]]:
        """Nearest zeros of the discriminant per direction: direction, s, s_radius, distance,
        colliding_root, involves_root, kind, multiplicity_in_discriminant."""
    @property
    def radius_bound_from_branch_points(self) -> Optional[float]:
        """Distance of the nearest branch point involving this root."""
    @property
    def verdict(self) -> Optional[Dict[str, Any]]:
        """The convergence verdict at verdict_at: at, verdict, term_ratio, term_sizes,
        true_root, errors_of_partial_sums, rule."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]:
        """Everything (the CLI's JSON keys), exact or as the CLI's strings."""

def series_roots(
    poly: Optional[PolyLike] = None,
    *,
    params: Sequence[str],
    root: Union[Number, Sequence[Number]],
    var: str = "X",
    order: int = 3,
    field: Optional[str] = None,
    at: Optional[Assignments] = None,
    point: Optional[Assignments] = None,
    directions: Optional[Sequence[Sequence[Number]]] = None,
    collisions: int = 3,
    verdict_at: Optional[Assignments] = None,
    aircraft: Optional[AircraftSource] = None,
    constants: Optional[str] = None,
) -> List[SeriesRoot]:
    """Taylor series roots of F(X, u) at the roots of F(X, u0) nearest `root` (one
    SeriesRoot per root given); `hensel-lab series` as a function. Default field mpfr:256."""

class EigenSeries:
    """One eigenvalue zeta of A_low and its perturbation series (status "ok"), or why there
    is none ("skipped": multiple; "failed")."""

    @property
    def zeta(self) -> Union["mpmath.mpf", "mpmath.mpc"]: ...
    @property
    def zeta_radius(self) -> "mpmath.mpf": ...
    @property
    def multiplicity(self) -> int: ...
    @property
    def is_real(self) -> bool: ...
    @property
    def status(self) -> str: ...
    @property
    def reason(self) -> Optional[str]: ...
    @property
    def eigenvalue_series(self) -> Optional[Poly]:
        """lambda(u) truncated at total degree k."""
    @property
    def homogeneous_parts(self) -> Optional[List[Poly]]:
        """[lambda^(0) = zeta, lambda^(1), ..., lambda^(k)]."""
    @property
    def eigenvector_series(self) -> Optional[List[Poly]]:
        """v(u), one Poly per component (with vectors=True)."""
    @property
    def condition(self) -> Optional["mpmath.mpf"]: ...
    @property
    def normalisation_index(self) -> Optional[int]:
        """The component (0-based) of the eigenvector held at 1."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

class Perturbation:
    """The eigenvalue perturbation series of the aircraft matrix, one EigenSeries per
    eigenvalue of A_low."""

    @property
    def at(self) -> Dict[str, Fraction]: ...
    @property
    def params(self) -> List[str]: ...
    @property
    def order(self) -> int: ...
    @property
    def prec(self) -> int: ...
    @property
    def method(self) -> str: ...
    @property
    def eigenvalues(self) -> List[EigenSeries]: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

def perturb(
    *,
    at: Optional[Assignments] = None,
    order: int = 3,
    prec: Optional[int] = None,
    vectors: bool = False,
    aircraft: Optional[AircraftSource] = None,
    constants: Optional[str] = None,
) -> Perturbation:
    """`hensel-lab perturb` as a function (default at="alpha_m0=1/1000", prec=256)."""

class HenselFactors:
    """The factors of a Hensel construction F = G1*G2*... mod (u)^(k+1)."""

    @property
    def factors(self) -> List[Poly]: ...
    @property
    def order(self) -> int: ...
    @property
    def field(self) -> str: ...
    @property
    def initial_defect(self) -> "mpmath.mpf": ...
    @property
    def step_norms(self) -> List["mpmath.mpf"]: ...
    @property
    def joint_truncation(self) -> bool: ...
    @property
    def variable_note(self) -> str: ...
    @property
    def lifted(self) -> Poly:
        """The polynomial that was lifted (after shift, scaling, cluster shift, tiny terms)."""
    @property
    def residual(self) -> Poly:
        """lifted - prod(Gi) truncated at the order: zero up to rounding."""
    @property
    def residual_norm(self) -> "mpmath.mpf": ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

def hensel(
    poly: Optional[PolyLike] = None,
    *,
    params: Sequence[str],
    var: str = "X",
    at: Optional[Assignments] = None,
    shift: Optional[Assignments] = None,
    scale: Optional[Number] = None,
    factors: Optional[Union[Sequence[PolyLike], str]] = None,
    split_at: Optional[Number] = None,
    multiplicity: Optional[int] = None,
    drop_below: Optional[Number] = None,
    order: int = 4,
    joint: bool = False,
    field: Optional[str] = None,
    aircraft: Optional[AircraftSource] = None,
    constants: Optional[str] = None,
) -> HenselFactors:
    """`hensel-lab hensel` as a function: factors=[...] or split_at=C with multiplicity=M."""

class HenselBranch:
    """One branch X(u) = sum_k y_k(u) of a HenselSeries."""

    @property
    def field(self) -> str:
        """The field the branch was lifted in: the series' field, "complex-mpfr:BITS", or
        "q(alpha: m(alpha))" for a branch lifted exactly over a number field Q(alpha)."""

    @property
    def number_field(self) -> Optional[Dict[str, Any]]:
        """Over Q(alpha): {generator, minimal_polynomial, disc: {re, im, radius} (Fraction)}."""
    @property
    def exact_terms(self) -> Optional[List[Dict[str, Any]]]:
        """Over Q(alpha): {k, degree, numerator, denominator, numerator_text,
        denominator_text}, each polynomial {exponents: [c0, c1, ...]} (c0 + c1*alpha + ...)."""
    def exact_residual_vanishes(self) -> Optional[bool]:
        """Over Q(alpha): whether the exact residual is zero in Q(alpha) to the order."""

    @property
    def edge(self) -> int: ...
    @property
    def slope(self) -> Fraction: ...
    @property
    def sign(self) -> int: ...
    @property
    def radicals(self) -> List[Tuple[str, str]]:
        """(param, var) with param = var^2."""
    @property
    def vars(self) -> List[str]: ...
    @property
    def leading(self) -> str: ...
    @property
    def terms(self) -> List[Dict[str, Any]]:
        """{k, degree (Fraction), numerator (Poly), denominator (Poly)} per term."""
    def partial_sums(self, at: Union[Assignments, Sequence[Number]]) -> List[Value]:
        """sum_{k<=K} y_k(u*) for K = 0..order."""
    def residual(self) -> List[Poly]:
        """[t^j] F~(sum t^k y_k), j = 0..K: zero when the branch solves F to its order."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

class HenselSeries:
    """The Hensel series at a singular point: Newton polygon, branches, unresolved factors."""

    @property
    def field(self) -> str: ...
    @property
    def params(self) -> List[str]: ...
    @property
    def order(self) -> int: ...
    @property
    def newton_polygon(self) -> List[Tuple[int, int]]: ...
    @property
    def edges(self) -> List[Dict[str, Any]]:
        """{slope, from, to, newton_polynomial} per edge."""
    @property
    def newton_polynomial(self) -> Optional[Poly]: ...
    @property
    def zero_roots(self) -> int: ...
    @property
    def cluster(self) -> Optional[Dict[str, Any]]:
        """{multiplicity, lift_degree, factor} when a cluster factor was split off."""
    @property
    def target(self) -> Poly:
        """The polynomial expanded."""
    @property
    def branches(self) -> List[HenselBranch]: ...
    @property
    def unresolved(self) -> List[Dict[str, Any]]: ...
    def convergence(self, at: Union[Assignments, Sequence[Number]], digits: int = 30) -> List[Dict[str, Any]]:
        """{branch, root, errors} per branch: partial sums against the certified roots."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

def hensel_series(
    poly: PolyLike,
    *,
    params: Sequence[str],
    var: str = "X",
    order: int = 4,
    drop_below: Optional[Number] = None,
    field: Optional[str] = None,
) -> HenselSeries:
    """`hensel-lab hensel-series` as a function (default field mpfr:256, order <= 40)."""
# ---- pyalg: matrices, the aircraft, charpoly, expand, sqf, gcd -------------------------

import os

#: A polynomial argument that may also be an aircraft (its C = det(X*I - A)/X).
PolyOrAircraft = Union["Poly", str, "Aircraft"]
#: A size (error, tolerance, condition number): its exact binary value, any exponent.
Measure = Union["mpmath.mpf", float]

def expand(poly: PolyLike, field: str = "q", *, vars: Optional[Sequence[str]] = None) -> Poly:
    """The expression expanded exactly over Q, each coefficient rounded once into field."""

class Matrix:
    """A matrix of numbers or polynomials over one field.

    Matrix([[1, "1/2"], ["a", Poly("b + 1")]], field="q") from rows, or Matrix(text) in the
    command line's matrix format ("R C", then R lines of C entries separated by ",").
    """

    def __init__(self, data: Union[str, Sequence[Sequence[Union[Number, Poly]]]], field: str = "q") -> None: ...
    @property
    def dim(self) -> Tuple[int, int]:
        """(rows, columns)."""
    @property
    def field(self) -> str: ...
    @property
    def vars(self) -> List[str]:
        """The variables of the entries (the parameters)."""
    def __getitem__(self, key: Tuple[int, int]) -> Union[Value, Poly]:
        """The entry m[i, j] (0-based, negative from the end): a value when constant, else a Poly."""
    def to_list(self) -> List[List[Union[Value, Poly]]]: ...
    def change_field(self, field: str) -> Matrix: ...
    def charpoly(self, var: str = "x", method: Optional[str] = None) -> Poly:
        """det(var*I - A); method: berkowitz (default), blocks, hessenberg, modular, interpolation,
        minors (expansion into minors, for sparse matrices) or auto (chosen by cost)."""
    def __eq__(self, other: object) -> bool: ...
    def __len__(self) -> int: ...

class Charpoly:
    """A characteristic polynomial with its block factors (as hensel-lab charpoly)."""

    @property
    def definition(self) -> str:
        """e.g. "det(x*I - A)" or "C = det(X*I - A)/X"."""
    @property
    def poly(self) -> Poly: ...
    @property
    def factors(self) -> List[Poly]:
        """One factor per diagonal block (empty with blocks=False)."""
    @property
    def blocks(self) -> List[Tuple[str, List[str], Poly]]:
        """[(name, states, factor)]: the aircraft's are Lat and Lon."""
    @property
    def vars(self) -> List[str]:
        """The variables that occur in poly."""
    @property
    def at(self) -> Dict[str, Fraction]:
        """The values substituted."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

class Aircraft:
    """The control model's aircraft: Aircraft() is the paper's."""

    def __init__(self) -> None: ...
    @staticmethod
    def from_toml(path: Union[str, "os.PathLike[str]"]) -> Aircraft:
        """Reads an aircraft file exactly as --aircraft FILE does."""
    @staticmethod
    def from_toml_text(text: str, origin: str = "<text>") -> Aircraft: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    def constants(self, which: Optional[str] = None) -> Dict[str, Fraction]:
        """The 12 constants: which="paper" (default) or "derived"."""
    def matrix(self, *, constants: Optional[str] = None, symbolic: bool = False, field: str = "q") -> Matrix:
        """The 9x9 matrix A over Q[alpha_m0, e_plus, f_plus]."""
    def charpoly(
        self,
        *,
        constants: Optional[str] = None,
        symbolic: bool = False,
        blocks: bool = True,
        method: Optional[str] = None,
        at: Optional[Mapping[str, Number]] = None,
    ) -> Charpoly:
        """C = det(X*I - A)/X = Lat * Lon."""
    def to_dict(self) -> Dict[str, Any]: ...

def charpoly(
    source: Union[Matrix, str, Aircraft],
    *,
    var: Optional[str] = None,
    blocks: bool = True,
    method: Optional[str] = None,
    at: Optional[Mapping[str, Number]] = None,
    constants: Optional[str] = None,
    symbolic: bool = False,
) -> Charpoly:
    """The characteristic polynomial with its block factors."""

class SquareFree:
    """The exact square-free decomposition p = leading * prod f_i^i over Q."""

    @property
    def var(self) -> str: ...
    @property
    def leading(self) -> Fraction: ...
    @property
    def factors(self) -> List[Tuple[Poly, int]]: ...
    @property
    def multiplicities(self) -> List[int]: ...
    @property
    def degree(self) -> int: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

class Centre:
    """A cluster centre: re and im in the field (Ball in a ball field)."""

    @property
    def re(self) -> Value: ...
    @property
    def im(self) -> Value: ...
    @property
    def is_real(self) -> bool: ...
    @property
    def accuracy(self) -> Optional[Measure]:
        """The ball radius (ball fields), else None."""
    def __complex__(self) -> complex: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

class Structure:
    """One rung of the approximate square-free ladder."""

    @property
    def multiplicities(self) -> List[int]: ...
    @property
    def structure(self) -> List[int]: ...
    @property
    def centres(self) -> List[Centre]: ...
    @property
    def centres_scaled(self) -> List[Centre]: ...
    @property
    def refined_centres(self) -> List[Centre]: ...
    @property
    def cofactor(self) -> Poly: ...
    @property
    def cofactor_scaled(self) -> Poly: ...
    @property
    def factors(self) -> List[Tuple[Poly, int]]: ...
    @property
    def factors_scaled(self) -> List[Tuple[Poly, int]]: ...
    @property
    def tolerance_remainder(self) -> Measure: ...
    @property
    def backward_error(self) -> Measure: ...
    @property
    def paper_backward_error(self) -> Optional[Measure]: ...
    @property
    def condition(self) -> Measure: ...
    @property
    def condition_absolute(self) -> Measure: ...
    @property
    def from_paper_method(self) -> bool: ...
    @property
    def iterations(self) -> int: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

class SqfLadder:
    """The tolerance ladder: structures, most multiple first (len, index, iterate)."""

    @property
    def structures(self) -> List[Structure]: ...
    @property
    def var(self) -> str: ...
    @property
    def field(self) -> str: ...
    @property
    def scaled(self) -> bool: ...
    @property
    def scale(self) -> Value: ...
    @property
    def leading(self) -> Value: ...
    @property
    def working(self) -> Poly: ...
    @property
    def tolerance(self) -> Measure: ...
    @property
    def rounding_floor(self) -> Measure: ...
    @property
    def weights(self) -> str: ...
    @property
    def candidates(self) -> int: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Structure: ...

class NoisyStructure:
    """One structure fitted at a noise level: roots, factors, backward error, condition."""

    @property
    def structure(self) -> List[int]: ...
    @property
    def roots(self) -> List[Tuple[Centre, int]]: ...
    @property
    def factors(self) -> List[Tuple[Poly, int]]: ...
    @property
    def backward_error(self) -> Any: ...
    @property
    def condition(self) -> Any: ...
    @property
    def condition_absolute(self) -> Any: ...
    @property
    def attainable_digits(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def source(self) -> str: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

class SqfAtNoise:
    """The structure of highest multiplicity within the noise level, and the rest."""

    @property
    def answer(self) -> NoisyStructure: ...
    @property
    def structure(self) -> List[int]: ...
    @property
    def roots(self) -> List[Tuple[Centre, int]]: ...
    @property
    def also_within_noise(self) -> List[List[int]]: ...
    @property
    def alternatives(self) -> List[NoisyStructure]: ...
    @property
    def ladder(self) -> Optional[SqfLadder]: ...
    @property
    def noise(self) -> Any: ...
    @property
    def noise_source(self) -> str: ...
    @property
    def weights(self) -> str: ...
    @property
    def field(self) -> str: ...
    @property
    def var(self) -> str: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

def sqf(
    poly: PolyOrAircraft,
    *,
    approx: bool = False,
    tol: Optional[Number] = None,
    field: Optional[str] = None,
    prec: Optional[int] = None,
    weights: Optional[str] = None,
    scale: bool = True,
    at: Optional[Mapping[str, Number]] = None,
    var: Optional[str] = None,
    constants: Optional[str] = None,
    noise: Optional[Union[Number, str]] = None,
) -> Union[SquareFree, SqfLadder, SqfAtNoise]:
    """Exact square-free decomposition, the approximate ladder with approx=True, or the
    structure at a noise level with approx=True, noise=θ (or "data"); field="complex-f64"
    or "complex-mpfr:BITS" (I the imaginary unit) with noise= only."""

class Gcd:
    """The exact GCD over Q (leading coefficient 1, graded lex order) and the cofactors."""

    @property
    def gcd(self) -> Poly: ...
    @property
    def cofactors(self) -> Tuple[Poly, Poly]: ...
    @property
    def method(self) -> str: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

def gcd(a: PolyLike, b: PolyLike) -> Gcd:
    """The exact GCD of two polynomials in any number of variables."""

class ApproxGcd:
    """The approximate GCD (epsilon-GCD) of two univariate polynomials."""

    @property
    def gcd(self) -> Poly: ...
    @property
    def degree(self) -> int: ...
    @property
    def var(self) -> str: ...
    @property
    def field(self) -> str: ...
    @property
    def cofactors(self) -> Tuple[Poly, Poly]: ...
    @property
    def perturbed(self) -> Tuple[Poly, Poly]: ...
    @property
    def backward_error(self) -> Measure: ...
    @property
    def backward_errors(self) -> Tuple[Measure, Measure]: ...
    @property
    def condition(self) -> Measure: ...
    @property
    def tolerance(self) -> Measure: ...
    @property
    def rounding_floor(self) -> Measure: ...
    @property
    def attempts(self) -> List[Tuple[int, Measure, Optional[Measure]]]: ...
    @property
    def iterations(self) -> int: ...
    @property
    def exhausted(self) -> bool: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

def approx_gcd(
    a: PolyLike,
    b: PolyLike,
    *,
    tol: Number,
    field: Optional[str] = None,
    prec: Optional[int] = None,
    weights: Optional[str] = None,
    var: Optional[str] = None,
) -> ApproxGcd:
    """The approximate GCD (as hensel-lab gcd --tol); field="complex-f64" or
    "complex-mpfr:BITS" reads I as the imaginary unit."""
# ---- precision studies: the ladder, problems A and B, reproduce --------------------------

import os
from typing import Iterator

#: A precision of the ladder: "f64", "mpfr:BITS" (or BITS), "ball-f64", "ball:BITS", "q".
Precision = Union[str, int]

class LadderRow:
    """One output coefficient of one precision of a ladder, measured against the reference."""

    @property
    def stage(self) -> str: ...
    @property
    def precision(self) -> str:
        """The precision's name ("f64", "mpfr:113", "ball-f64", "ball:53", "q")."""
    @property
    def bits(self) -> int:
        """The precision asked for, in bits (0 for q)."""
    @property
    def bits_used(self) -> int:
        """The precision that succeeded (a ball precision may have been doubled)."""
    @property
    def label(self) -> str:
        """What the coefficient is, e.g. "G1/X^2*alpha_m0"."""
    @property
    def value(self) -> Union[float, "mpmath.mpf", "Ball", Fraction]:
        """The computed value, exact, in the Python type of the precision."""
    @property
    def reference(self) -> Union[Fraction, "mpmath.mpf"]:
        """The reference value (Fraction when the reference is q)."""
    @property
    def value_text(self) -> str:
        """The value as the command line prints it."""
    @property
    def reference_text(self) -> str: ...
    @property
    def rel_error(self) -> Union["mpmath.mpf", float]:
        """Relative error against the reference (exact mpf; inf when unbounded)."""
    @property
    def log10_rel_error(self) -> float:
        """log10 of the relative error (-inf when 0)."""
    @property
    def digits_lost(self) -> float:
        """log10(rel_error / u), at least 0."""
    @property
    def cancellation_digits(self) -> Optional[float]:
        """Cancellation measured during the computation (plain float precisions)."""
    @property
    def amplification_digits(self) -> Optional[float]: ...
    @property
    def error_estimate(self) -> Optional["mpmath.mpf"]:
        """Running error estimate u*s/|v| (plain float precisions)."""
    @property
    def certified_bound(self) -> Optional[Union["mpmath.mpf", float]]:
        """Ball radius / |midpoint| (ball precisions)."""
    @property
    def bound_holds(self) -> Optional[bool]:
        """Whether the reference lies in the ball (ball precisions, when checkable)."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]:
        """The attributes as a dict, or the command line's JSON fields with strings=True."""

class Ladder:
    """The precision ladder of one stage: a sequence of LadderRow."""

    @property
    def rows(self) -> List[LadderRow]: ...
    @property
    def rungs(self) -> List[Dict[str, Any]]:
        """One summary per precision (status, seconds, max/median digits lost, ...)."""
    @property
    def stage(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def reference(self) -> str:
        """"q", or "mpfr:BITS" above every precision asked."""
    @property
    def reference_bits(self) -> int: ...
    @property
    def reference_on_ladder(self) -> bool: ...
    @property
    def outputs(self) -> int: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int) -> LadderRow: ...
    def __iter__(self) -> Iterator[LadderRow]: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]:
        """The ladder as a dict; strings=True: the JSON of `study cancellation --json`."""
    def to_csv(self) -> str:
        """The command line's --csv file."""
    def to_markdown(self) -> str:
        """The command line's summary table."""
    def to_pandas(self) -> Any:
        """The rows as a pandas.DataFrame (ImportError without pandas)."""

def ladder(
    stage: str,
    input: Optional[PolyLike] = None,
    precisions: Optional[Union[str, Sequence[Precision]]] = None,
    *,
    matrix: Optional[str] = None,
    aircraft: Optional[Union[bool, str, "os.PathLike[str]"]] = None,
    constants: Optional[str] = None,
    var: str = "X",
    params: Optional[Union[str, Sequence[str]]] = None,
    at: Optional[Union[str, Mapping[str, Number]]] = None,
    point: Optional[Union[str, Mapping[str, Number], Sequence[Number]]] = None,
    root: Optional[Number] = None,
    centre: Optional[Number] = None,
    multiplicity: Optional[int] = None,
    order: int = 4,
) -> Ladder:
    """The precision ladder of one stage (`hensel-lab study cancellation`); input None: the
    paper's own input of the stage."""

class ProblemA:
    """Problem A on Example 1: tiny terms judged, projections, fitted scalings."""

    @property
    def terms(self) -> List[Dict[str, Any]]: ...
    @property
    def total_terms(self) -> int: ...
    @property
    def paper_dropped(self) -> int: ...
    @property
    def noise_certified(self) -> int: ...
    @property
    def noise_estimated(self) -> int: ...
    @property
    def paper_dropped_structural(self) -> int: ...
    @property
    def paper_dropped_truncation(self) -> int: ...
    @property
    def agree(self) -> int: ...
    @property
    def remainder_norm(self) -> float: ...
    @property
    def below_polygon_norm(self) -> float: ...
    @property
    def worst_f64_correct_digits(self) -> float: ...
    @property
    def scaling_all(self) -> Dict[str, Any]: ...
    @property
    def scaling_kept(self) -> Dict[str, Any]: ...
    @property
    def threshold_changes(self) -> List[Dict[str, Any]]: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def to_markdown(self) -> str: ...

def problem_a() -> ProblemA:
    """Problem A on Example 1 (`hensel-lab study problem-a`)."""

class ProblemB:
    """Problem B measured: cluster splits, synthetic families, extended Hensel."""

    @property
    def options(self) -> Dict[str, Any]: ...
    @property
    def scale(self) -> float: ...
    @property
    def aircraft(self) -> List[Dict[str, Any]]: ...
    @property
    def synthetic(self) -> List[Dict[str, Any]]: ...
    @property
    def extended(self) -> Dict[str, Any]: ...
    @property
    def seconds(self) -> Dict[str, float]: ...
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...
    def to_markdown(self) -> str: ...

def problem_b(
    *,
    preset: str = "default",
    order: Optional[int] = None,
    mpfr_bits: Optional[Sequence[int]] = None,
    f64: Optional[bool] = None,
    reference_bits: Optional[int] = None,
    multiplicities: Optional[Sequence[int]] = None,
    fit_from: Optional[int] = None,
    branch_points: Optional[bool] = None,
    crossing_axes: Optional[Sequence[Union[int, str]]] = None,
    lifted_axes: Optional[Sequence[Union[int, str]]] = None,
    synthetic_exponents: Optional[Sequence[int]] = None,
    synthetic_order: Optional[int] = None,
    synthetic_bits: Optional[Sequence[int]] = None,
    extended_order: Optional[int] = None,
    extended_bits: Optional[Sequence[int]] = None,
) -> ProblemB:
    """Problem B of the paper, measured; preset "default", "quick" or "full"."""

def reproduce(out: Union[str, "os.PathLike[str]"] = "out", *, quick: bool = False) -> List[Dict[str, str]]:
    """Writes the report directory of `hensel-lab reproduce` and returns its items
    (id, paper, ours, status, note)."""

def _time_rust(operation: str, a: str, b: Optional[str] = None, *, digits: int = 15, repetitions: int = 1000) -> float:
    """Benchmarking hook (benches/python/bench_module.py): seconds per call of the library
    operation "parse", "roots", "mul" or "sqf", looped in Rust on inputs parsed once."""


# ---- exact factorisation over Q ------------------------------------------------------------

class Factorization:
    """poly = constant * prod(factor**multiplicity) over Q, factors irreducible and primitive."""

    @property
    def constant(self) -> Fraction: ...
    @property
    def factors(self) -> List[Tuple[Poly, int]]: ...
    @property
    def method(self) -> str: ...
    def expand(self) -> Poly:
        """The product constant * prod(factor**multiplicity)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

def factor(poly: PolyLike, *, at: Optional[Union[Mapping[str, Number], str]] = None, recombination: str = "auto") -> Factorization:
    """Factors a polynomial over Q (any number of variables), as hensel-lab factor."""

# ---- the stable region of the pilot plane ------------------------------------------------

class Stability:
    """The stable region of (e_plus, f_plus): certified cells, boundary crossings on the grid
    lines, area fractions, the most stable setting and the nominal setting with certified
    spectra, optionally the robust region and the series prediction (the keys of
    `hensel-lab stability --json`)."""

    @property
    def cells(self) -> List[Dict[str, Any]]: ...
    @property
    def boundary_points(self) -> List[Dict[str, Any]]: ...
    @property
    def area(self) -> Dict[str, Any]: ...
    @property
    def optimum(self) -> Dict[str, Any]: ...
    @property
    def nominal(self) -> Optional[Dict[str, Any]]: ...
    @property
    def robust(self) -> Optional[Dict[str, Any]]: ...
    @property
    def series(self) -> Optional[Dict[str, Any]]: ...
    def svg(self) -> str:
        """The SVG map as text."""
    def to_dict(self, strings: bool = False) -> Dict[str, Any]: ...

def stability(
    *,
    at: Assignments,
    region: Optional[Union[Mapping[str, Tuple[Number, Number]], str]] = None,
    grid: int = 32,
    subdivide: int = 2,
    digits: int = 15,
    uncertainty: Optional[Number] = None,
    series_orders: Optional[Sequence[int]] = None,
    aircraft: Optional[AircraftSource] = None,
    constants: Optional[str] = None,
) -> Stability:
    """The stable region of the pilot plane (hensel-lab stability as a function)."""

# ---- damage sweeps ----------------------------------------------------------------------

class SweepPlan:
    """A resolved damage sweep (axes, pilot region, points); pickles by its canonical text."""

    @staticmethod
    def from_file(path: str) -> "SweepPlan": ...
    @staticmethod
    def from_spec(text: str, base: Optional[str] = None) -> "SweepPlan": ...
    @staticmethod
    def from_canonical(text: str) -> "SweepPlan": ...
    @property
    def canonical(self) -> str: ...
    @property
    def fingerprint(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def axes(self) -> List[str]: ...
    def point(self, index: int) -> Dict[str, Fraction]: ...
    def __len__(self) -> int: ...

def sweep_point(plan: SweepPlan, index: int, evaluator: str = "stability") -> str:
    """The store row of one point, as JSON text."""
def sweep_pending(plan: SweepPlan, store: str, evaluator: str = "stability",
                  shard: Optional[str] = None, retry_failed: bool = False) -> List[int]:
    """The points of the shard the store does not hold yet (creates the store)."""
def sweep_write(plan: SweepPlan, store: str, rows: Sequence[str], evaluator: str = "stability") -> int:
    """Writes rows (JSON texts of sweep_point) in one transaction."""
def sweep_rows(store: str) -> List[str]:
    """Every row of a store, in point order, as JSON texts."""
def sweep_run(plan: SweepPlan, store: str, evaluator: str = "stability", shard: Optional[str] = None,
              threads: Optional[int] = None, retry_failed: bool = False) -> Dict[str, Any]:
    """The sweep on this machine (rayon) into the store; the counts and seconds."""
def sweep_merge(out: str, inputs: Sequence[str], force: bool = False) -> Dict[str, int]:
    """Merges the stores of the shards of one sweep into a new store."""
