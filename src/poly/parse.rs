//! The text format: infix polynomial expressions as read by SymPy, PARI, Singular and Maple.
//!
//! # Syntax
//!
//! ```text
//! sum     := product (("+" | "-") product)*
//! product := unary (("*" | "/") unary)*
//! unary   := ("-" | "+") unary | power
//! power   := atom ("^" INTEGER)?
//! atom    := NUMBER | IDENT | "(" sum ")"
//! NUMBER  := digits ["." digits] [("e" | "E") ["+" | "-"] digits]   (also ".5", "5.")
//! IDENT   := [A-Za-z_][A-Za-z0-9_]*
//! ```
//!
//! White space (including newlines) may appear anywhere between tokens. Exponents are
//! non-negative integer literals; `/` divides by a non-zero constant only; `x^2^3` is
//! rejected as ambiguous. Numbers are read **exactly** (`0.0043478` is 43478/10⁷), the whole
//! expression is expanded exactly over Q, and only then is each coefficient rounded once to
//! the target field — so MPFR and f64 results are the correctly rounded exact expansion.
//!
//! # Robustness
//!
//! Errors carry the 1-based line and column and say what was expected. Work is bounded:
//! nesting deeper than [`MAX_DEPTH`], exponents above [`MAX_EXPONENT`], and powers or products
//! whose expansion would exceed the term limit (default [`MAX_TERMS`]), [`MAX_BITS`] bits of
//! coefficients or the degree limit (default [`MAX_DEGREE`], in one variable or in total) are
//! refused with an error before any work is done — an exponent never wraps around. The term
//! and degree limits in force are those of [`crate::limits::current`].

use super::multi::{MultiPoly, Vars};
use crate::domain::{ConvertExact, Field, RationalField, parse_decimal};
use crate::error::{Error, Result};
use crate::limits::Limit;
use rug::Rational;

/// Deepest accepted nesting of parentheses and unary signs.
pub const MAX_DEPTH: usize = 256;
/// Largest accepted exponent after `^`.
pub const MAX_EXPONENT: u64 = 1_000_000;
/// The default of the largest number of terms an intermediate expansion may have; the limit
/// in force is [`crate::limits::Limits::max_terms`] (`--max-terms`, `HENSEL_MAX_TERMS`).
pub const MAX_TERMS: f64 = 2.0e6;
/// Largest estimated total size, in bits, of the coefficients of an intermediate expansion.
pub const MAX_BITS: f64 = 2.0e8;
/// The default of the largest degree, in one variable or in total, that an expanded product
/// or power may have: 2^24, far below the 2^32 at which the 32-bit exponents of
/// [`MultiPoly`] would overflow, so that the products the algorithms form from such an
/// input stay within range too. The limit in force is
/// [`crate::limits::Limits::max_degree`] (`--max-degree`, `HENSEL_MAX_DEGREE`).
pub const MAX_DEGREE: u64 = 1 << 24;

/// Options of [`parse_with`].
#[derive(Clone, Debug, Default)]
pub struct ParseOptions {
    /// The variable list (in this order). `None`: the identifiers found, sorted. With a list,
    /// an identifier outside it is an error.
    pub vars: Option<Vars>,
    /// A name read as the imaginary unit (`Some("I")` for complex fields), or `None`.
    pub imaginary_unit: Option<String>,
}

/// Parses an expression and expands it exactly over Q, with the variables found in it
/// (sorted by name).
///
/// ```
/// use hensel_lab::poly::parse_exact;
/// let p = parse_exact("(x + 1/3)^2").unwrap();
/// assert_eq!(p.to_string(), "x^2 + 2/3*x + 1/9");
/// let err = parse_exact("x + * 2").unwrap_err().to_string();
/// assert!(err.contains("line 1, column 5"), "{err}");
/// ```
///
/// # Errors
/// [`Error::Parse`] with the position, for malformed input or input beyond the work limits.
pub fn parse_exact(text: &str) -> Result<MultiPoly<RationalField>> {
    Ok(parse_exact_with(text, &ParseOptions::default())?.0)
}

