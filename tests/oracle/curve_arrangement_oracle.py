#!/usr/bin/env python3
"""Independent oracle for penumbra's CurveArrangement (tests/cgal_bridge.rs, tests/curve_arrangement.rs).

Reads {"curves": [{"x": [c0, c1, ...], "y": [...], "w": [...], "lo": [a, b, d], "hi": [a, b, d]}]}
on stdin: curve k is t -> (X(t)/W(t), Y(t)/W(t)) for t in [lo, hi], coefficients lowest degree
first as "p/q" strings, interval ends a + b*sqrt(d). Prints {"vertices", "edges", "faces",
"components", "max_multiplicity"}.

Independent of penumbra's method: each support's implicit equation is the resultant in t of
x*W - X and y*W - Y (SymPy, exact); curve i meets curve j at the real roots (SymPy, exact) of
the numerator of I_j(P_i(t)) in [lo_i, hi_i]; a root is a vertex when its point lies on curve j
within [lo_j, hi_j] (checked on the exact roots of the numerator of I_i(P_j(u))). Points are then
identified by their coordinates evaluated to 60 significant digits (distinct vertices of these
inputs are far apart at that precision); faces by Euler's formula E - V + 1 + C. Overlapping
supports (I_j(P_i) identically zero) are merged by mapping ends between parameters.
"""
import json
import sys
from fractions import Fraction

import mpmath
import sympy as sp

mpmath.mp.dps = 60
t, x, y = sp.symbols("t x y")
TOL = mpmath.mpf(10) ** -40


def rat(s):
    return sp.Rational(Fraction(s))


def poly(cs):
    return sp.Poly(list(reversed([rat(c) for c in cs])) or [0], t)


def surd(v):
    a, b, d = (rat(s) for s in v)
    return a + b * sp.sqrt(d)


def num(e):
    return mpmath.mpf(sp.N(e, 70))


class Curve:
    def __init__(self, c):
        self.X, self.Y, self.W = poly(c["x"]), poly(c["y"]), poly(c["w"])
        self.lo, self.hi = surd(c["lo"]), surd(c["hi"])
        self.lo_n, self.hi_n = num(self.lo), num(self.hi)
        r = sp.resultant(sp.expand(x * self.W.as_expr() - self.X.as_expr()),
                         sp.expand(y * self.W.as_expr() - self.Y.as_expr()), t)
        # keep the factors that vanish on the curve
        facs = [f for f, _ in sp.factor_list(r)[1] if self.substitute(f).is_zero]
        assert len(facs) == 1, "implicit equation: %s" % facs
        self.implicit = sp.Poly(facs[0], x, y)

    def substitute(self, f):
        """Numerator of f(X/W, Y/W) as a polynomial in t."""
        f = sp.Poly(f, x, y)
        deg = f.total_degree()
        X, Y, W = self.X.as_expr(), self.Y.as_expr(), self.W.as_expr()
        e = sum(c * X ** i * Y ** j * W ** (deg - i - j) for (i, j), c in f.terms())
        return sp.Poly(sp.expand(e), t)

    def point(self, tv):
        """The point at a numerical parameter, to 60 digits."""
        ev = lambda p: mpmath.polyval([num(c) for c in p.all_coeffs()], tv)
        w = ev(self.W)
        return (ev(self.X) / w, ev(self.Y) / w)

    def params_of(self, p):
        """The real parameters where the curve passes through the point p (numerically)."""
        for coord, P in ((p[0], self.X), (p[1], self.Y)):
            e = (P.as_expr() - sp.Float(mpmath.nstr(coord, 60), 60) * self.W.as_expr()).as_poly(t)
            if e is not None and e.degree() > 0:
                break
        else:
            return []
        out = []
        for u in mpmath.polyroots([num(v) for v in e.all_coeffs()], maxsteps=400, extraprec=400):
            if abs(mpmath.im(u)) > TOL:
                continue
            u = mpmath.re(u)
            q = self.point(u)
            if abs(q[0] - p[0]) < TOL and abs(q[1] - p[1]) < TOL:
                out.append(u)
        return out

    def inside(self, r):
        return bool(sp.Ge(r, self.lo)) and bool(sp.Le(r, self.hi))


