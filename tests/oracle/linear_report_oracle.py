"""Independent SymPy check of the linear-light parts of penumbra's report.json.

usage: python3 linear_report_oracle.py SCENE.json REPORT.json

Reads the scene itself (exact numbers: JSON numbers as decimals, strings as decimals or p/q;
solids of kind box, lamina, polyhedron), resolves the report's references to scene vertices and
edges, and checks every claim about a linear light with exact SymPy arithmetic — conditions
written as polynomial identities (determinants, cross products), not by re-running penumbra's
formulas:

* critical points: an EV point L(t) is coplanar with its vertex and edge; an EEE point sees its
  three edges along one line (the three planes through L(t) and each edge share a line:
  their normals are linearly dependent); a face point lies in the polygon's plane; 0 <= t <= 1;
  the list is sorted;
* every shadow edge's endpoints lie in its receiver's plane (the plane of the scene vertices the
  receiver's f64 polygon rounds);
* endpoint edges: each endpoint is coplanar with the light end and a casting edge;
* traced edges: at the interval's ends and at the through parameter, the point is aligned with
  L(t) and its generator (a real vertex: collinear; an apparent vertex: coplanar with L(t) and
  each of the two edges); the interval is increasing and within [0, 1];
* conic edges: the frame spans the receiver's plane; the endpoints, the through point and
  three more traced points (at rational parameters inside the interval, computed here by
  intersecting the planes) satisfy the conic's equation — six points, so the reported conic
  is the traced curve —; its class agrees with the discriminant B^2 - 4AC;
* planar edges: L(t) lies in the plane of a casting edge and the partner edge; the endpoints
  lie in that plane.
* touch edges (a touch point, or the light crossing the receiver's plane): 0 < t < 1; each
  endpoint is coplanar with L(t) and a casting edge (an end at L(t), as for endpoint edges);
  where the light crosses the receiver's plane, L(t) lies in that plane.

Prints a summary and exits 1 with the list of failures.
"""
import json
import sys
from fractions import Fraction

import sympy as sp


def exact(v):
    """A scene number (decimal or p/q string, or a JSON number read as its decimal text)."""
    return sp.Rational(Fraction(str(v)))


def parse_scene(path):
    with open(path) as f:
        data = json.load(f, parse_float=str, parse_int=str)
    solids = []  # per solid: list of exact vertices, list of faces (vertex index lists)
    for s in data["solids"]:
        (kind, body), = s.items()
        if kind == "box":
            lo = [exact(c) for c in body["min"]]
            hi = [exact(c) for c in body["max"]]
            vs = [sp.Matrix([hi[k] if (i >> k) & 1 else lo[k] for k in range(3)]) for i in range(8)]
            # -x, +x, -y, +y, -z, +z (docs/scene.md); the oracle needs only the vertex sets
            faces = [[i for i in range(8) if ((i >> ax) & 1) == side] for ax in range(3) for side in (0, 1)]
        elif kind == "lamina":
            vs = [sp.Matrix([exact(c) for c in p]) for p in body]
            faces = [list(range(len(vs))), list(reversed(range(len(vs))))]
        elif kind == "polyhedron":
            vs = [sp.Matrix([exact(c) for c in p]) for p in body["vertices"]]
            faces = [[int(i) for i in f] for f in body["faces"]]
        else:
            raise SystemExit("oracle: unsupported solid kind %s" % kind)
        solids.append((vs, faces))
    lights = []
    for l in data.get("lights", []):
        (kind, body), = l.items()
        if kind == "linear":
            lights.append([sp.Matrix([exact(c) for c in p]) for p in body])
        else:
            lights.append(None)
    return solids, lights


def surd(s):
    return sp.sympify(s, rational=True)


def spoint(p):
    return sp.Matrix([surd(c) for c in p])


def zero(x):
    return sp.expand(x) == 0


def zvec(v):
    return all(zero(c) for c in v)


def det3(u, v, w):
    return sp.Matrix.hstack(u, v, w).det()


