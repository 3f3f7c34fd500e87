#!/usr/bin/env python3
"""Fit the polynomial coefficients of orient's fast trigonometry and slerp code.

Every table is a Chebyshev interpolant: f is interpolated at the n + 1 Chebyshev nodes of
the first kind of the polynomial's variable v on the whole interval [0, B],

    t_k = cos((2k + 1) pi / (2N)),  v_k = B/2 (1 + t_k)  (or B/2 + B/2 t_k),  N = n + 1,

its Chebyshev coefficients a_j = (2/N) sum_k f(v_k) cos(j (2k + 1) pi / (2N)) (a_0 halved)
are converted to powers of t (T_j by the recurrence T_j = 2t T_(j-1) - T_(j-2)) and then
to powers of v (t = 2v/B - 1, expanded by the binomial theorem), and each coefficient is
rounded to nearest in the type that stores it.

Two working precisions:
  * "long double": the tables of trig.hpp and slerp_fast's (interpolate.hpp), which were
    computed in x87 long double. The script repeats that computation operation for
    operation: + - * / rounded to a 64-bit significand (mpmath at prec 64, which rounds
    like the x87 does), and sqrtl, sinl, cosl, tanl, atanl, acosl and powl taken from the C
    library through ctypes (glibc's atanl and powl are not correctly rounded, and the
    degree-11 fit in long double amplifies a one-ulp change of one value into thousands
    of ulps of its leading double coefficient). Without an x87 long double C library the
    script uses correctly rounded functions instead (--libm mpmath); with those the float
    and double tables come out the same, and one long double coefficient each of
    slerp_fast's s and r differs by an ulp.
  * "high precision" (256 bits): the tables of detail/batch_slerp.hpp, and sinc_q's.

Error bounds: the polynomial with the coefficients as rounded to the type is evaluated
exactly (fixed point with 2^-192 resolution, no rounding of the evaluation) against f at
100,001 equally spaced points of the function's argument (endpoints included); every
local maximum of |error| on that grid is then refined by golden-section search at 192 bits.

Usage:
  fit_coefficients.py            fit, print every table and its error bound
  fit_coefficients.py --write    also write include/orient/detail/coefficients.hpp
  fit_coefficients.py --check    exit 1 if that file differs from what --write would write
  fit_coefficients.py --compare  also compare with the coefficients written in detail/trig.hpp,
                                 detail/batch_slerp.hpp and interpolate.hpp, and bound those
Options: --points N (grid size, default 100000), --libm {auto,c,mpmath}.
"""

import argparse
import ctypes
import ctypes.util
import difflib
import os
import platform
import re
import sys
import time
from decimal import Decimal, localcontext, ROUND_HALF_EVEN

import mpmath as mp
from mpmath import mpf

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEADER = os.path.join(ROOT, "include", "orient", "detail", "coefficients.hpp")
HIGH_PREC = 256
EVAL_PREC = 192  # bits of the error evaluation (fixed point and golden-section search)

# ---------------------------------------------------------------------------------------
# Rounding to a type
# ---------------------------------------------------------------------------------------

SIG_BITS = {"float": 24, "double": 53, "long double": 64}


def round_to(v, bits):
    """v rounded to nearest (ties to even) with a `bits`-bit significand (no range limits:
    every coefficient here is a normal number of every type)."""
    with mp.workprec(max(mp.mp.prec, bits) + 8):
        v = mpf(v)
    return mp.mpf(v, prec=bits, rounding="n") if v != 0 else mpf(0)


def ulp(v, bits):
    m, e = mp.frexp(v)  # v = m 2^e, 1/2 <= |m| < 1
    return mp.ldexp(1, e - bits)


# ---------------------------------------------------------------------------------------
# Arithmetic contexts of the fit
# ---------------------------------------------------------------------------------------


class HighPrecision:
    name = "high precision (256 bits)"
    prec = HIGH_PREC
    pi = staticmethod(lambda: +mp.pi)
    sqrt = staticmethod(mp.sqrt)
    sin = staticmethod(mp.sin)
    cos = staticmethod(mp.cos)
    tan = staticmethod(mp.tan)
    atan = staticmethod(mp.atan)
    acos = staticmethod(mp.acos)
    pow = staticmethod(mp.power)


class _LD(ctypes.c_longdouble):
    """A subclass, so that ctypes hands back the 80 bits instead of a Python float."""


