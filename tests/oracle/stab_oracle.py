#!/usr/bin/env python3
"""Independent SymPy oracle for penumbra's four-line stabber and swath conics.

Usage: python3 tests/oracle/stab_oracle.py CASES.json

CASES.json (written by tests/sympy_oracle.rs):
  {"stab":  [{"name": str, "lines": [[P, Q] x4], "ours": <penumbra stab output>}, ...],
   "swath": [{"name": str, "lines": [[P, Q] x3], "plane": {"normal": [..], "offset": ..},
              "quadric": [[..] x4] x4, "conic": {"origin", "e1", "e2", "coefficients", "kind"}}, ...]}
Points and numbers are "p/q" strings or integers.

Method (deliberately unlike the library's Plücker null space):
* Four lines.  Deduplicate the inputs.  If two distinct inputs L1, L2 are skew, every affine
  transversal meets both at finite points, so it is the join of P(s) = A1 + s d1 and
  Q(t) = A2 + t d2 for a unique (s, t) in Q^2 (P != Q always).  Coplanarity with input k is
  a bilinear polynomial f_k(s, t) = det(Q - P, A_k - P, d_k).  The solution set is the zero set
  of the f_k: the gcd g of the nonzero f_k gives the curve components (factor of bidegree (1,1):
  a regulus; (1,0) or (0,1): a pencil), the cofactors' common zeros the isolated lines
  (resultant in t, quadratic in s, roots in Q(sqrt(Delta))).  Meeting an input only at infinity
  happens for at most one (s, t) per input (checked exactly, removes isolated lines only).
  If no two distinct inputs are skew, they are pairwise coplanar, hence all concurrent (at a
  finite point or at infinity) or all coplanar, and the answer is classified directly.
* Swath.  The quadric through skew a, b, c is eliminated directly: X lies on it iff the plane
  (X, a) meets c in a point of the plane (X, b), i.e.
      F(X) = pi_b(A_c) (n_a . d_c) - pi_a(A_c) (n_b . d_c),  n_l = d_l x (X - A_l),
      pi_l(Y) = n_l . (Y - A_l),
  a quadratic in X (SymPy expansion).  Its section in the library's frame is compared up to a
  nonzero rational factor, and classified independently.
All decisions are exact (fractions.Fraction, SymPy rationals, and a small Q(sqrt d) class).
"""
import json
import sys
from fractions import Fraction

import sympy as sp

# ----------------------------------------------------------------------------------------------
# exact numbers


def fr(v):
    if isinstance(v, Fraction):
        return v
    if isinstance(v, int):
        return Fraction(v)
    if isinstance(v, str):
        return Fraction(v)
    if isinstance(v, sp.Rational):
        return Fraction(int(v.p), int(v.q))
    if isinstance(v, QS) and v.b == 0:
        return v.a
    raise TypeError("not an exact number: %r" % (v,))


_SQF = {}