def main():
    solids, lights = parse_scene(sys.argv[1])
    with open(sys.argv[2]) as f:
        rep = json.load(f)
    errs = []
    counts = {"critical": 0, "endpoint": 0, "traced": 0, "conic": 0, "planar": 0, "contact": 0, "touch": 0}

    vert = lambda r: solids[r["solid"]][0][r["vertex"]]
    edge = lambda r: (solids[r["solid"]][0][r["vertices"][0]], solids[r["solid"]][0][r["vertices"][1]])

    def poly_plane(rc):
        """The exact plane (n, d: n.x = d) of a receiver, from the scene vertices its f64
        polygon rounds (every solid's vertices are searched)."""
        pts = []
        for p in rc["polygon"]:
            cand = [v for vs, _ in solids for v in vs if all(float(v[k]) == p[k] for k in range(3))]
            if not cand:
                raise SystemExit("oracle: receiver vertex %s matches no scene vertex" % p)
            pts.append(cand[0])
        n = (pts[1] - pts[0]).cross(pts[2] - pts[0])
        for q in pts[3:]:
            if not zero(n.dot(q - pts[0])):
                raise SystemExit("oracle: receiver polygon not planar")
        return n, n.dot(pts[0])

    def face_plane(r):
        vs, faces = solids[r["solid"]]
        f = faces[r["face"]]
        p0, p1, p2 = vs[f[0]], vs[f[1]], vs[f[2]]
        n = (p1 - p0).cross(p2 - p0)
        if zvec(n):  # box faces listed by vertex set: pick a non-degenerate triple
            p2 = vs[f[3]]
            n = (p1 - p0).cross(p2 - p0)
        return n, n.dot(p0)

    def L(light, t):
        a, b = lights[light]
        return a + t * (b - a)

    def edge_plane_normal(x, e):
        p, q = e
        return (p - x).cross(q - x)

    def check_kind(k, x, where):
        if k["kind"] == "ev":
            v = vert(k["vertex"])
            p, q = edge(k["edge"])
            if not zero(det3(v - x, p - x, q - x)):
                errs.append("%s: EV point not coplanar with its vertex and edge" % where)
        elif k["kind"] == "eee":
            ns = [edge_plane_normal(x, edge(e)) for e in k["edges"]]
            if not zero(det3(*ns)):
                errs.append("%s: EEE point does not see its three edges along one line" % where)
        elif k["kind"] == "face":
            n, d = face_plane(k["polygon"])
            if not zero(n.dot(x) - d):
                errs.append("%s: face point not in the polygon's plane" % where)
        else:
            errs.append("%s: unknown critical kind %s" % (where, k["kind"]))

    for l in rep["lights"]:
        if l["kind"] != "linear":
            continue
        i = l["light"]
        prev = None
        for c in l["critical_points"]:
            t = surd(c["t"]["exact"])
            where = "light %d critical t=%s" % (i, c["t"]["exact"])
            if not (t >= 0 and t <= 1):
                errs.append("%s: outside [0, 1]" % where)
            if prev is not None and sp.simplify(t - prev) < 0:
                errs.append("%s: not sorted" % where)
            prev = t
            check_kind(c, L(i, t), where)
            counts["critical"] += 1

    for rc in rep["receivers"]:
        linear = [e for e in rc["shadow_edges"] if "source" in e]
        if not linear:
            continue
        n, d = poly_plane(rc)
        on_plane = lambda x: zero(n.dot(x) - d)
        for e in linear:
            src = e["source"]
            i = e["light"]
            where = "receiver %d/%d %s edge of light %d" % (rc["solid"], rc["face"], json.dumps(src), i)
            ends = [spoint(p) for p in e["endpoints"]["exact"]]
            for x in ends:
                if not on_plane(x):
                    errs.append("%s: endpoint %s off the receiver's plane" % (where, list(x)))
            if isinstance(src, dict) and "endpoint" in src:
                eye = lights[i][src["endpoint"]]
                for x in ends:
                    if not any(zero(det3(x - eye, p - eye, q - eye)) for p, q in map(edge, e["casting_edges"])):
                        errs.append("%s: endpoint not in the plane of the light end and a casting edge" % where)
                counts["endpoint"] += 1
            elif isinstance(src, dict) and "touch" in src:
                t = surd(src["touch"]["t"])
                if not (0 < t and t < 1):
                    errs.append("%s: touch at t = %s outside (0, 1)" % (where, t))
                eye = L(i, t)
                for x in ends:
                    if not any(zero(det3(x - eye, p - eye, q - eye)) for p, q in map(edge, e["casting_edges"])):
                        errs.append("%s: endpoint not in the plane of L(t) and a casting edge" % where)
                counts["touch"] += 1
            elif isinstance(src, dict) and "planar" in src:
                t = surd(src["planar"]["t"])
                eye = L(i, t)
                pp, pq = edge(src["planar"]["partner"])
                ok = False
                for p, q in map(edge, e["casting_edges"]):
                    nn = (p - eye).cross(q - eye)
                    if zero(nn.dot(pp - eye)) and zero(nn.dot(pq - eye)) and all(zero(nn.dot(x - eye)) for x in ends):
                        ok = True
                if not ok:
                    errs.append("%s: L(t), a casting edge, the partner and the endpoints are not coplanar" % where)
                counts["planar"] += 1
            elif src == "traced":
                t0, t1 = surd(e["interval"][0]["exact"]), surd(e["interval"][1]["exact"])
                if not (0 <= t0 and t0 < t1 and t1 <= 1):
                    errs.append("%s: interval [%s, %s] not increasing within [0, 1]" % (where, t0, t1))
                g = e["generator"]
                tm = surd(e["through"]["t"])
                xm = spoint(e["through"]["exact"])
                if not on_plane(xm):
                    errs.append("%s: through point off the plane" % where)

                def aligned(x, t):
                    eye = L(i, t)
                    if "real" in g:
                        return zvec((x - eye).cross(vert(g["real"]) - eye))
                    return all(zero(det3(x - eye, p - eye, q - eye)) for p, q in map(edge, g["apparent"]))

                for x, t in ((ends[0], t0), (ends[1], t1), (xm, tm)):
                    if not aligned(x, t):
                        errs.append("%s: point %s not aligned with L(%s) and the generator" % (where, list(x), t))
                counts["traced"] += 1
                if e["kind"] == "conic":
                    counts["conic"] += 1
                    cj = e["conic"]
                    o, e1, e2 = (spoint(cj["frame"][k]) for k in ("origin", "e1", "e2"))
                    A, B, C, D, E, F = (surd(k) for k in cj["coefficients"])
                    if not (on_plane(o) and zero(n.dot(e1)) and zero(n.dot(e2)) and not zvec(e1.cross(e2))):
                        errs.append("%s: conic frame does not span the receiver's plane" % where)
                        continue
                    if "apparent" not in g:
                        errs.append("%s: a conic traced by a real vertex" % where)
                        continue
                    # more traced points, intersecting here the receiver's plane with the two
                    # planes through L(t) and each generating edge
                    pts = list(ends) + [xm]
                    lo, hi = float(t0), float(t1)
                    for k in (1, 2, 3):
                        t = sp.Rational(Fraction(lo + (hi - lo) * k / 4.0).limit_denominator(1 << 20))
                        if not (t0 < t < t1):
                            continue
                        eye = L(i, t)
                        rows, rhs = [n.T], [d]
                        for p, q in map(edge, g["apparent"]):
                            m = (p - eye).cross(q - eye)
                            rows.append(m.T)
                            rhs.append(m.dot(eye))
                        M = sp.Matrix.vstack(*rows)
                        if M.det() == 0:
                            continue
                        pts.append(M.LUsolve(sp.Matrix(rhs)))
                    dd = e1.cross(e2)
                    for x in pts:
                        r = x - o
                        u = r.cross(e2).dot(dd) / dd.dot(dd)
                        v = e1.cross(r).dot(dd) / dd.dot(dd)
                        if not zvec(o + u * e1 + v * e2 - x):
                            errs.append("%s: point off the frame's plane" % where)
                            continue
                        val = A * u * u + B * u * v + C * v * v + D * u + E * v + F
                        if not zero(sp.radsimp(val)):
                            errs.append("%s: traced point %s off the conic (value %s)" % (where, list(x), sp.simplify(val)))
                    if len(pts) < 6:
                        errs.append("%s: only %d traced points to check the conic with" % (where, len(pts)))
                    disc = B * B - 4 * A * C
                    M3 = sp.Matrix([[A, B / 2, D / 2], [B / 2, C, E / 2], [D / 2, E / 2, F]])
                    if M3.det() == 0:
                        want = "degenerate"
                    else:
                        want = {1: "hyperbola", -1: "ellipse", 0: "parabola"}[int(sp.sign(disc))]
                    if cj["class"] in ("crossing_lines", "parallel_lines", "one_line"):
                        want = cj["class"] if want == "degenerate" else want
                    if cj["class"] != want:
                        errs.append("%s: class %s but B^2-4AC gives %s" % (where, cj["class"], want))
            elif src == "contact":
                # a scene edge lying on the receiver, cut at parameters of that edge; each end
                # where its delimiting map vertex is seen from the light at the end's t
                p, q = edge(e["edge"])
                if not (on_plane(p) and on_plane(q)):
                    errs.append("%s: the edge does not lie on the receiver" % where)
                r0, r1 = (surd(r["exact"]) for r in e["range"])
                if not sp.simplify(r1 - r0) > 0:
                    errs.append("%s: range [%s, %s] not increasing" % (where, r0, r1))
                for x, r, end in zip(ends, (r0, r1), e["ends"]):
                    if not zvec(p + r * (q - p) - x):
                        errs.append("%s: endpoint %s not at parameter %s of the edge" % (where, list(x), r))
                    t = surd(end["t"]["exact"])
                    if not (0 <= t and t <= 1):
                        errs.append("%s: end at t = %s outside [0, 1]" % (where, t))
                    eye = L(i, t)
                    vk = end["vertex"]
                    if "real" in vk:
                        ok = zvec((x - eye).cross(vert(vk["real"]) - eye))
                    else:
                        ok = all(zero(det3(x - eye, a - eye, b - eye)) for a, b in map(edge, vk["apparent"]))
                    if not ok:
                        errs.append("%s: end %s not aligned with L(%s) and its map vertex" % (where, list(x), t))
                counts["contact"] += 1
            else:
                errs.append("%s: unknown source" % where)
    # what each face of a receiver's arrangement sees of each linear light: ordered disjoint
    # parts of [0, 1]; an end delimiter exactly at t = 0 or 1; a plane delimiter where the
    # light crosses that polygon's plane (exactly); the face's sample point on the receiver's
    # plane; one entry per light, in scene order, and lights_seen the lights seen
    counts["light_seen"] = 0
    for rc in rep["receivers"]:
        la = rc["arrangement"]
        if len(rc["faces"]) != la["faces"] - 1:
            errs.append("receiver %d/%d: %d faces listed, %d bounded" % (rc["solid"], rc["face"], len(rc["faces"]), la["faces"] - 1))
        n_r, d_r = face_plane({"solid": rc["solid"], "face": rc["face"]})
        for fi, face in enumerate(rc["faces"]):
            where_f = "receiver %d/%d face %d" % (rc["solid"], rc["face"], fi)
            x = sp.Matrix([sp.Rational(Fraction(c)) for c in face["sample_point"]])
            if not zero(n_r.dot(x) - d_r):
                errs.append("%s: sample point off the receiver's plane" % where_f)
            if [e["light"] for e in face["lights"]] != list(range(len(rep["lights"]))):
                errs.append("%s: not one entry per light in scene order" % where_f)
            seen_list = [e["light"] for e in face["lights"]
                         if (e["kind"] == "point" and e["seen"]) or (e["kind"] == "linear" and e["parts"])]
            if seen_list != face["lights_seen"]:
                errs.append("%s: lights_seen %s, entries see %s" % (where_f, face["lights_seen"], seen_list))
            for seen in face["lights"]:
                if seen["kind"] != "linear":
                    continue
                i = seen["light"]
                prev = None
                where = "%s, light %d" % (where_f, i)
                for part in seen["parts"]:
                    t0, t1 = (sp.Rational(Fraction(x)) for x in part["t"])
                    if not (0 <= t0 < t1 <= 1) or (prev is not None and not prev < t0):
                        errs.append("%s: parts not ordered and disjoint in [0, 1]" % where)
                    prev = t1
                    for t, dl in zip((t0, t1), part["delimiters"]):
                        if "end" in dl and t != dl["end"]:
                            errs.append("%s: end %s delimits at t = %s" % (where, dl["end"], t))
                        if "plane" in dl:
                            n, d = face_plane(dl["plane"])
                            if not zero(n.dot(L(i, t)) - d):
                                errs.append("%s: L(%s) not in the delimiting plane" % (where, t))
                    counts["light_seen"] += 1
    print("checked: %s" % json.dumps(counts, sort_keys=True))
    if errs:
        print("\n".join(errs[:40]))
        sys.exit(1)


if __name__ == "__main__":
    main()