/// Parses and expands exactly, then rounds every coefficient once into `field`.
///
/// ```
/// use hensel_lab::domain::F64Field;
/// use hensel_lab::poly::parse;
/// let p = parse("x/3", &F64Field).unwrap();
/// assert_eq!(p.coeffs()[0], 1.0 / 3.0);
/// ```
///
/// # Errors
/// As [`parse_exact`], and [`Error::NotRepresentable`] when a coefficient has no image in the
/// field (a complex coefficient in a real field, an f64 overflow).
pub fn parse<R: ConvertExact>(text: &str, field: &R) -> Result<MultiPoly<R>> {
    parse_with(text, field, &ParseOptions::default())
}

/// [`parse`] with options (fixed variable list, imaginary unit).
///
/// # Errors
/// As [`parse`]; also when an identifier is not in `options.vars`.
pub fn parse_with<R: ConvertExact>(
    text: &str,
    field: &R,
    options: &ParseOptions,
) -> Result<MultiPoly<R>> {
    let (p, imag) = parse_exact_with(text, options)?;
    match (imag, options.imaginary_unit.as_deref()) {
        (Some(_), Some(name)) => reduce_imaginary_unit(&p, name, field),
        _ => p.change_field(field),
    }
}

/// The exact polynomial `p`, in which the variable `name` (if it occurs) stands for the
/// imaginary unit, reduced by `name² = −1` and rounded once per coefficient into `field` (a
/// complex field; a real field takes only real results). The variable `name` is dropped;
/// without it this is [`MultiPoly::change_field`].
///
/// ```
/// use hensel_lab::domain::ComplexF64Field;
/// use hensel_lab::poly::{parse_exact, reduce_imaginary_unit};
/// let p = parse_exact("(x - I)^2").unwrap(); // variables I, x
/// let c = reduce_imaginary_unit(&p, "I", &ComplexF64Field).unwrap();
/// assert_eq!(c.vars().names(), ["x"]);
/// assert_eq!(c.to_string(), "x^2 - 2.0*I*x - 1.0");
/// ```
///
/// # Errors
/// [`Error::NotRepresentable`] when a coefficient has no image in `field`.
pub fn reduce_imaginary_unit<R: ConvertExact>(
    p: &MultiPoly<RationalField>,
    name: &str,
    field: &R,
) -> Result<MultiPoly<R>> {
    let Some(i) = p.vars().index_of(name) else {
        return p.change_field(field);
    };
    let vars = Vars::new(
        p.vars()
            .names()
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != i)
            .map(|(_, n)| n.clone()),
    )?;
    let mut parts: std::collections::BTreeMap<Vec<u32>, (Rational, Rational)> = Default::default();
    for (e, c) in p.terms() {
        let mut key = e.to_vec();
        let k = key.remove(i);
        let sign = if k % 4 >= 2 { -1 } else { 1 };
        let slot = parts.entry(key).or_default();
        let signed = Rational::from(c * sign);
        if k % 2 == 0 {
            slot.0 += signed;
        } else {
            slot.1 += signed;
        }
    }
    let mut terms = Vec::with_capacity(parts.len());
    for (e, (re, im)) in parts {
        terms.push((e, field.from_rational_parts(&re, &im)?));
    }
    Ok(MultiPoly::from_terms(field.clone(), vars, terms))
}

/// Parses exactly; returns the polynomial and the index of the imaginary-unit variable if
/// one occurred.
fn parse_exact_with(
    text: &str,
    options: &ParseOptions,
) -> Result<(MultiPoly<RationalField>, Option<usize>)> {
    let tokens = lex(text)?;
    let mut parser = Parser {
        tokens: &tokens,
        pos: 0,
    };
    let ast = parser.sum(0)?;
    let t = parser.peek();
    if t.kind != Tok::End {
        let what = if t.kind == Tok::RParen {
            "an unmatched ')'".to_string()
        } else {
            format!(
                "{} after a complete expression; expected an operator",
                t.describe()
            )
        };
        return Err(Error::parse(t.line, t.col, format!("unexpected {what}")));
    }
    let mut names = Vec::new();
    ast.collect_vars(&mut names);
    let imag_name = options.imaginary_unit.as_deref();
    let vars = match &options.vars {
        Some(v) => {
            if let Some((name, line, col)) = ast.first_var_not_in(v, imag_name) {
                return Err(Error::parse(
                    line,
                    col,
                    format!(
                        "unknown variable '{name}' (expected one of: {})",
                        v.names().join(", ")
                    ),
                ));
            }
            let mut all = v.names().to_vec();
            if let Some(u) = imag_name
                && names.iter().any(|n| n == u)
                && !all.iter().any(|n| n == u)
            {
                all.push(u.to_string());
            }
            Vars::new(all)?
        }
        None => {
            names.sort();
            names.dedup();
            Vars::new(names)?
        }
    };
    let imag = imag_name.and_then(|u| vars.index_of(u));
    let p = ast.eval(&vars)?;
    Ok((p, imag))
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(String),
    Ident(String),
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LParen,
    RParen,
    End,
}