def _ld_from_mpf(v):
    s, man, exp, bc = mpf(v)._mpf_
    if man == 0:
        raw = bytes(10)
    else:
        assert bc <= 64
        man <<= 64 - bc
        e = exp - (64 - bc) + 63 + 16383
        raw = man.to_bytes(8, "little") + ((s << 15) | e).to_bytes(2, "little")
    x = _LD()
    ctypes.memmove(ctypes.addressof(x), raw, 10)
    return x


def _mpf_from_ld(x):
    raw = ctypes.string_at(ctypes.addressof(x), 10)
    man = int.from_bytes(raw[:8], "little")
    se = int.from_bytes(raw[8:], "little")
    if man == 0:
        return mpf(0)
    v = mp.ldexp(mpf(man), (se & 0x7FFF) - 16383 - 63)
    return -v if se >> 15 else v


def _x87_libm():
    """The C library's long double functions, if long double is the x87 80-bit format."""
    if platform.machine().lower() not in ("x86_64", "amd64", "i386", "i686"):
        return None
    if ctypes.sizeof(ctypes.c_longdouble) < 10:
        return None
    name = ctypes.util.find_library("m")
    if not name:
        return None
    try:
        libm = ctypes.CDLL(name)
        for fn in ("sqrtl", "sinl", "cosl", "tanl", "atanl", "acosl"):
            getattr(libm, fn).restype = _LD
            getattr(libm, fn).argtypes = [_LD]
        libm.powl.restype = _LD
        libm.powl.argtypes = [_LD, _LD]
        with mp.workprec(64):
            ok = _mpf_from_ld(libm.sqrtl(_ld_from_mpf(mpf(2)))) == mp.sqrt(2)
        return libm if ok else None
    except (OSError, AttributeError):
        return None


class LongDouble:
    """x87 long double: 64-bit significand, functions from the C library when possible."""

    prec = 64

    def __init__(self, choice):
        libm = _x87_libm() if choice in ("auto", "c") else None
        if choice == "c" and libm is None:
            sys.exit("fit_coefficients.py: no x87 long double C library found (--libm c)")
        self.libm = libm
        if libm is None:
            self.name = "long double (64-bit significand, correctly rounded functions)"
            self.sqrt, self.sin, self.cos = mp.sqrt, mp.sin, mp.cos
            self.tan, self.atan, self.acos, self.pow = mp.tan, mp.atan, mp.acos, mp.power
        else:
            self.name = "long double (64-bit significand, C library functions)"

            def wrap(fn):
                return lambda *a: _mpf_from_ld(fn(*[_ld_from_mpf(x) for x in a]))

            self.sqrt, self.sin, self.cos = wrap(libm.sqrtl), wrap(libm.sinl), wrap(libm.cosl)
            self.tan, self.atan = wrap(libm.tanl), wrap(libm.atanl)
            self.acos, self.pow = wrap(libm.acosl), wrap(libm.powl)

    @staticmethod
    def pi():
        return +mp.pi  # the long double literal of pi: pi rounded to 64 bits


# ---------------------------------------------------------------------------------------
# The functions, in the fit's arithmetic (v: the polynomial's variable)
# ---------------------------------------------------------------------------------------


def fit_atan(m, v):  # atan(r)/r, v = r^2
    if v == 0:
        return mpf(1)
    r = m.sqrt(v)
    return m.atan(r) / r


def fit_sinc(m, v):  # sin(x)/x, v = x^2
    if v == 0:
        return mpf(1)
    x = m.sqrt(v)
    return m.sin(x) / x


def fit_cos(m, v):  # cos x, v = x^2
    return m.cos(m.sqrt(v))


def fit_x_over_sin(m, v):  # x/sin x, v = x^2
    if v == 0:
        return mpf(1)
    x = m.sqrt(v)
    return x / m.sin(x)


def fit_acos_sq(m, y):  # acos(1 - y)^2/y
    if y == 0:
        return mpf(2)
    a = m.acos(1 - y)
    return a * a / y


def fit_sinc_q(m, v):  # (sin(x)/x - 1)/x^2, v = x^2
    if v == 0:
        return mpf(-1) / 6
    x = m.sqrt(v)
    return (m.sin(x) / x - 1) / v


# The interval ends B, in the fit's arithmetic (as the original long double code wrote them).
def b_tan_pi_8_sq(m):
    t = m.tan(m.pi() / 8)
    return t * t


def b_pi_4_sq(m):
    p = m.pi() / 4
    return p * p


def b_pi_2_sq(m):
    p = m.pi() / 2
    return p * p


def b_one(m):
    return mpf(1)


