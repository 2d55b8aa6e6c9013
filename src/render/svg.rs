//! SVG output.

use crate::arrangement::Piece;
use crate::kernel::{drop_axis, Point2};
use crate::num::{cmp_surds, Surd};
use crate::num::{RationalBackend, Q};
use crate::scene::Scene;
use crate::shadow::{FaceLight, FaceSample, ReceiverArrangement, Shadows, TraceCurve};
use crate::visibility::VisibilityMap;
use std::cmp::Ordering;
use std::fmt::Write;

const SIZE: f64 = 480.0;
const PAD: f64 = 16.0;

struct Fit {
    min: [f64; 2],
    scale: f64,
    flip_x: bool,
}

impl Fit {
    fn new(pts: &[[f64; 2]], flip_x: bool) -> Fit {
        let mut min = [f64::INFINITY; 2];
        let mut max = [f64::NEG_INFINITY; 2];
        for p in pts {
            for k in 0..2 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        let span = (max[0] - min[0]).max(max[1] - min[1]).max(1e-300);
        Fit {
            min,
            scale: (SIZE - 2.0 * PAD) / span,
            flip_x,
        }
    }
    fn map(&self, p: [f64; 2]) -> (f64, f64) {
        let x = (p[0] - self.min[0]) * self.scale;
        let x = if self.flip_x { SIZE - 2.0 * PAD - x } else { x };
        (PAD + x, SIZE - PAD - (p[1] - self.min[1]) * self.scale)
    }
}

fn path(fit: &Fit, cycles: &[Vec<[f64; 2]>]) -> String {
    let mut d = String::new();
    for c in cycles {
        for (i, p) in c.iter().enumerate() {
            let (x, y) = fit.map(*p);
            let _ = write!(d, "{}{x:.3},{y:.3} ", if i == 0 { "M" } else { "L" });
        }
        d.push_str("Z ");
    }
    d
}

fn approx(p: &Point2<Q>) -> [f64; 2] {
    [
        RationalBackend::to_f64(&p.coords()[0]),
        RationalBackend::to_f64(&p.coords()[1]),
    ]
}

/// The drawing of one receiver in its own plane: faces shaded by the share of the lights they
/// see (dark: none; pale yellow: all of every light; a point light counts 1 when seen, a linear
/// light the visible fraction of its length), the point lights' shadow edges red, the linear
/// lights' edges by kind, the boundary black; a legend names the lights and the edge kinds.
pub fn receiver_svg(scene: &Scene, s: &Shadows, ra: &ReceiverArrangement) -> String {
    let views: Vec<FaceSample> = (0..ra.faces.len())
        .map(|k| FaceSample::of(scene, ra, k))
        .collect();
    receiver_svg_with(scene, s, ra, &views)
}

/// [`receiver_svg`] with what each of `ra`'s faces sees given (`views[k]` for `ra.faces[k]`:
/// [`crate::shadow::FaceLights::receiver`], computed once for the report and the drawings).
pub fn receiver_svg_with(
    scene: &Scene,
    s: &Shadows,
    ra: &ReceiverArrangement,
    views: &[FaceSample],
) -> String {
    let arr = &ra.arrangement;
    let k = ra.axis;
    let flat = |x: &[Q; 3]| approx(&drop_axis(x, k));
    let corners: Vec<[f64; 2]> = scene
        .polygon_points(ra.polygon)
        .map(|p| flat(p.coords()))
        .collect();
    // Keep the polygon counter-clockwise as seen from outside.
    let flip = ra_flip(scene, ra);
    let fit = Fit::new(&corners, flip);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{SIZE}\" height=\"{}\" viewBox=\"0 0 {SIZE} {}\">",
        SIZE + LEGEND,
        SIZE + LEGEND
    );
    let poly = &scene.polygons[ra.polygon];
    let _ = writeln!(
        out,
        "<title>solid {} face {}: {} shadow edges, {} faces</title>",
        poly.solid,
        poly.face,
        ra.shadow.len() + ra.linear.len(),
        ra.faces.len()
    );
    // curved boundaries drawn within a thousandth of the drawing
    let extent = corners
        .iter()
        .flat_map(|c| c.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1.0);
    let tolerance = Q::from_f64_exact(extent / 1000.0).unwrap_or_else(|| Q::from_ratio(1, 1000));
    let ring = |r: &[[Q; 2]]| -> Vec<[f64; 2]> {
        r.iter()
            .map(|p| {
                [
                    RationalBackend::to_f64(&p[0]),
                    RationalBackend::to_f64(&p[1]),
                ]
            })
            .collect()
    };
    for (k, f) in ra.faces.iter().enumerate() {
        let Some(rings) = arr.face_rings(f.face, &tolerance) else {
            continue;
        };
        let mut cycles = vec![ring(&rings.outer)];
        cycles.extend(rings.holes.iter().map(|h| ring(h)));
        let lights = &views[k].lights;
        let share = |l: &FaceLight| match l {
            FaceLight::Point { seen, .. } => f64::from(u8::from(*seen)),
            FaceLight::Linear { parts, .. } => parts
                .iter()
                .map(|p| RationalBackend::to_f64(&(p.to.clone() - p.from.clone())))
                .sum(),
            FaceLight::Area { view, .. } => RationalBackend::to_f64(&view.fraction),
        };
        // no light computed: a neutral grey
        let t = if lights.is_empty() {
            0.8
        } else {
            lights.iter().map(share).sum::<f64>() / lights.len() as f64
        };
        let seen = FaceLight::seen(lights);
        let c = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
        let _ = writeln!(
            out,
            "<path d=\"{}\" fill=\"rgb({},{},{})\" fill-rule=\"evenodd\" stroke=\"none\"><title>lights seen: {:?}; share of the light received: {:.3}</title></path>",
            path(&fit, &cycles),
            c(70.0, 255.0),
            c(70.0, 236.0),
            c(80.0, 170.0),
            seen,
            t
        );
    }
    // the boundary black, the point lights' shadow edges red
    let n = corners.len();
    let boundary = (0..n).map(|i| (corners[i], corners[(i + 1) % n], "#111", 1.5));
    let shadow = ra.shadow.iter().map(|&i| {
        let e = &s.edges[i];
        (
            flat(e.endpoints[0].coords()),
            flat(e.endpoints[1].coords()),
            "#c0392b",
            2.0,
        )
    });
    for (a, b, stroke, w) in shadow.chain(boundary) {
        let (x0, y0) = fit.map(a);
        let (x1, y1) = fit.map(b);
        let _ = writeln!(
            out,
            "<line x1=\"{x0:.3}\" y1=\"{y0:.3}\" x2=\"{x1:.3}\" y2=\"{y1:.3}\" stroke=\"{stroke}\" stroke-width=\"{w}\"/>"
        );
    }
    linear_overlay(&mut out, scene, s, ra, &fit);
    area_overlay(&mut out, ra, &fit);
    legend(&mut out, scene, ra);
    out.push_str("</svg>\n");
    out
}