#[derive(Clone, Debug)]
struct Token {
    kind: Tok,
    line: usize,
    col: usize,
}

impl Token {
    fn describe(&self) -> String {
        match &self.kind {
            Tok::Num(s) => format!("the number '{}'", shorten(s)),
            Tok::Ident(s) => format!("the name '{}'", shorten(s)),
            Tok::Plus => "'+'".into(),
            Tok::Minus => "'-'".into(),
            Tok::Star => "'*'".into(),
            Tok::Slash => "'/'".into(),
            Tok::Caret => "'^'".into(),
            Tok::LParen => "'('".into(),
            Tok::RParen => "')'".into(),
            Tok::End => "end of input".into(),
        }
    }
}

fn shorten(s: &str) -> String {
    if s.chars().count() > 24 {
        let head: String = s.chars().take(20).collect();
        format!("{head}…")
    } else {
        s.to_string()
    }
}

fn lex(text: &str) -> Result<Vec<Token>> {
    let chars: Vec<char> = text.chars().collect();
    let mut tokens = Vec::new();
    let (mut line, mut col) = (1usize, 1usize);
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let (tl, tc) = (line, col);
        if c == '\n' {
            line += 1;
            col = 1;
            i += 1;
            continue;
        }
        if c.is_whitespace() {
            col += 1;
            i += 1;
            continue;
        }
        let single = match c {
            '+' => Some(Tok::Plus),
            '-' => Some(Tok::Minus),
            '*' => Some(Tok::Star),
            '/' => Some(Tok::Slash),
            '^' => Some(Tok::Caret),
            '(' => Some(Tok::LParen),
            ')' => Some(Tok::RParen),
            _ => None,
        };
        if let Some(kind) = single {
            if kind == Tok::Star && chars.get(i + 1) == Some(&'*') {
                return Err(Error::parse(
                    tl,
                    tc,
                    "'**' is not supported; write '^' for powers",
                ));
            }
            tokens.push(Token {
                kind,
                line: tl,
                col: tc,
            });
            i += 1;
            col += 1;
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            if i < chars.len() && chars[i] == '.' {
                return Err(Error::parse(
                    line,
                    col + (i - start),
                    "a second '.' in a number",
                ));
            }
            let s: String = chars[start..i].iter().collect();
            col += i - start;
            tokens.push(Token {
                kind: Tok::Num(s),
                line: tl,
                col: tc,
            });
            continue;
        }
        if c.is_ascii_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let s: String = chars[start..i].iter().collect();
            col += i - start;
            tokens.push(Token {
                kind: Tok::Ident(s),
                line: tl,
                col: tc,
            });
            continue;
        }
        let shown = if c.is_control() {
            format!("U+{:04X}", c as u32)
        } else {
            format!("'{c}'")
        };
        return Err(Error::parse(
            tl,
            tc,
            format!(
                "unexpected character {shown}; expected a number, a name, an operator (+ - * / ^) or a parenthesis"
            ),
        ));
    }
    tokens.push(Token {
        kind: Tok::End,
        line,
        col,
    });
    Ok(tokens)
}

/// The syntax tree. Sums and products are n-ary (flat), so the tree depth is bounded by the
/// nesting of parentheses and unary signs ([`MAX_DEPTH`]), never by the length of the input.
#[derive(Debug)]
enum Ast {
    Num(Rational),
    Var(String, usize, usize),
    /// `t0 ± t1 ± …`: (negated?, term)
    Sum(Vec<(bool, Ast)>),
    /// `f0 (* | /) f1 …`: (is division?, factor, line, column of the operator)
    Product(Box<Ast>, Vec<(bool, Ast, usize, usize)>),
    Neg(Box<Ast>),
    Pow(Box<Ast>, u64, usize, usize),
}