def chebyshev_fit(m, f, interval, n, nodes):
    """Coefficients c[0] + c[1] v + ... + c[n] v^n (lowest first) of the interpolant of f at
    the first-kind Chebyshev nodes on [0, B], computed in m's arithmetic, in the order of
    operations of the original C++ program."""
    with mp.workprec(m.prec):
        pi = m.pi()
        B = interval(m)
        N = n + 1
        t = [m.cos(pi * (2 * k + 1) / (2 * N)) for k in range(N)]
        if nodes == "scaled":
            fv = [f(m, B / 2 * (1 + tk)) for tk in t]
        else:  # "shifted"
            fv = [f(m, B / 2 + B / 2 * tk) for tk in t]
        a = []
        for j in range(N):
            s = mpf(0)
            for k in range(N):
                s += fv[k] * m.cos(pi * j * (2 * k + 1) / (2 * N))
            a.append(2 * s / N)
        a[0] /= 2
        # powers of t
        t0 = [1] + [0] * (N - 1)
        t1 = [0, 1] + [0] * (N - 2)
        pt = [mpf(0)] * N
        for i in range(N):
            pt[i] += a[0] * t0[i]
        for i in range(N):
            pt[i] += a[1] * t1[i]
        for j in range(2, N):
            t2 = [-t0[i] for i in range(N)]
            for i in range(1, N):
                t2[i] += 2 * t1[i - 1]
            for i in range(N):
                pt[i] += a[j] * t2[i]
            t0, t1 = t1, t2
        # powers of v: t = 2v/B - 1
        p = [mpf(0)] * N
        for i in range(N):
            binom = 1
            for k in range(i + 1):
                p[k] += pt[i] * binom * m.pow(2 / B, k) * (-1 if (i - k) & 1 else 1)
                binom = binom * (i - k) // (k + 1)
        return p


# ---------------------------------------------------------------------------------------
# The functions for the error bound (argument x; high precision), and the grids
# ---------------------------------------------------------------------------------------


def _lim(fn, at0):
    return lambda x: at0 if x == 0 else fn(x)


GRIDS = {
    # name: (description, argument upper end, f(x), polynomial variable from x)
    "atan": ("atan(r)/r, r in [0, tan(pi/8)], variable r^2", lambda: mp.tan(mp.pi / 8),
             _lim(lambda r: mp.atan(r) / r, mpf(1)), lambda x: x * x),
    "sin": ("sin(x)/x, x in [0, pi/4], variable x^2", lambda: mp.pi / 4,
            _lim(lambda x: mp.sin(x) / x, mpf(1)), lambda x: x * x),
    "cos": ("cos x, x in [0, pi/4], variable x^2", lambda: mp.pi / 4, mp.cos, lambda x: x * x),
    "sinc": ("sin(x)/x, x in [0, pi/2], variable x^2", lambda: mp.pi / 2,
             _lim(lambda x: mp.sin(x) / x, mpf(1)), lambda x: x * x),
    "x_over_sin": ("x/sin x, x in [0, pi/2], variable x^2", lambda: mp.pi / 2,
                   _lim(lambda x: x / mp.sin(x), mpf(1)), lambda x: x * x),
    "acos_sq": ("acos(1 - y)^2/y, y in [0, 1], variable y", lambda: mpf(1),
                _lim(lambda y: mp.acos(1 - y) ** 2 / y, mpf(2)), lambda y: y),
}


class Grid:
    """f and the polynomial's variable at points + 1 equally spaced points, in fixed point."""

    def __init__(self, key, points):
        self.key = key
        _, hi, self.f, self.var = GRIDS[key]
        with mp.workprec(EVAL_PREC + 32):
            self.hi = hi()
            scale = mp.ldexp(1, EVAL_PREC)
            self.xs, self.V, self.F = [], [], []
            for i in range(points + 1):
                x = self.hi * i / points
                self.xs.append(x)
                self.V.append(int(mp.nint(self.var(x) * scale)))
                self.F.append(int(mp.nint(self.f(x) * scale)))


def _fixed(c):
    return int(mp.nint(mp.ldexp(c, EVAL_PREC)))


def scan_errors(grid, coeffs_low_first, kind, one_plus_v):
    """|error| at every grid point (floats), the polynomial evaluated in fixed point."""
    C = [_fixed(c) for c in coeffs_low_first[::-1]]
    out = []
    for V, F in zip(grid.V, grid.F):
        r = C[0]
        for c in C[1:]:
            r = ((r * V) >> EVAL_PREC) + c
        if one_plus_v:
            r = (1 << EVAL_PREC) + ((r * V) >> EVAL_PREC)
        d = r - F
        out.append(abs(d / F) if kind == "rel" else abs(d) / 2.0 ** EVAL_PREC)
    return out