def roots_in(p, c):
    """Exact real roots of p inside c's interval, with their numerical values."""
    out = []
    for r in sp.Poly(p, t).real_roots():
        if c.inside(r):
            out.append((r, num(r)))
    return out


def main():
    data = json.load(sys.stdin)
    cs = [Curve(c) for c in data["curves"]]
    n = len(cs)
    events = [[] for _ in range(n)]  # (t numeric, point)
    for k, c in enumerate(cs):
        events[k].append((c.lo_n, c.point(c.lo_n)))
        events[k].append((c.hi_n, c.point(c.hi_n)))
    support = list(range(n))

    def find(a):
        while support[a] != a:
            a = support[a]
        return a

    for i in range(n):
        for j in range(i + 1, n):
            ci, cj = cs[i], cs[j]
            g = ci.substitute(cj.implicit.as_expr())
            if g.is_zero:
                support[find(j)] = find(i)
                # each one's ends that fall on the other
                for a, b in ((ci, j), (cj, i)):
                    cb = cs[b]
                    for tv in (a.lo_n, a.hi_n):
                        p = a.point(tv)
                        for u in cb.params_of(p):
                            if cb.lo_n - TOL <= u <= cb.hi_n + TOL:
                                events[b].append((u, p))
                continue
            ri = roots_in(g, ci)
            if not ri:
                continue
            rj = roots_in(cj.substitute(ci.implicit.as_expr()), cj)
            for r, rn in ri:
                p = ci.point(rn)
                for s, sn in rj:
                    q = cj.point(sn)
                    if abs(q[0] - p[0]) < TOL and abs(q[1] - p[1]) < TOL:
                        events[i].append((rn, p))
                        events[j].append((sn, q))
    # vertices: points identified numerically
    verts = []

    def vid(p):
        for k, v in enumerate(verts):
            if abs(v[0] - p[0]) < TOL and abs(v[1] - p[1]) < TOL:
                return k
        verts.append(p)
        return len(verts) - 1

    edges = {}
    for k, evs in enumerate(events):
        evs.sort(key=lambda e: e[0])
        ids = []
        for tv, p in evs:
            v = vid(p)
            if not ids or ids[-1][1] != v:
                ids.append((tv, v))
        for (t0, a), (t1, b) in zip(ids, ids[1:]):
            mid = cs[k].point((t0 + t1) / 2)
            key = (find(k), min(a, b), max(a, b))
            lst = edges.setdefault(key, [])
            for e in lst:
                # the same arc when the midpoints agree or one's midpoint lies on the other
                if e["conic"] is False or abs(e["mid"][0] - mid[0]) < TOL and abs(e["mid"][1] - mid[1]) < TOL or on_piece(cs[e["curve"]], e["range"], mid):
                    e["curves"].add(k)
                    break
            else:
                lst.append({"curves": {k}, "mid": mid, "curve": k, "range": (t0, t1),
                            "conic": cs[k].implicit.total_degree() == 2})
    all_edges = [e for lst in edges.values() for e in lst]
    parent = list(range(len(verts)))

    def vf(a):
        while parent[a] != a:
            a = parent[a]
        return a

    for (s, a, b), lst in edges.items():
        for _ in lst:
            parent[vf(a)] = vf(b)
    comps = len({vf(v) for v in range(len(verts))})
    V, E = len(verts), len(all_edges)
    print(json.dumps({"vertices": V, "edges": E, "faces": E - V + 1 + comps, "components": comps,
                      "max_multiplicity": max((len(e["curves"]) for e in all_edges), default=0)}))


def on_piece(c, rng, p):
    """Whether point p lies on curve c at a parameter strictly inside rng (numerically)."""
    return any(rng[0] < u < rng[1] for u in c.params_of(p))


if __name__ == "__main__":
    main()