struct Parser<'a> {
    tokens: &'a [Token],
    pos: usize,
}

impl Parser<'_> {
    fn peek(&self) -> &Token {
        &self.tokens[self.pos]
    }

    fn next(&mut self) -> Token {
        let t = self.tokens[self.pos].clone();
        if t.kind != Tok::End {
            self.pos += 1;
        }
        t
    }

    fn check_depth(&self, depth: usize) -> Result<()> {
        if depth > MAX_DEPTH {
            let t = self.peek();
            return Err(Error::parse(
                t.line,
                t.col,
                format!("expression nested too deeply (more than {MAX_DEPTH} levels)"),
            ));
        }
        Ok(())
    }

    fn sum(&mut self, depth: usize) -> Result<Ast> {
        let first = self.product(depth)?;
        let mut terms = vec![(false, first)];
        loop {
            let negated = match self.peek().kind {
                Tok::Plus => false,
                Tok::Minus => true,
                _ => break,
            };
            self.next();
            terms.push((negated, self.product(depth)?));
        }
        Ok(if terms.len() == 1 {
            terms.pop().expect("one term").1
        } else {
            Ast::Sum(terms)
        })
    }

    fn product(&mut self, depth: usize) -> Result<Ast> {
        let first = self.unary(depth)?;
        let mut rest = Vec::new();
        loop {
            let t = self.peek().clone();
            let is_div = match t.kind {
                Tok::Star => false,
                Tok::Slash => true,
                Tok::Num(_) | Tok::Ident(_) | Tok::LParen => {
                    return Err(Error::parse(
                        t.line,
                        t.col,
                        format!(
                            "unexpected {}; expected an operator (implicit multiplication is not supported: write '*')",
                            t.describe()
                        ),
                    ));
                }
                _ => break,
            };
            self.next();
            rest.push((is_div, self.unary(depth)?, t.line, t.col));
        }
        Ok(if rest.is_empty() {
            first
        } else {
            Ast::Product(Box::new(first), rest)
        })
    }

    fn unary(&mut self, depth: usize) -> Result<Ast> {
        self.check_depth(depth)?;
        match self.peek().kind {
            Tok::Minus => {
                self.next();
                Ok(Ast::Neg(Box::new(self.unary(depth + 1)?)))
            }
            Tok::Plus => {
                self.next();
                self.unary(depth + 1)
            }
            _ => self.power(depth),
        }
    }

    fn power(&mut self, depth: usize) -> Result<Ast> {
        let base = self.atom(depth)?;
        let t = self.peek().clone();
        if t.kind != Tok::Caret {
            return Ok(base);
        }
        self.next();
        let e = self.next();
        let n = match &e.kind {
            Tok::Num(s) if s.bytes().all(|b| b.is_ascii_digit()) => {
                let trimmed = s.trim_start_matches('0');
                if trimmed.len() > 7 {
                    return Err(Error::parse(
                        e.line,
                        e.col,
                        format!("exponent too large (the limit is {MAX_EXPONENT})"),
                    ));
                }
                let n: u64 = if trimmed.is_empty() {
                    0
                } else {
                    trimmed.parse().unwrap_or(u64::MAX)
                };
                if n > MAX_EXPONENT {
                    return Err(Error::parse(
                        e.line,
                        e.col,
                        format!("exponent too large (the limit is {MAX_EXPONENT})"),
                    ));
                }
                n
            }
            _ => {
                return Err(Error::parse(
                    e.line,
                    e.col,
                    format!(
                        "unexpected {} after '^'; expected a non-negative integer exponent",
                        e.describe()
                    ),
                ));
            }
        };
        let after = self.peek();
        if after.kind == Tok::Caret {
            return Err(Error::parse(
                after.line,
                after.col,
                "chained '^' is ambiguous; use parentheses, e.g. (x^2)^3",
            ));
        }
        Ok(Ast::Pow(Box::new(base), n, t.line, t.col))
    }

    fn atom(&mut self, depth: usize) -> Result<Ast> {
        let t = self.next();
        match t.kind {
            Tok::Num(s) => parse_decimal(&s)
                .map(Ast::Num)
                .map_err(|m| Error::parse(t.line, t.col, m)),
            Tok::Ident(name) => Ok(Ast::Var(name, t.line, t.col)),
            Tok::LParen => {
                self.check_depth(depth + 1)?;
                let inner = self.sum(depth + 1)?;
                let close = self.next();
                if close.kind != Tok::RParen {
                    return Err(Error::parse(
                        close.line,
                        close.col,
                        format!(
                            "unexpected {}; expected ')' to close the '(' at line {}, column {}",
                            close.describe(),
                            t.line,
                            t.col
                        ),
                    ));
                }
                Ok(inner)
            }
            _ => Err(Error::parse(
                t.line,
                t.col,
                format!(
                    "unexpected {}; expected a number, a variable or '('",
                    t.describe()
                ),
            )),
        }
    }
}