def error_at(grid, coeffs_low_first, kind, one_plus_v, x):
    v = grid.var(x)
    p = mp.polyval(coeffs_low_first[::-1], v)
    if one_plus_v:
        p = 1 + v * p
    f = grid.f(x)
    return abs(p / f - 1) if kind == "rel" else abs(p - f)


def max_error(grid, coeffs_low_first, kind, one_plus_v=False):
    """max |error| over [0, grid.hi]: the grid, then around each local maximum of the grid
    (the ends included) golden-section search between the neighbouring points."""
    e = scan_errors(grid, coeffs_low_first, kind, one_plus_v)
    n = len(e) - 1
    best = max(e)
    with mp.workprec(EVAL_PREC):
        cs = [mpf(c) for c in coeffs_low_first]

        def err(x):
            return error_at(grid, cs, kind, one_plus_v, x)

        g = (mp.sqrt(5) - 1) / 2
        for i in range(n + 1):
            if (i > 0 and e[i] < e[i - 1]) or (i < n and e[i] < e[i + 1]):
                continue
            a, b = grid.xs[max(i - 1, 0)], grid.xs[min(i + 1, n)]
            c, d = b - g * (b - a), a + g * (b - a)
            fc, fd = err(c), err(d)
            for _ in range(48):
                if fc > fd:
                    b, d, fd = d, c, fc
                    c = b - g * (b - a)
                    fc = err(c)
                else:
                    a, c, fc = c, d, fd
                    d = a + g * (b - a)
                    fd = err(d)
            best = max(best, float(fc), float(fd), float(err(grid.xs[i])))
    return best


# ---------------------------------------------------------------------------------------
# The tables
# ---------------------------------------------------------------------------------------


class Table:
    def __init__(self, struct, type_, member, grid, fit_f, interval, n, fit, nodes, kind,
                 stated, source, order="high_first", one_plus_v=False, value_type=None,
                 constraints=()):
        self.struct, self.type, self.member = struct, type_, member
        self.grid, self.fit_f, self.interval, self.n = grid, fit_f, interval, n
        self.fit, self.nodes, self.kind, self.stated = fit, nodes, kind, stated
        self.source, self.order, self.one_plus_v = source, order, one_plus_v
        self.value_type = value_type or type_  # the C++ type of the stored values
        self.constraints = constraints

    @property
    def label(self):
        return "%s<%s>::%s" % (self.struct, self.type, self.member)

    def describe(self):
        f = GRIDS[self.grid][0]
        if self.one_plus_v:
            f = "Q = (sin(x)/x - 1)/x^2, x in [0, pi/2], variable x^2 (error: of 1 + x^2 Q)"
        cons = {"last_is_one": "constant term rounds to 1",
                "u_excess": "u coefficient = -1/2 + cos_u_excess"}
        return "%s; degree %d; %s; %s fit, nodes %s; %s error%s" % (
            f, self.n, "highest power first" if self.order == "high_first" else
            "lowest power first", "long double" if self.fit == "ld" else "256-bit",
            "B/2 (1 + t_k)" if self.nodes == "scaled" else "B/2 + B/2 t_k",
            "relative" if self.kind == "rel" else "absolute",
            "".join("; " + cons[c] for c in self.constraints))