/// Height of the legend under a receiver's drawing.
const LEGEND: f64 = 56.0;

/// The lights (index and kind) and the kinds of edges drawn, under the drawing.
fn legend(out: &mut String, scene: &Scene, ra: &ReceiverArrangement) {
    let lights: Vec<String> = scene
        .lights
        .iter()
        .enumerate()
        .map(|(i, l)| format!("{i} {}", l.kind()))
        .collect();
    let y0 = SIZE + 16.0;
    let _ = writeln!(
        out,
        "<text x=\"{PAD}\" y=\"{y0}\" font-family=\"sans-serif\" font-size=\"12\">lights: {}; faces: dark = no light, pale yellow = all of every light ({} faces, {})</text>",
        lights.join(", "),
        ra.faces.len(),
        if ra.arrangement.segments().is_some() { "segments" } else { "conic arcs" }
    );
    let kinds = [
        ("#111", "boundary"),
        ("#c0392b", "point light"),
        ("#e67e22", "linear: end / touch"),
        ("#8e44ad", "traced"),
        ("#2980b9", "planar"),
        ("#16a085", "contact"),
        ("#27ae60", "area light"),
    ];
    let mut x = PAD;
    for (stroke, name) in kinds {
        let y = y0 + 22.0;
        let _ = writeln!(
            out,
            "<line x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{stroke}\" stroke-width=\"2.5\"/><text x=\"{:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"11\">{name}</text>",
            y - 4.0,
            x + 16.0,
            y - 4.0,
            x + 20.0
        );
        x += 24.0 + 6.5 * name.len() as f64;
    }
}