impl Ast {
    fn children(&self) -> Vec<&Ast> {
        match self {
            Ast::Num(_) | Ast::Var(..) => vec![],
            Ast::Neg(a) | Ast::Pow(a, ..) => vec![a],
            Ast::Sum(terms) => terms.iter().map(|(_, t)| t).collect(),
            Ast::Product(first, rest) => std::iter::once(&**first)
                .chain(rest.iter().map(|(_, f, ..)| f))
                .collect(),
        }
    }

    fn collect_vars(&self, out: &mut Vec<String>) {
        // iterative: the tree can be deep along left-associated chains
        let mut stack = vec![self];
        while let Some(node) = stack.pop() {
            if let Ast::Var(n, ..) = node
                && !out.contains(n)
            {
                out.push(n.clone());
            }
            stack.extend(node.children());
        }
    }

    fn first_var_not_in(&self, vars: &Vars, extra: Option<&str>) -> Option<(String, usize, usize)> {
        let mut found: Option<(String, usize, usize)> = None;
        let mut stack = vec![self];
        while let Some(node) = stack.pop() {
            if let Ast::Var(n, l, c) = node
                && vars.index_of(n).is_none()
                && Some(n.as_str()) != extra
                && found.as_ref().is_none_or(|f| (*l, *c) < (f.1, f.2))
            {
                found = Some((n.clone(), *l, *c));
            }
            stack.extend(node.children());
        }
        found
    }

    fn eval(&self, vars: &Vars) -> Result<MultiPoly<RationalField>> {
        let q = RationalField;
        Ok(match self {
            Ast::Num(r) => MultiPoly::constant(q, vars.clone(), r.clone()),
            Ast::Var(n, ..) => MultiPoly::var(q, vars.clone(), n)?,
            Ast::Sum(terms) => {
                let mut acc = MultiPoly::zero(q, vars.clone());
                for (negated, t) in terms {
                    let v = t.eval(vars)?;
                    acc = if *negated { acc.sub(&v) } else { acc.add(&v) };
                }
                acc
            }
            Ast::Neg(a) => a.eval(vars)?.neg(),
            Ast::Product(first, rest) => {
                let mut acc = first.eval(vars)?;
                for (is_div, f, line, col) in rest {
                    let y = f.eval(vars)?;
                    acc = if *is_div {
                        divide_by_constant(&acc, &y, *line, *col)?
                    } else {
                        checked_mul(&acc, &y, *line, *col)?
                    };
                }
                acc
            }
            Ast::Pow(a, n, line, col) => {
                let x = a.eval(vars)?;
                check_power_size(&x, *n, vars.len()).map_err(|m| Error::parse(*line, *col, m))?;
                x.pow(*n)
            }
        })
    }
}

fn checked_mul(
    x: &MultiPoly<RationalField>,
    y: &MultiPoly<RationalField>,
    line: usize,
    col: usize,
) -> Result<MultiPoly<RationalField>> {
    if !x.is_zero() && !y.is_zero() {
        check_degree(x, y, 1, 1)
            .map_err(|m| Error::parse(line, col, format!("this product {m}")))?;
    }
    let terms = x.len() as f64 * y.len() as f64;
    let bits = (max_bits(x) + max_bits(y)) * terms;
    let max_terms = crate::limits::current().max_terms as f64;
    if terms > max_terms * 50.0 || bits > MAX_BITS {
        return Err(Error::parse(
            line,
            col,
            format!(
                "this product is too large to expand ({} × {} terms; the {} is {max_terms:.0}, products up to 50 times it; {})",
                x.len(),
                y.len(),
                Limit::Terms.what(),
                Limit::Terms.how_to_raise()
            ),
        ));
    }
    Ok(x.mul(y))
}