def make_tables():
    T = []
    # trig.hpp: long double fits, nodes B/2 (1 + t).
    for ty, (na, ns, nc), st in (("float", (5, 3, 4), (1.4e-9, 6.8e-9, 4.1e-9)),
                                 ("double", (11, 6, 7), (5.7e-18, 6.8e-18, 5.2e-17))):
        T.append(Table("atan_poly", ty, "c", "atan", fit_atan, b_tan_pi_8_sq, na, "ld", "scaled",
                       "rel", st[0], ("detail/trig.hpp", "trig_poly<%s>" % ty, "atan_c")))
        T.append(Table("sin_poly", ty, "c", "sin", fit_sinc, b_pi_4_sq, ns, "ld", "scaled", "rel",
                       st[1], ("detail/trig.hpp", "trig_poly<%s>" % ty, "sin_c"),
                       constraints=("last_is_one",)))
        T.append(Table("cos_poly", ty, "c", "cos", fit_cos, b_pi_4_sq, nc, "ld", "scaled", "rel",
                       st[2], ("detail/trig.hpp", "trig_poly<%s>" % ty, "cos_c"),
                       constraints=("last_is_one",) + (("u_excess",) if ty == "double" else ())))
    # detail/batch_slerp.hpp: high-precision fits.
    for ty, (na, ns), st in (("float", (5, 4), (1.3e-9, 9.0e-9)),
                             ("double", (11, 8), (4.2e-18, 1.6e-17))):
        if ty == "double":  # float's fit rounds to atan_poly<float>'s values: one table
            T.append(Table("batch_atan_poly", ty, "c", "atan", fit_atan, b_tan_pi_8_sq, na, "high",
                           "scaled", "abs", st[0], ("detail/batch_slerp.hpp", "poly<%s>" % ty, "atan_c")))
        T.append(Table("sinc_poly", ty, "c", "sinc", fit_sinc, b_pi_2_sq, ns, "high", "scaled",
                       "abs", st[1], ("detail/batch_slerp.hpp", "poly<%s>" % ty, "sinc_c")))
    # interpolate.hpp, slerp_fast_table: long double fits, nodes B/2 + B/2 t, lowest first.
    # long double holds the double table's fits unrounded, as slerp_fast_table<long double>.
    for ty, (ng, ns, nr), st in (("float", (6, 4, 3), (3.4e-7, 6.7e-9, 1.1e-4)),
                                 ("double", (9, 6, 7), (1.0e-9, 7.8e-14, 2.8e-9)),
                                 ("long double", (9, 6, 7), (None, None, None))):
        sfx = {"float": "_f", "double": "_d", "long double": "_d"}[ty]
        for member, grid, f, iv, n, s in (("g", "acos_sq", fit_acos_sq, b_one, ng, st[0]),
                                          ("s", "sinc", fit_sinc, b_pi_2_sq, ns, st[1]),
                                          ("r", "x_over_sin", fit_x_over_sin, b_pi_2_sq, nr, st[2])):
            T.append(Table("slerp_fast_poly", ty, member, grid, f, iv, n, "ld", "shifted", "rel",
                           s, ("interpolate.hpp", "slerp_fast_table", member + sfx),
                           order="low_first"))
    # interpolate.hpp, sinc_q: high-precision fits of Q; both kernels evaluate it in double.
    for ff, n, st in ((True, 4, 1.1e-10), (False, 7, 8.7e-17)):
        T.append(Table("sinc_q_poly", "true" if ff else "false", "c", "sinc", fit_sinc_q,
                       b_pi_2_sq, n, "high", "scaled", "rel", st,
                       ("interpolate.hpp", "sinc_q", "float" if ff else "double"),
                       one_plus_v=True, value_type="double"))
    return T


# ---------------------------------------------------------------------------------------
# Decimal literals that round back to the stored bits
# ---------------------------------------------------------------------------------------


def _decimal(v, digits):
    """v (an mpf, used as it is: no rounding to the working precision) to `digits` digits."""
    s, man, exp, bc = v._mpf_
    with localcontext() as ctx:
        ctx.prec = 400
        d = Decimal(man) * (Decimal(2) ** exp)
        if s:
            d = -d
        ctx.prec = digits
        ctx.rounding = ROUND_HALF_EVEN
        return +d


def literal(v, type_):
    """A decimal literal of v (a value of type_) that the compiler rounds back to v: the
    shortest one for float and double; for long double 22 significant digits, as
    interpolate.hpp writes them (exact for the x87 format)."""
    bits = SIG_BITS[type_]
    suffix = {"float": "f", "double": "", "long double": "L"}[type_]
    if type_ == "long double":
        d = _decimal(v, 22)
        with mp.workprec(400):
            assert round_to(mpf(str(d)), bits) == v
        return format_decimal(d, fixed_range=False) + suffix
    for digits in range(1, 30):
        d = _decimal(v, digits)
        with mp.workprec(400):
            if round_to(mpf(str(d)), bits) == v:
                return format_decimal(d) + suffix
    raise AssertionError(v)


def format_decimal(d, fixed_range=True):
    """d in positional notation when 1e-5 <= |d| < 1e3 (and fixed_range), else as d.ddde-XX;
    trailing zeros of the significand dropped unless not fixed_range."""
    sign, digs, exp = d.as_tuple()
    digs = "".join(map(str, digs))
    e10 = exp + len(digs) - 1  # the power of ten of the first digit
    if fixed_range:
        digs = digs.rstrip("0") or "0"
    if fixed_range and -5 <= e10 < 3:
        if e10 < 0:
            body = "0." + "0" * (-e10 - 1) + digs
        else:
            ip = digs[:e10 + 1].ljust(e10 + 1, "0")
            body = ip + "." + (digs[e10 + 1:] or "0")
    else:
        body = digs[0] + "." + (digs[1:] or "0") + "e%s%02d" % ("-" if e10 < 0 else "+", abs(e10))
    return ("-" if sign else "") + body