/// Samples per conic arc drawn (exact trace points at rational parameters).
const ARC_SAMPLES: usize = 48;

/// The linear lights' shadow edges on this receiver, drawn over the point-light faces (they
/// are not in the arrangement yet): endpoint and touch edges orange, traced segments and conic
/// arcs purple, planar critical edges blue. Conic arcs follow their curve: every drawn point is
/// the exact trace at a rational parameter inside the edge's interval, rounded for display.
/// The area lights' edges, green: segments, and conic arcs through points sampled along their
/// parameter (the chart is the drawing's plane).
fn area_overlay(out: &mut String, ra: &ReceiverArrangement, fit: &Fit) {
    for a in &ra.area {
        let pts: Vec<[f64; 2]> = match &a.edge.piece {
            Piece::Segment([p, q]) => vec![approx(p), approx(q)],
            Piece::Curve(c) => {
                let ends = c.ends().map(|p| p.map(|x| x.to_f64()));
                let [lo, hi] = c.interval().map(|t| t.to_f64());
                let mut pts = vec![ends[0]];
                if c.is_conic() {
                    for n in 1..ARC_SAMPLES {
                        let t = lo + (hi - lo) * n as f64 / ARC_SAMPLES as f64;
                        if let Some(p) = Q::from_f64_exact(t).and_then(|q| c.point_at(&q)) {
                            pts.push(p.map(|x| RationalBackend::to_f64(&x)));
                        }
                    }
                }
                pts.push(ends[1]);
                pts
            }
        };
        polyline(
            out,
            fit,
            &pts,
            "#27ae60",
            1.5,
            &format!("light {}", a.light),
        );
    }
}

/// A polyline through `pts` (in the drawing's plane) with a title.
fn polyline(out: &mut String, fit: &Fit, pts: &[[f64; 2]], stroke: &str, width: f64, title: &str) {
    let d: Vec<String> = pts
        .iter()
        .map(|p| {
            let (x, y) = fit.map(*p);
            format!("{x:.3},{y:.3}")
        })
        .collect();
    let _ = writeln!(
        out,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{width}\"><title>{title}</title></polyline>",
        d.join(" ")
    );
}

fn linear_overlay(
    out: &mut String,
    scene: &Scene,
    s: &Shadows,
    ra: &ReceiverArrangement,
    fit: &Fit,
) {
    let k = ra.axis;
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let flat = |x: [f64; 3]| [x[i], x[j]];
    let q3 = |x: &[Q; 3]| flat(x.clone().map(|c| RationalBackend::to_f64(&c)));
    let mut line =
        |pts: &[[f64; 2]], stroke: &str, title: &str| polyline(out, fit, pts, stroke, 2.0, title);
    for l in &s.linear {
        for (end, es) in l.endpoint_edges.iter().enumerate() {
            for e in es.iter().filter(|e| e.receiver == ra.polygon) {
                let pts = [q3(e.endpoints[0].coords()), q3(e.endpoints[1].coords())];
                line(&pts, "#e67e22", &format!("light {} end {end}", l.light));
            }
        }
        for e in l.traced.iter().filter(|e| e.receiver == ra.polygon) {
            let f = |x: &[crate::num::Surd<Q>; 3]| flat(x.clone().map(|c| c.to_f64()));
            let mut pts = vec![f(&e.endpoints[0])];
            if let TraceCurve::Conic(_) = e.curve {
                let (lo, hi) = (e.interval[0].to_f64(), e.interval[1].to_f64());
                for n in 1..ARC_SAMPLES {
                    let t = lo + (hi - lo) * n as f64 / ARC_SAMPLES as f64;
                    let inside = Q::from_f64_exact(t).filter(|q| {
                        cmp_surds(&e.interval[0], &Surd::rational(q.clone())) == Ordering::Less
                            && cmp_surds(&Surd::rational(q.clone()), &e.interval[1])
                                == Ordering::Less
                    });
                    if let Some(x) = inside.and_then(|q| e.point_at(scene, &q)) {
                        pts.push(q3(&x));
                    }
                }
            }
            pts.push(f(&e.endpoints[1]));
            line(&pts, "#8e44ad", &format!("light {} traced", l.light));
        }
        for e in l.contact.iter().filter(|e| e.receiver == ra.polygon) {
            let f = |x: &[crate::num::Surd<Q>; 3]| flat(x.clone().map(|c| c.to_f64()));
            let pts = [f(&e.endpoints[0]), f(&e.endpoints[1])];
            line(&pts, "#16a085", &format!("light {} contact", l.light));
        }
        for e in l.planar.iter().filter(|e| e.edge.receiver == ra.polygon) {
            let pts = [
                q3(e.edge.endpoints[0].coords()),
                q3(e.edge.endpoints[1].coords()),
            ];
            line(&pts, "#2980b9", &format!("light {} planar", l.light));
        }
        for e in l.touch.iter().filter(|e| e.edge.receiver == ra.polygon) {
            let pts = [
                q3(e.edge.endpoints[0].coords()),
                q3(e.edge.endpoints[1].coords()),
            ];
            line(&pts, "#e67e22", &format!("light {} touch", l.light));
        }
    }
}