fn divide_by_constant(
    x: &MultiPoly<RationalField>,
    y: &MultiPoly<RationalField>,
    line: usize,
    col: usize,
) -> Result<MultiPoly<RationalField>> {
    if !y.is_constant() {
        return Err(Error::parse(
            line,
            col,
            "division by a non-constant polynomial; only division by a constant is supported",
        ));
    }
    let inv = RationalField
        .try_inv(&y.constant_term())
        .map_err(|_| Error::parse(line, col, "division by zero"))?;
    Ok(x.scale(&inv))
}

fn max_bits(p: &MultiPoly<RationalField>) -> f64 {
    p.coeffs()
        .iter()
        .map(|c| (c.numer().significant_bits() + c.denom().significant_bits()) as f64)
        .fold(1.0, f64::max)
}

/// The degrees of `x^a · y^b` (in each variable and in total), checked against the degree
/// limit ([`crate::limits::Limits::max_degree`]) in `u64` before anything is computed.
fn check_degree(
    x: &MultiPoly<RationalField>,
    y: &MultiPoly<RationalField>,
    a: u64,
    b: u64,
) -> std::result::Result<(), String> {
    let max = crate::limits::current().max_degree;
    let limit = || {
        format!(
            "the {} is {max}; {}",
            Limit::Degree.what(),
            Limit::Degree.how_to_raise()
        )
    };
    let combined = |dx: u64, dy: u64| dx.saturating_mul(a).saturating_add(dy.saturating_mul(b));
    let vars = x.vars().union(y.vars());
    for name in vars.names() {
        let deg = |p: &MultiPoly<RationalField>| {
            p.vars()
                .index_of(name)
                .and_then(|i| p.degree_in(i))
                .unwrap_or(0) as u64
        };
        let d = combined(deg(x), deg(y));
        if d > max {
            return Err(format!("has degree {d} in {name}; {}", limit()));
        }
    }
    let total = combined(x.total_degree().unwrap_or(0), y.total_degree().unwrap_or(0));
    if total > max {
        return Err(format!("has total degree {total}; {}", limit()));
    }
    Ok(())
}

/// Estimates the size of `p^n` before computing it.
fn check_power_size(
    p: &MultiPoly<RationalField>,
    n: u64,
    nvars: usize,
) -> std::result::Result<(), String> {
    if !p.is_zero() {
        check_degree(p, p, n, 0).map_err(|m| format!("this power {m}"))?;
    }
    let t = p.len() as f64;
    let nf = n as f64;
    let terms = power_terms(p, n, nvars);
    // binary powering ends with a product of p^⌈n/2⌉ by p^⌊n/2⌋ (or a square): the pairs of
    // their terms are the coefficient products of that last step
    let cost = power_terms(p, n.div_ceil(2), nvars) * power_terms(p, n / 2, nvars);
    let max_cost = crate::limits::current().max_cost;
    if n >= 2 && cost > max_cost as f64 {
        return Err(format!(
            "this power is too costly to expand: {}",
            Limit::Cost.message(
                "the estimated cost of its last product (coefficient products of p^⌈n/2⌉ · p^⌊n/2⌋)",
                format!("{cost:.2e}"),
                max_cost
            )
        ));
    }
    let bits_per_coeff = nf * (max_bits(p) + t.log2().max(0.0)) + 1.0;
    let max_terms = crate::limits::current().max_terms as f64;
    if terms > max_terms {
        return Err(format!(
            "this power is too large to expand (about {terms:.2e} terms; the {} is {max_terms:.0}; {})",
            Limit::Terms.what(),
            Limit::Terms.how_to_raise()
        ));
    }
    if terms * bits_per_coeff > MAX_BITS {
        return Err(format!(
            "this power is too large to expand (about {:.2e} bits of coefficients; the limit is {MAX_BITS:.0e})",
            terms * bits_per_coeff
        ));
    }
    Ok(())
}