# ---------------------------------------------------------------------------------------
# Fitting and bounding every table
# ---------------------------------------------------------------------------------------


def run_fits(tables, libm_choice, points, log):
    ld = LongDouble(libm_choice)
    hp = HighPrecision()
    log("long double fits: %s" % ld.name)
    cache = {}
    for t in tables:
        key = (t.fit_f, t.interval, t.n, t.fit, t.nodes)
        if key not in cache:
            cache[key] = chebyshev_fit(ld if t.fit == "ld" else hp, t.fit_f, t.interval, t.n,
                                       t.nodes)
        t.fitted = cache[key]  # lowest first, unrounded (64-bit values for "ld")
        t.values = [round_to(c, SIG_BITS[t.value_type]) for c in t.fitted]
        check_constraints(t)
    grids = {}
    for t in tables:
        if t.grid not in grids:
            grids[t.grid] = Grid(t.grid, points)
        t.bound = max_error(grids[t.grid], t.values, t.kind, t.one_plus_v)
    return grids


def check_constraints(t):
    if "last_is_one" in t.constraints:
        assert t.values[0] == 1, "%s: the constant term does not round to 1" % t.label
    if "u_excess" in t.constraints:
        # The u coefficient is -1/2 + excess; the excess is kept to 5 significant digits.
        exact = t.fitted[1] + mpf(1) / 2  # exact in long double
        t.excess_exact = exact
        t.excess = round_to(mpf(mp.nstr(exact, 5)), 53)
        assert round_to(mpf(-0.5) + t.excess, 53) == t.values[1], t.label


# ---------------------------------------------------------------------------------------
# The header
# ---------------------------------------------------------------------------------------


def bound_text(x):
    """x rounded up to 2 significant digits."""
    e = mp.floor(mp.log10(x)) if x > 0 else 0
    m = mp.ceil(mpf(x) / mp.power(10, e - 1))
    if m >= 100:
        m, e = m / 10, e + 1
    return "%.1fe%d" % (float(m) / 10, int(e))


def array_lines(t, name):
    vals = t.values if t.order == "low_first" else t.values[::-1]
    lits = [literal(v, t.value_type) for v in vals]
    if t.struct == "cos_poly" and "u_excess" in t.constraints:
        lits[-2] = "-0.5 + cos_u_excess"
    head = "  static constexpr %s %s[%d] = {" % (t.value_type, name, len(lits))
    lines, cur = [], head
    for i, s in enumerate(lits):
        piece = s + ("," if i + 1 < len(lits) else "};")
        if len(cur) + 1 + len(piece) > 96:
            lines.append(cur.rstrip())
            cur = "      " + piece
        else:
            cur += ("" if cur.endswith("{") else " ") + piece
    lines.append(cur)
    return lines


def fit_desc(t):
    return "long double" if t.fit == "ld" else "256-bit"


def kind_text(t):
    return "relative" if t.kind == "rel" else "absolute"