fn ra_flip(scene: &Scene, ra: &ReceiverArrangement) -> bool {
    // Dropping axis k maps (x_i, x_j) with (i, j) = (k+1, k+2): orientation is kept when the
    // normal's k-th coordinate is positive.
    let n = &scene.polygons[ra.polygon].normal;
    n[ra.axis] < Q::from_i64_exact(0)
}

fn colour(label: &[usize]) -> String {
    match label.first() {
        None => "#1d2430".to_string(),
        Some(&p) => {
            let h = (p as u64).wrapping_mul(2654435761) % 360;
            format!("hsl({h},55%,62%)")
        }
    }
}

/// The scene seen from a light: its six sector charts side by side (+x, −x, +y, −y, +z, −z
/// of the map's frame), faces coloured by the polygon seen (dark: background), map edges
/// stroked.
pub fn overview_svg(map: &VisibilityMap) -> String {
    let cell = 240.0;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">",
        3.0 * cell,
        2.0 * cell + 20.0,
        3.0 * cell,
        2.0 * cell + 20.0
    );
    let names = ["+x", "-x", "+y", "-y", "+z", "-z"];
    for (si, s) in map.sectors.iter().enumerate() {
        let ox = (si % 3) as f64 * cell;
        let oy = (si / 3) as f64 * (cell + 10.0);
        let m = |p: [f64; 2]| {
            (
                ox + (p[0] + 1.0) / 2.0 * (cell - 8.0) + 4.0,
                oy + (1.0 - p[1]) / 2.0 * (cell - 8.0) + 4.0,
            )
        };
        let arr = &s.arrangement;
        let pts: Vec<[f64; 2]> = (0..arr.num_vertices())
            .map(|v| approx(arr.point(v)))
            .collect();
        for f in 1..arr.num_faces() {
            let mut d = String::new();
            let mut cycles = vec![arr.face_outer(f).expect("bounded")];
            cycles.extend(arr.face_holes(f));
            for c in cycles {
                for (i, &v) in c.iter().enumerate() {
                    let (x, y) = m(pts[v]);
                    let _ = write!(d, "{}{x:.2},{y:.2} ", if i == 0 { "M" } else { "L" });
                }
                d.push_str("Z ");
            }
            let label = s.labels[f].as_deref().unwrap_or(&[]);
            let _ = writeln!(
                out,
                "<path d=\"{d}\" fill=\"{}\" fill-rule=\"evenodd\"/>",
                colour(label)
            );
        }
        for e in 0..arr.num_edges() {
            let (l, r) = arr.edge_faces(e);
            if l == 0 || r == 0 || s.labels[l] == s.labels[r] {
                continue;
            }
            let (u, v) = arr.edge_endpoints(e);
            let (x0, y0) = m(pts[u]);
            let (x1, y1) = m(pts[v]);
            let _ = writeln!(out, "<line x1=\"{x0:.2}\" y1=\"{y0:.2}\" x2=\"{x1:.2}\" y2=\"{y1:.2}\" stroke=\"#000\" stroke-width=\"1\"/>");
        }
        let _ = writeln!(
            out,
            "<text x=\"{}\" y=\"{}\" font-size=\"12\" fill=\"#fff\">{}</text>",
            ox + 8.0,
            oy + 18.0,
            names[si]
        );
    }
    out.push_str("</svg>\n");
    out
}