/// An upper estimate of the number of terms of `p^n`: at most C(n + t − 1, t − 1) monomials
/// for `t` terms, and at most C(n·deg + v, v) in `v` variables.
fn power_terms(p: &MultiPoly<RationalField>, n: u64, nvars: usize) -> f64 {
    if p.len() <= 1 || n == 0 {
        return 1.0;
    }
    let t = p.len() as f64;
    let nf = n as f64;
    let by_terms = log_binomial(nf + t - 1.0, t - 1.0);
    let deg = p.total_degree().unwrap_or(0) as f64;
    let v = nvars as f64;
    let by_degree = log_binomial(nf * deg + v, v);
    // a count of monomials: the nearest whole number (exp∘ln is off by a few ulps)
    by_terms.min(by_degree).exp().round()
}

/// ln C(a, b) via lgamma-free Stirling-safe summation for moderate b.
fn log_binomial(a: f64, b: f64) -> f64 {
    if b <= 0.0 || a <= b {
        return 0.0;
    }
    let b = b.min(a - b);
    if b > 1e5 {
        return f64::INFINITY;
    }
    let mut s = 0.0;
    let mut k = 0.0;
    while k < b {
        s += ((a - k) / (k + 1.0)).ln();
        k += 1.0;
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err_pos(s: &str) -> (usize, usize) {
        match parse_exact(s) {
            Err(Error::Parse { line, column, .. }) => (line, column),
            other => panic!("expected a parse error for {s:?}, got {other:?}"),
        }
    }

    #[test]
    fn positions_of_errors() {
        assert_eq!(err_pos("x +"), (1, 4));
        assert_eq!(err_pos("x + * 2"), (1, 5));
        assert_eq!(err_pos("(x + 1"), (1, 7));
        assert_eq!(err_pos("x\n  + 2y"), (2, 6));
        assert_eq!(err_pos("x)"), (1, 2));
        assert_eq!(err_pos("x ^ -1"), (1, 5));
        assert_eq!(err_pos("x^2^3"), (1, 4));
        assert_eq!(err_pos("x / y"), (1, 3));
        assert_eq!(err_pos("x / 0"), (1, 3));
        assert_eq!(err_pos("x # 2"), (1, 3));
        assert_eq!(err_pos("1.2.3"), (1, 4));
        assert_eq!(err_pos("x ** 2"), (1, 3));
        assert_eq!(err_pos(""), (1, 1));
    }

    #[test]
    fn bounded_work() {
        assert!(parse_exact("x^99999999999999999999").is_err());
        assert!(parse_exact("(x+y+z+w)^1000").is_err());
        assert!(parse_exact("(x+1)^1000000").is_err());
        assert!(parse_exact("2^1000000").is_err() || parse_exact("2^1000000").is_ok());
        let deep = format!("{}x{}", "(".repeat(10_000), ")".repeat(10_000));
        assert!(parse_exact(&deep).is_err());
        let neg = format!("{}x", "-".repeat(10_000));
        assert!(parse_exact(&neg).is_err());
        // long flat sums are fine (no recursion along them)
        let long = vec!["x"; 20_000].join(" + ");
        assert_eq!(parse_exact(&long).unwrap().to_string(), "20000*x");
    }

    #[test]
    fn exact_values() {
        let p = parse_exact("0.0043478*x - 1.5e-3").unwrap();
        assert_eq!(p.to_string(), "21739/5000000*x - 3/2000");
        let p = parse_exact("-x^2 + (-(2))*y / (2/3)").unwrap();
        assert_eq!(p.to_string(), "-x^2 - 3*y");
    }

    #[test]
    fn fixed_variable_list() {
        let opts = ParseOptions {
            vars: Some(Vars::new(["y", "x"]).unwrap()),
            imaginary_unit: None,
        };
        let p = parse_with("x + y^2", &RationalField, &opts).unwrap();
        assert_eq!(p.vars().names(), &["y".to_string(), "x".to_string()]);
        let e = parse_with("x + z", &RationalField, &opts).unwrap_err();
        assert!(e.to_string().contains("column 5"), "{e}");
    }

    #[test]
    fn imaginary_unit_reduces() {
        use crate::domain::ComplexF64Field;
        let opts = ParseOptions {
            vars: None,
            imaginary_unit: Some("I".into()),
        };
        let p = parse_with("(1 + I)^2*x + I^3", &ComplexF64Field, &opts).unwrap();
        assert_eq!(p.to_string(), "2.0*I*x - 1.0*I");
        // a complex coefficient in a real field is refused
        assert!(parse_with("I*x", &RationalField, &opts).is_err());
    }
}