def generate_header(tables, points):
    by = {}
    for t in tables:
        by.setdefault((t.struct, t.type), []).append(t)
    out = []
    w = out.append
    w("#pragma once")
    w("/// Polynomial coefficients of the fast atan2, sin/cos and slerp code. Generated by")
    w("/// bench/fit_coefficients.py (python3 bench/fit_coefficients.py --write): do not edit by hand.")
    w("///")
    w("/// Every table is the Chebyshev interpolant of its function at the n + 1 Chebyshev nodes of")
    w("/// the first kind of its variable v on the whole interval [0, B], computed as Chebyshev")
    w("/// coefficients (a discrete cosine sum) converted to powers of v, each then rounded to nearest")
    w("/// in the type. atan_poly, sin_poly, cos_poly and slerp_fast_poly were computed in x87 long")
    w("/// double arithmetic (the script repeats that computation, C library functions included);")
    w("/// batch_atan_poly, sinc_poly and sinc_q_poly at 256 bits. The nodes are v_k = B/2 (1 + t_k)")
    w("/// (slerp_fast_poly: B/2 + B/2 t_k), t_k = cos((2k + 1) pi / (2n + 2)); the long double fits")
    w("/// take B and the nodes as rounded in long double, B = tanl(pi/8)^2, (pi/4)^2, (pi/2)^2 or 1.")
    w("/// Bounds: the largest error of each polynomial with its coefficients as stored here, evaluated")
    w("/// exactly (no rounding in the evaluation), over %s equally spaced points of the argument plus" %
      format(points + 1, ","))
    w("/// every local maximum of the error, refined; each bound is rounded up to two digits.")
    w("")
    w("namespace orient {")
    w("namespace detail {")

    def section(struct, doc, types):
        w("")
        for line in doc:
            w("/// " + line if line else "///")
        if struct == "sinc_q_poly":
            w("template <bool for_float>")
        else:
            w("template <class T>")
        w("struct %s;" % struct)
        for ty in types:
            ts = by[(struct, ty)]
            w("template <>")
            w("struct %s<%s> {" % (struct, ty))
            for t in ts:
                w("  // %s%s fit, degree %d: %s error <= %s" % (
                    (t.member + ": ") if struct == "slerp_fast_poly" else "",
                    fit_desc(t), t.n, kind_text(t), bound_text(t.bound)))
                if "u_excess" in t.constraints:
                    k = t.excess_exact * mp.ldexp(1, 64)
                    assert k == int(k)
                    w("  // The fit's u coefficient is -1/2 - %s (exactly -1/2 - %d * 2^-64); cos_u_excess" %
                      (mp.nstr(-t.excess_exact, 7), -int(k)))
                    w("  // holds the excess to 5 digits; c[%d] is -1/2 + cos_u_excess rounded to double," %
                      (t.n - 1))
                    w("  // -1/2 - %s." % mp.nstr(-(t.values[1] + mpf(1) / 2), 3))
                    w("  static constexpr double cos_u_excess = %s;" % format_decimal(
                        _decimal(t.excess, 5)))
                for line in array_lines(t, t.member):
                    w(line)
            w("};")

    section("atan_poly", [
        "atan(r)/r for r in [0, tan(pi/8)], as a polynomial in u = r^2 (detail/trig.hpp's atan2):",
        "c[0] u^n + ... + c[n], highest power first. float degree 5, double degree 11."],
        ("float", "double"))
    section("sin_poly", [
        "sin(x)/x for x in [0, pi/4], in u = x^2 (detail/trig.hpp's sincos), highest power first;",
        "the constant term rounds to exactly 1 (sin x = x + x u (...)). Degree 3 / 6."],
        ("float", "double"))
    section("cos_poly", [
        "cos x for x in [0, pi/4], in u = x^2 (detail/trig.hpp's sincos), highest power first; the",
        "constant term rounds to exactly 1. Degree 4 / 7."], ("float", "double"))
    section("batch_atan_poly", [
        "atan(r)/r for r in [0, tan(pi/8)], in u = r^2 (detail/batch_slerp.hpp), highest power",
        "first, fitted for the absolute error. Degree 11 (double only: the float fit rounds to",
        "atan_poly<float>'s values, which the batch code uses)."], ("double",))
    section("sinc_poly", [
        "sin(x)/x for x in [0, pi/2], in u = x^2 (detail/batch_slerp.hpp), highest power first.",
        "Degree 4 / 8."], ("float", "double"))
    section("slerp_fast_poly", [
        "slerp_fast's polynomials (interpolate.hpp, slerp_fast_table), LOWEST power first (c[0] is",
        "the constant term), as estrin<> reads them:",
        "- g: acos(1 - y)^2/y for y in [0, 1], in y. Degree 6 (float) / 9.",
        "- s: sin(x)/x for x in [0, pi/2], in v = x^2. Degree 4 / 6.",
        "- r: x/sin x for x in [0, pi/2], in u = x^2. Degree 3 / 7.",
        "long double holds the double table's fits as computed, unrounded (64-bit significands)."],
        ("float", "double", "long double"))
    section("sinc_q_poly", [
        "Q(u) = (sin(x)/x - 1)/x^2 for x in [0, pi/2], in u = x^2 (interpolate.hpp's sinc_q<C,",
        "for_float>), highest power first; the bound is the relative error of 1 + u Q(u) against",
        "sin(x)/x. Both kernels evaluate it in double. Degree 4 / 7."], ("true", "false"))

    w("")
    w("static_assert(sin_poly<float>::c[3] == 1.0f && sin_poly<double>::c[6] == 1.0, \"sin: 1 + u (...)\");")
    w("static_assert(cos_poly<float>::c[4] == 1.0f && cos_poly<double>::c[7] == 1.0, \"cos: 1 + u (...)\");")
    w("")
    w("}  // namespace detail")
    w("}  // namespace orient")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------------------
# Comparison with the coefficients written in the library's headers
# ---------------------------------------------------------------------------------------

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _struct_body(text, head):
    i = text.find(head)
    if i < 0:
        return None
    j = text.find("\n};", i)
    return text[i:j]


def _array(body, name):
    m = re.search(r"\b%s\s*\[[^\]]*\]\s*=\s*\{(.*?)\};" % re.escape(name), body, re.S)
    return m.group(1) if m else None