def squarefree(n):
    """n = k^2 * m with m squarefree; returns (k, m). n > 0 integer."""
    if n in _SQF:
        return _SQF[n]
    k, m = 1, 1
    for p, e in sp.factorint(n).items():
        k *= p ** (e // 2)
        if e % 2:
            m *= p
    _SQF[n] = (k, m)
    return k, m


class QS:
    """a + b sqrt(d), d a squarefree integer > 1 (or b == 0, d == 1)."""

    __slots__ = ("a", "b", "d")

    def __init__(self, a, b=Fraction(0), d=1):
        self.a = fr(a)
        self.b = fr(b)
        self.d = d if self.b != 0 else 1
        if self.d == 1 and self.b != 0:
            self.a += self.b
            self.b = Fraction(0)

    @staticmethod
    def of(x):
        return x if isinstance(x, QS) else QS(x)

    @staticmethod
    def surd(a, b, D):
        """a + b sqrt(D) for a rational D >= 0 (any form)."""
        D = fr(D)
        a, b = fr(a), fr(b)
        if b == 0 or D == 0:
            return QS(a)
        if D < 0:
            raise ValueError("negative radicand")
        p, q = D.numerator, D.denominator
        k, m = squarefree(p * q)
        # sqrt(p/q) = sqrt(pq)/q = k sqrt(m) / q
        return QS(a, b * Fraction(k, q), m)

    def _d(self, o):
        if self.b == 0:
            return o.d
        if o.b == 0 or o.d == self.d:
            return self.d
        raise ValueError("mixed quadratic fields: sqrt(%d) and sqrt(%d)" % (self.d, o.d))

    def __add__(self, o):
        o = QS.of(o)
        return QS(self.a + o.a, self.b + o.b, self._d(o))

    __radd__ = __add__

    def __neg__(self):
        return QS(-self.a, -self.b, self.d)

    def __sub__(self, o):
        return self + (-QS.of(o))

    def __rsub__(self, o):
        return QS.of(o) - self

    def __mul__(self, o):
        o = QS.of(o)
        d = self._d(o)
        return QS(self.a * o.a + self.b * o.b * d, self.a * o.b + self.b * o.a, d)

    __rmul__ = __mul__

    def conj(self):
        return QS(self.a, -self.b, self.d)

    def norm(self):
        return self.a * self.a - self.b * self.b * self.d

    def __truediv__(self, o):
        o = QS.of(o)
        n = o.norm()
        if n == 0:
            raise ZeroDivisionError("division by zero in Q(sqrt d)")
        x = self * o.conj()
        return QS(x.a / n, x.b / n, x.d)

    def __rtruediv__(self, o):
        return QS.of(o) / self

    def is_zero(self):
        return self.a == 0 and self.b == 0

    def __eq__(self, o):
        o = QS.of(o)
        return self.a == o.a and self.b == o.b and (self.b == 0 or self.d == o.d)

    def __hash__(self):
        return hash((self.a, self.b, self.d))

    def sign(self):
        """exact sign of a + b sqrt d."""
        sa = (self.a > 0) - (self.a < 0)
        sb = (self.b > 0) - (self.b < 0)
        if sb == 0:
            return sa
        if sa == 0 or sa == sb:
            return sb
        # opposite signs: compare a^2 with b^2 d
        c = self.a * self.a - self.b * self.b * self.d
        return sa if c > 0 else (-sa if c < 0 else 0)

    def __repr__(self):
        if self.b == 0:
            return str(self.a)
        return "(%s)+(%s)*sqrt(%d)" % (self.a, self.b, self.d)


def iz(x):
    return x.is_zero() if isinstance(x, QS) else x == 0


# ----------------------------------------------------------------------------------------------
# vectors (entries Fraction or QS)


def sub(u, v):
    return tuple(a - b for a, b in zip(u, v))


def add(u, v):
    return tuple(a + b for a, b in zip(u, v))


def scl(k, u):
    return tuple(k * a for a in u)


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def det(u, v, w):
    return dot(u, cross(v, w))


def zvec(u):
    return all(iz(c) for c in u)


def pt(p):
    return tuple(fr(c) for c in p)


class L:
    """An affine line: point A, direction d (nonzero)."""

    def __init__(self, A, d):
        self.A, self.d = tuple(A), tuple(d)
        assert not zvec(self.d), "zero direction"

    def contains(self, X):
        return zvec(cross(sub(X, self.A), self.d))

    def parallel(self, o):
        return zvec(cross(self.d, o.d))

    def same(self, o):
        return self.parallel(o) and self.contains(o.A)

    def coplanar(self, o):
        return iz(det(sub(o.A, self.A), self.d, o.d))

    def meets_affinely(self, o):
        """meets at a finite point, or coincides."""
        return self.same(o) or (self.coplanar(o) and not self.parallel(o))

    def canonical(self):
        k = next(i for i in range(3) if not iz(self.d[i]))
        dr = scl(1 / QS.of(self.d[k]), self.d)
        p = sub(self.A, scl(dot(dr, self.A) / dot(dr, dr), dr))
        return tuple(QS.of(c) for c in p), tuple(QS.of(c) for c in dr)

    def __repr__(self):
        p, d = self.canonical()
        return "line(point=%s, dir=%s)" % (list(p), list(d))


def line_pq(P, Q):
    P, Q = pt(P), pt(Q)
    return L(P, sub(Q, P))


def ours_line(tj):
    """A line from the library's transversal JSON (exact canonical form)."""
    ex = tj["exact"]
    D = ex["sqrt"]
    p = tuple(QS.surd(a, b, D) for a, b in ex["point"])
    d = tuple(QS.surd(a, b, D) for a, b in ex["direction"])
    return L(p, d), (p, d)


def same_canonical(l1, l2):
    return l1.canonical() == l2.canonical()


class Plane:
    def __init__(self, n, n0):
        self.n, self.n0 = tuple(n), n0

    def has(self, X):
        return iz(dot(self.n, X) + self.n0)

    def has_line(self, l):
        return self.has(l.A) and iz(dot(self.n, l.d))

    def same(self, o):
        a = list(self.n) + [self.n0]
        b = list(o.n) + [o.n0]
        return all(iz(a[i] * b[j] - a[j] * b[i]) for i in range(4) for j in range(4))


def plane_through(X, u, v):
    n = cross(u, v)
    return Plane(n, -dot(n, X))


# ----------------------------------------------------------------------------------------------
# four-line oracle


S, T = sp.symbols("s t")


def R(x):
    x = fr(x)
    return sp.Rational(x.numerator, x.denominator)


def poly_eval(pol, s, t):
    """Evaluate a SymPy Poly in (s, t) at QS values."""
    acc = QS(0)
    for (i, j), c in pol.terms():
        term = QS(fr(c))
        for _ in range(i):
            term = term * s
        for _ in range(j):
            term = term * t
        acc = acc + term
    return acc


def quadratic_roots(c2, c1, c0):
    """Real roots of c2 x^2 + c1 x + c0 (Fractions, not all zero) as QS; None if identically 0."""
    if c2 != 0:
        disc = c1 * c1 - 4 * c2 * c0
        if disc < 0:
            return []
        if disc == 0:
            return [QS(-c1 / (2 * c2))]
        r = QS.surd(0, 1, disc)
        return [(QS(-c1) + r) / (2 * c2), (QS(-c1) - r) / (2 * c2)]
    if c1 != 0:
        return [QS(-c0 / c1)]
    if c0 != 0:
        return []
    return None


def bil(f):
    """Coefficients (c_st, c_s, c_t, c_1) of a polynomial of bidegree <= (1, 1) in (s, t)."""
    c = {m: fr(v) for m, v in f.terms()}
    assert all(i <= 1 and j <= 1 for i, j in c), "not bilinear"
    z = Fraction(0)
    return c.get((1, 1), z), c.get((1, 0), z), c.get((0, 1), z), c.get((0, 0), z)


def common_zeros(h1, h2):
    """Common real zeros (s, t) of two coprime polynomials of bidegree <= (1, 1).

    Writing h_k = p_k(s) t + q_k(s), the resultant in t is p1 q2 - p2 q1 (degree <= 2 in s)."""
    a1, b1, c1, d1 = bil(h1)
    a2, b2, c2, d2 = bil(h2)
    # p_k = a_k s + c_k, q_k = b_k s + d_k
    if a1 == c1 == 0 and a2 == c2 == 0:
        # both in s only and coprime: no common zero
        return []
    r2 = a1 * b2 - a2 * b1
    r1 = a1 * d2 + c1 * b2 - a2 * d1 - c2 * b1
    r0 = c1 * d2 - c2 * d1
    roots = quadratic_roots(r2, r1, r0)
    if roots is None:
        raise AssertionError("zero resultant for coprime polynomials")
    out = []
    for s0 in roots:
        t0 = None
        for a, b, c, d in ((a1, b1, c1, d1), (a2, b2, c2, d2)):
            pv = a * s0 + c
            if not pv.is_zero():
                t0 = -(b * s0 + d) / pv
                break
        if t0 is None:
            continue
        if poly_eval(h1, s0, t0).is_zero() and poly_eval(h2, s0, t0).is_zero():
            out.append((s0, t0))
    return out


class Oracle4:
    """Independent transversals of four lines."""

    def __init__(self, lines):
        self.inputs = lines
        self.distinct = []
        for l in lines:
            if not any(l.same(x) for x in self.distinct):
                self.distinct.append(l)
        self.kind = None  # "finite" / "infinite"
        self.isolated = []  # list of L
        self.families = []  # list of dicts {"family": name, ...}
        self.solve()

    def proper(self, X):
        """X meets every input at a finite point (or coincides with it)."""
        return all(X.meets_affinely(l) for l in self.inputs)

    def solve(self):
        D = self.distinct
        skew = [(i, j) for i in range(len(D)) for j in range(i + 1, len(D)) if not D[i].coplanar(D[j])]
        if skew:
            self.solve_skew(*skew[0])
        else:
            self.solve_coplanar_pairs()
        self.kind = "infinite" if self.families else "finite"

    # -- some pair of inputs is skew -----------------------------------------------------------
    def solve_skew(self, i, j):
        L1, L2 = self.distinct[i], self.distinct[j]
        self.L1, self.L2 = L1, L2
        one, ps, pt_ = sp.Poly(1, S, T, domain="QQ"), sp.Poly(S, S, T, domain="QQ"), sp.Poly(T, S, T, domain="QQ")
        P = [one * R(a) + ps * R(b) for a, b in zip(L1.A, L1.d)]
        Qv = [one * R(a) + pt_ * R(b) for a, b in zip(L2.A, L2.d)]
        QmP = [q - p for q, p in zip(Qv, P)]
        fs = []
        for l in self.inputs:
            AmP = [one * R(a) - p for a, p in zip(l.A, P)]
            f = det(QmP, AmP, [one * R(c) for c in l.d])
            if not f.is_zero:
                assert f.degree(S) <= 1 and f.degree(T) <= 1, "not bilinear"
                fs.append(f)
        self.polys = fs

        def line_at(s0, t0):
            Pp = add(L1.A, scl(s0, L1.d))
            Qq = add(L2.A, scl(t0, L2.d))
            return L(tuple(QS.of(c) for c in Pp), sub(Qq, Pp))

        if not fs:
            self.families.append({"family": "congruence", "a": L1, "b": L2})
            return
        g = fs[0]
        for f in fs[1:]:
            g = sp.gcd(g, f)
        curves = []
        if g.total_degree() > 0:
            _, facs = sp.factor_list(g.as_expr(), S, T)
            for fac, _mult in facs:
                fp = sp.Poly(fac, S, T, domain="QQ")
                ds, dt = fp.degree(S), fp.degree(T)
                curves.append(fp)
                if ds >= 1 and dt >= 1:
                    self.families.append({"family": "regulus", "poly": fp})
                elif ds == 1:
                    s0 = QS(fr(-fp.coeff_monomial(1) / fp.coeff_monomial(S)))
                    apex = add(L1.A, scl(s0, L1.d))
                    self.families.append(
                        {"family": "pencil", "apex": apex, "plane": plane_through(apex, L2.d, sub(L2.A, apex)), "poly": fp}
                    )
                else:
                    t0 = QS(fr(-fp.coeff_monomial(1) / fp.coeff_monomial(T)))
                    apex = add(L2.A, scl(t0, L2.d))
                    self.families.append(
                        {"family": "pencil", "apex": apex, "plane": plane_through(apex, L1.d, sub(L1.A, apex)), "poly": fp}
                    )
        # isolated points: common zeros of the cofactors
        co = []
        for f in fs:
            qq, rr = sp.div(f, g)
            assert rr.is_zero
            co.append(qq)
        if len(co) == 1:
            pts = [] if co[0].total_degree() == 0 else None
            if pts is None:
                raise AssertionError("single cofactor of positive degree")
        else:
            pts = common_zeros(co[0], co[1])
            # (more than two nonzero polys cannot occur: L1, L2 are inputs)
            for extra in co[2:]:
                pts = [(a, b) for a, b in pts if poly_eval(extra, a, b).is_zero()]
        for s0, t0 in pts:
            if any(poly_eval(c, s0, t0).is_zero() for c in curves):
                continue
            X = line_at(s0, t0)
            if not self.proper(X):
                continue
            if not any(X.same(y) for y in self.isolated):
                self.isolated.append(X)

    # -- all inputs pairwise coplanar ------------------------------------------------------------
    def solve_coplanar_pairs(self):
        D = self.distinct
        if len(D) == 1:
            self.families.append({"family": "complex", "axis": D[0]})
            return
        # concurrency
        nonpar = [(a, b) for a in D for b in D if a is not b and not a.parallel(b)]
        apex = None
        if nonpar:
            a, b = nonpar[0]
            # a.A + u a.d = b.A + w b.d ; solve with the cross product trick
            n = cross(a.d, b.d)
            u = dot(cross(sub(b.A, a.A), b.d), n) / dot(n, n)
            X = add(a.A, scl(u, a.d))
            assert b.contains(X)
            if all(l.contains(X) for l in D):
                apex = X
        all_parallel = not nonpar
        # coplanarity
        a, b = D[0], D[1]
        nrm = cross(a.d, b.d) if not a.parallel(b) else cross(a.d, sub(b.A, a.A))
        pl = Plane(nrm, -dot(nrm, a.A))
        coplanar = all(pl.has_line(l) for l in D)
        self.common_plane = pl if coplanar else None
        self.apex = apex
        if apex is not None:
            self.families.append({"family": "star", "apex": apex})
        if coplanar:
            self.families.append({"family": "plane", "plane": pl})
        if apex is None and not coplanar and not all_parallel:
            raise AssertionError("pairwise coplanar lines neither concurrent nor coplanar")
        # all parallel, not coplanar: nothing (every transversal would lie in two planes)


def check_stab_case(case):
    errs = []
    lines = [line_pq(P, Q) for P, Q in case["lines"]]
    ours = case["ours"]
    if "error" in ours:
        return ["library error: %s" % ours["error"]]
    o = Oracle4(lines)
    if ours["kind"] != o.kind:
        errs.append("kind: ours %s, oracle %s (oracle families %s, isolated %s)"
                    % (ours["kind"], o.kind, [f["family"] for f in o.families], o.isolated))
        return errs
    if o.kind == "finite":
        if ours["count"] != len(o.isolated) or len(ours["transversals"]) != ours["count"]:
            errs.append("count: ours %s, oracle %d: %s" % (ours["count"], len(o.isolated), o.isolated))
        got = []
        for tj in ours["transversals"]:
            if tj.get("at_infinity"):
                errs.append("a transversal at infinity was returned")
                continue
            X, _ = ours_line(tj)
            got.append(X)
            if not all(X.meets_affinely(l) for l in lines):
                errs.append("our line %s does not meet all inputs at finite points" % X)
            if not any(same_canonical(X, y) for y in o.isolated):
                errs.append("our line %s is not among the oracle's %s" % (X, o.isolated))
        for y in o.isolated:
            if not any(same_canonical(X, y) for X in got):
                errs.append("oracle line %s missing from ours" % y)
        return errs
    # infinite
    comps = ours["components"]
    names = sorted(c["family"] for c in comps)
    want = sorted([f["family"] for f in o.families] + ["line"] * len(o.isolated))
    if names != want or "+".join(c["family"] for c in comps) != ours["family"]:
        errs.append("family: ours %s, oracle %s" % (ours["family"], "+".join(want)))
        return errs
    # isolated lines
    ol = [ours_line(c)[0] for c in comps if c["family"] == "line"]
    for X in ol:
        if not any(same_canonical(X, y) for y in o.isolated):
            errs.append("isolated line %s not found by the oracle" % X)
    # families, by kind
    for kind in ("pencil", "star", "plane", "regulus", "congruence", "complex"):
        mine = [f for f in o.families if f["family"] == kind]
        theirs = [c for c in comps if c["family"] == kind]
        used = set()
        for c in theirs:
            k = next((i for i, f in enumerate(mine) if i not in used and not family_mismatch(c, f, o)), None)
            if k is None:
                errs.append("%s component %s matches no oracle family: %s"
                            % (kind, json.dumps(c)[:400], [family_mismatch(c, f, o) for f in mine]))
            else:
                used.add(k)
    return errs


def json_plane(pj):
    return Plane(tuple(fr(c) for c in pj["normal"]), fr(pj["offset"]))


def family_mismatch(c, f, o):
    """None when our component c describes the oracle family f, else a reason."""
    kind = f["family"]
    lines = o.inputs
    if kind == "pencil":
        apex = pt(c["apex"])
        plane = json_plane(c["plane"])
        if tuple(QS.of(x) for x in apex) != tuple(QS.of(x) for x in f["apex"]):
            return "apex %s != %s" % (apex, f["apex"])
        if not plane.same(f["plane"]):
            return "plane differs"
        # excluded members: exactly the lines of the pencil through the apex parallel to an
        # input of the plane that misses the apex
        want = []
        for l in o.distinct:
            if iz(dot(plane.n, l.d)) and not l.contains(apex):
                e = L(apex, l.d)
                if not any(e.same(x) for x in want):
                    want.append(e)
        got = [ours_line(x)[0] for x in c["excluded"]]
        return excluded_mismatch(got, want, lines)
    if kind == "star":
        if tuple(pt(c["apex"])) != tuple(f["apex"]):
            return "apex %s != %s" % (c["apex"], f["apex"])
        return None
    if kind == "plane":
        plane = json_plane(c["plane"])
        if not plane.same(f["plane"]):
            return "plane differs"
        # directions of the distinct inputs, one per parallel class; kept = classes of size 1
        classes = []
        for l in o.distinct:
            for cl in classes:
                if cl[0].parallel(l):
                    cl.append(l)
                    break
            else:
                classes.append([l])
        dirs = [tuple(fr(x) for x in d) for d in c["excluded_directions"]]
        if len(dirs) != len(classes) or not all(any(zvec(cross(d, cl[0].d)) for d in dirs) for cl in classes):
            return "excluded directions %s, expected one per class of %s" % (dirs, [cl[0].d for cl in classes])
        kept = [ours_line(x)[0] for x in c["kept"]]
        want = [cl[0] for cl in classes if len(cl) == 1]
        if len(kept) != len(want) or not all(any(k.same(w) for k in kept) for w in want):
            return "kept lines %s, expected %s" % (kept, want)
        return None
    if kind == "congruence":
        a, b = ours_line(c["a"])[0], ours_line(c["b"])[0]
        D = o.distinct
        if len(D) != 2 or not ((a.same(D[0]) and b.same(D[1])) or (a.same(D[1]) and b.same(D[0]))):
            return "congruence lines differ from the two inputs"
        return None
    if kind == "complex":
        ax = ours_line(c["axis"])[0]
        return None if ax.same(o.distinct[0]) else "axis differs"
    if kind == "regulus":
        dirs = [ours_line(x)[0] for x in c["directrices"]]
        if not all(any(d.same(l) for l in lines) for d in dirs):
            return "directrices are not inputs"
        if any(dirs[i].coplanar(dirs[j]) for i in range(3) for j in range(i + 1, 3)):
            return "directrices not pairwise skew"
        F = quadric_through(dirs[0], dirs[1], dirs[2])
        for l in lines:
            for k in (0, 1, 2):
                X = add(l.A, scl(Fraction(k), l.d))
                if not on_poly(F, X):
                    return "input %s is not on the quadric of the directrices" % l
        # a member of the oracle's curve meets the three directrices (sanity)
        # excluded members: for each input direction, the member with that direction (if any)
        want = []
        for l in o.distinct:
            e = member_with_direction(dirs, l.d)
            if e is not None and not any(e.same(x) for x in want):
                want.append(e)
        got = [ours_line(x)[0] for x in c["excluded"]]
        return excluded_mismatch(got, want, lines)
    return "unknown family"


def excluded_mismatch(got, want, lines):
    for e in got:
        if not all(e.coplanar(l) for l in lines):
            return "excluded %s does not meet every input projectively" % e
        if all(e.meets_affinely(l) for l in lines):
            return "excluded %s is an affine transversal" % e
    if len(got) != len(want) or not all(any(g.same(w) for g in got) for w in want):
        return "excluded %s, expected %s" % (got, want)
    return None


def member_with_direction(dirs, u):
    """The line with direction u meeting the three (skew) lines, or None (exact linear algebra)."""
    u = tuple(fr(x) for x in u)
    axes = [(Fraction(1), Fraction(0), Fraction(0)), (Fraction(0), Fraction(1), Fraction(0)),
            (Fraction(0), Fraction(0), Fraction(1))]
    e1 = next(cross(u, a) for a in axes if not zvec(cross(u, a)))
    e2 = cross(u, e1)
    # X = al e1 + be e2 ;  det(X - A, u, d) = 0 for each line: al*det(e1,u,d) + be*det(e2,u,d) = det(A,u,d)
    rows = [(det(e1, u, d.d), det(e2, u, d.d), det(d.A, u, d.d)) for d in dirs]
    rows = [r for r in rows if r != (0, 0, 0)]
    if any(r[0] == 0 and r[1] == 0 for r in rows):
        return None  # 0 = nonzero
    sol = None
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            a, b, c = rows[i]
            a2, b2, c2 = rows[j]
            dd = a * b2 - a2 * b
            if dd != 0:
                sol = ((c * b2 - c2 * b) / dd, (a * c2 - a2 * c) / dd)
                break
        if sol:
            break
    if sol is None:
        # all conditions parallel in the (al, be) plane: inconsistent (parallel planes), or a
        # whole family (impossible for three pairwise skew lines)
        a, b, c = rows[0]
        if all(r[0] * b - r[1] * a == 0 and r[0] * c - r[2] * a == 0 and r[1] * c - r[2] * b == 0 for r in rows):
            raise AssertionError("lines of one direction meeting three skew lines: not unique")
        return None
    if any(a * sol[0] + b * sol[1] != c for a, b, c in rows):
        return None
    p = tuple(sol[0] * a + sol[1] * b for a, b in zip(e1, e2))
    return L(p, u)


# ----------------------------------------------------------------------------------------------
# swath

XYZ = sp.symbols("x y z")
U, V = sp.symbols("u v")


def quadric_through(a, b, c):
    """The eliminated quadric F(X) (a SymPy Poly in x, y, z)."""
    one = sp.Poly(1, *XYZ, domain="QQ")
    X = [sp.Poly(v, *XYZ, domain="QQ") for v in XYZ]

    def vec(t):
        return [one * R(x) for x in t]

    def n(l):
        return cross(vec(l.d), [xi - ai for xi, ai in zip(X, vec(l.A))])

    def pi(l, Y):
        return dot(n(l), [yi - ai for yi, ai in zip(Y, vec(l.A))])

    Ac, dc = vec(c.A), vec(c.d)
    return pi(b, Ac) * dot(n(a), dc) - pi(a, Ac) * dot(n(b), dc)


def on_poly(F, X):
    return F(*[R(x) for x in X]) == 0


def compose(F, Xs):
    """F(Xs) for a Poly F in x, y, z and Polys Xs."""
    acc = None
    for (i, j, k), c in F.terms():
        term = Xs[0] ** i * Xs[1] ** j * Xs[2] ** k * c
        acc = term if acc is None else acc + term
    return acc


def det3(M):
    return det(M[0], M[1], M[2])


def classify(co):
    """Independent classification of A u^2 + B uv + C v^2 + D u + E v + F = 0 (Fractions)."""
    A, B, C, D, E, F = co
    if all(x == 0 for x in co):
        return "WholePlane"
    big = det3([(A, B / 2, D / 2), (B / 2, C, E / 2), (D / 2, E / 2, F)])
    delta = 4 * A * C - B * B  # 4 * det of the quadratic part
    if big != 0:
        if delta > 0:
            return "Ellipse" if A * big < 0 else "Empty"
        return "Parabola" if delta == 0 else "Hyperbola"
    if delta < 0:
        return "CrossingLines"
    if delta > 0:
        return "Point"
    if A == 0 and B == 0 and C == 0:
        return "OneLine" if (D != 0 or E != 0) else "Empty"
    # quadratic part k w^2; with det 0 the linear part is lam * w
    if A != 0:
        k, lam = A, D
    else:
        k, lam = C, E
    disc = lam * lam - 4 * k * F
    return "ParallelLines" if disc > 0 else ("OneLine" if disc == 0 else "Empty")


def check_swath_case(case):
    errs = []
    ls = [line_pq(P, Q) for P, Q in case["lines"]]
    for i in range(3):
        for j in range(i + 1, 3):
            if ls[i].coplanar(ls[j]):
                return ["input lines %d, %d are not skew" % (i, j)]
    F = quadric_through(*ls)
    Fp = F
    if Fp.is_zero or Fp.total_degree() != 2:
        return ["oracle quadric degenerate: %s" % F]
    # every input on the oracle quadric (self check)
    for l in ls:
        for k in (0, 1, 2, 5):
            X = add(l.A, scl(Fraction(k), l.d))
            if not on_poly(F, X):
                return ["oracle self-check: input not on its quadric"]
    # our quadric, proportional?
    m = [[R(x) for x in row] for row in case["quadric"]]
    H = list(XYZ) + [sp.Integer(1)]
    G = sp.Poly(sum(m[i][j] * H[i] * H[j] for i in range(4) for j in range(4)), *XYZ, domain="QQ")
    if not proportional(G, Fp, XYZ):
        errs.append("quadric not proportional: ours %s, oracle %s" % (G.as_expr(), F.as_expr()))
    cj = case["conic"]
    o = pt(cj["origin"])
    e1 = pt(cj["e1"])
    e2 = pt(cj["e2"])
    pl = json_plane(case["plane"])
    if not pl.has(o) or dot(pl.n, e1) != 0 or dot(pl.n, e2) != 0 or zvec(cross(e1, e2)):
        errs.append("frame is not a frame of the plane")
        return errs
    Xs = [sp.Poly(R(a) + U * R(b) + V * R(c), U, V, domain="QQ") for a, b, c in zip(o, e1, e2)]
    sec = compose(F, Xs)
    mono = [U**2, U * V, V**2, U, V, sp.Integer(1)]
    mine = [fr(sec.coeff_monomial(mm)) for mm in mono]
    theirs = [fr(x) for x in cj["coefficients"]]
    if not prop_vec(mine, theirs):
        errs.append("section coefficients not proportional: ours %s, oracle %s" % (theirs, mine))
    k_mine = classify(mine)
    if cj["kind"] != k_mine:
        errs.append("conic kind: ours %s, oracle %s (oracle coefficients %s)" % (cj["kind"], k_mine, mine))
    if case["name"].startswith("swath-directrix"):
        # the plane contains a rational line of the quadric: the section splits over Q
        _, facs = sp.factor_list(sec.as_expr(), U, V)
        degs = sorted(sp.Poly(f, U, V).total_degree() * m for f, m in facs)
        if degs != [1, 1]:
            errs.append("directrix section does not split into two rational lines: %s" % facs)
    if case.get("expect") and case["expect"] != k_mine:
        errs.append("expected %s by construction, oracle says %s" % (case["expect"], k_mine))
    return errs


def prop_vec(a, b):
    if all(x == 0 for x in a) or all(x == 0 for x in b):
        return all(x == 0 for x in a) and all(x == 0 for x in b)
    return all(a[i] * b[j] == a[j] * b[i] for i in range(len(a)) for j in range(len(a)))


def proportional(p, q, gens):
    mons = set(m for m, _ in p.terms()) | set(m for m, _ in q.terms())
    a = [fr(p.coeff_monomial(m)) for m in mons]
    b = [fr(q.coeff_monomial(m)) for m in mons]
    return prop_vec(a, b)


# ----------------------------------------------------------------------------------------------


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    with open(sys.argv[1]) as fh:
        data = json.load(fh)
    failures = []
    stats = {}
    for case in data.get("stab", []):
        try:
            errs = check_stab_case(case)
        except Exception as e:  # an oracle crash is a failure too
            import traceback
            errs = ["oracle exception: %r\n%s" % (e, traceback.format_exc())]
        fam = case["name"].split("#")[0]
        o = case["ours"]
        key = o.get("kind", "error") + (":" + o["family"] if o.get("kind") == "infinite" else ":%s" % o.get("count"))
        stats.setdefault(fam, {}).setdefault(key, 0)
        stats[fam][key] += 1
        if errs:
            failures.append((case["name"], case["lines"], errs))
    sw = {}
    for case in data.get("swath", []):
        try:
            errs = check_swath_case(case)
        except Exception as e:
            import traceback
            errs = ["oracle exception: %r\n%s" % (e, traceback.format_exc())]
        fam = case["name"].split("#")[0]
        sw.setdefault(fam, {}).setdefault(case["conic"]["kind"], 0)
        sw[fam][case["conic"]["kind"]] += 1
        if errs:
            failures.append((case["name"], {"lines": case["lines"], "plane": case["plane"]}, errs))
    print("stab cases: %d" % len(data.get("stab", [])))
    for fam in sorted(stats):
        print("  %-28s %s" % (fam, dict(sorted(stats[fam].items()))))
    print("swath cases: %d" % len(data.get("swath", [])))
    for fam in sorted(sw):
        print("  %-28s %s" % (fam, dict(sorted(sw[fam].items()))))
    if failures:
        print("\n%d DISAGREEMENT(S):" % len(failures))
        for name, inp, errs in failures:
            print("- %s\n  input: %s" % (name, json.dumps(inp)))
            for e in errs:
                print("    * %s" % e)
        return 1
    print("all cases agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