def stored_values(t):
    """The coefficients the library's header writes for t, rounded to t's value type, lowest
    power first; None if they cannot be found."""
    fname, where, name = t.source
    try:
        text = open(os.path.join(ROOT, "include", "orient", fname), encoding="utf-8").read()
    except OSError:
        return None
    bits = SIG_BITS[t.value_type]
    with mp.workprec(400):
        if where == "sinc_q":
            fn = text[text.find("constexpr C sinc_q("):]
            fn = fn[:fn.find("\n}\n")]
            part = fn.split("} else {")
            part = part[0] if name == "float" else part[1]
            nums = re.findall(r"C\((%s)\)" % _NUM, part)
            return [round_to(mpf(x), bits) for x in nums] or None
        if where == "slerp_fast_table":
            body = _struct_body(text, "struct slerp_fast_table")
        else:
            body = _struct_body(text, "struct %s {" % where)
        if body is None:
            return None
        arr = _array(body, name)
        if arr is None:
            return None
        vals = []
        for item in arr.split(","):
            item = item.strip()
            if not item:
                continue
            if "cos_u_excess" in item:
                ex = re.search(r"cos_u_excess\s*=\s*(%s)" % _NUM, body).group(1)
                vals.append(round_to(mpf(-0.5) + round_to(mpf(ex), bits), bits))
            else:
                v = mpf(re.match(_NUM, item).group(0))
                if item.endswith("L"):  # a long double literal, then cast to the type
                    v = round_to(v, 64)
                vals.append(round_to(v, bits))
        return vals if t.order == "low_first" else vals[::-1]


def compare(tables, grids, log):
    log("")
    log("Against the coefficients written in the library's headers (rounded to the type):")
    for t in tables:
        st = stored_values(t)
        if st is None or len(st) != len(t.values):
            log("  %-38s not found in %s" % (t.label, t.source[0]))
            t.stored_bound = None
            continue
        bits = SIG_BITS[t.value_type]
        d = [abs(a - b) / ulp(b, bits) for a, b in zip(t.values, st)]
        t.stored_bound = max_error(grids[t.grid], st, t.kind, t.one_plus_v)
        same = max(d) == 0
        log("  %-38s %s; stored values' bound %.3g, this fit's %.3g" % (
            t.label, "bit for bit" if same else
            "differ in %d of %d, by up to %s ulps" % (sum(x != 0 for x in d), len(d),
                                                   mp.nstr(max(d), 6)),
            t.stored_bound, t.bound))


# ---------------------------------------------------------------------------------------


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--write", action="store_true", help="write " + os.path.relpath(HEADER, ROOT))
    g.add_argument("--check", action="store_true", help="exit 1 if the header is not up to date")
    ap.add_argument("--compare", action="store_true",
                    help="compare with the coefficients in the library's headers")
    ap.add_argument("--points", type=int, default=100000, help="grid intervals (default 100000)")
    ap.add_argument("--libm", choices=("auto", "c", "mpmath"), default="auto",
                    help="long double functions: the C library's (x87 only) or correctly rounded")
    args = ap.parse_args()

    start = time.time()
    log = print
    tables = make_tables()
    grids = run_fits(tables, args.libm, args.points, log)
    log("")
    for t in tables:
        log("%-34s %s" % (t.label, t.describe()))
    log("")
    log("%-38s %-6s %-8s %-11s %-9s %s" % ("table", "degree", "fit", "error", "bound",
                                          "stated in the source's comments"))
    for t in tables:
        log("%-38s %-6d %-8s %-11s %-9.3g %s" % (
            t.label, t.n, "ld" if t.fit == "ld" else "256-bit", kind_text(t), t.bound,
            "%.2g" % t.stated if t.stated else "-"))
    if args.compare:
        compare(tables, grids, log)
    text = generate_header(tables, args.points)
    rc = 0
    if args.write:
        with open(HEADER, "w", encoding="utf-8") as fh:
            fh.write(text)
        log("\nwrote %s" % os.path.relpath(HEADER, ROOT))
    elif args.check:
        try:
            old = open(HEADER, encoding="utf-8").read()
        except OSError:
            old = ""
        if old != text:
            sys.stdout.writelines(difflib.unified_diff(
                old.splitlines(True), text.splitlines(True), HEADER, "generated"))
            log("%s is not up to date" % os.path.relpath(HEADER, ROOT))
            rc = 1
        else:
            log("\n%s is up to date" % os.path.relpath(HEADER, ROOT))
    log("(%.1f s)" % (time.time() - start))
    return rc


if __name__ == "__main__":
    sys.exit(main())
