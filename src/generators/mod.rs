//! Proptest strategies for degenerate scenes (feature `proptest`), for this crate's tests and
//! for downstream users who want to test code built on the scene and shadow layers.
//!
//! Every family is a strategy of [`SceneSpec`] (plain data ready for a [`SceneBuilder`]) and
//! a strategy of validated [`Scene`]s (the same data through [`SceneSpec::build`], invalid
//! ones filtered out with `prop_filter_map`). Coordinates are small integers or halves, so
//! that touching, coplanar and collinear configurations occur all the time; the generic
//! family uses denominators of 97 instead. The families are pictured in `docs/generators.md`.
//!
//! ```
//! use penumbra::generators::grid_boxes;
//! use proptest::strategy::{Strategy, ValueTree};
//! use proptest::test_runner::TestRunner;
//! let mut runner = TestRunner::deterministic();
//! let scene = grid_boxes().new_tree(&mut runner).unwrap().current();
//! assert!(scene.solids.len() >= 2); // the floor and at least one box
//! ```

use crate::kernel::{Point3, Segment};
use crate::num::{to_ratio_string, RationalBackend, Q};
use crate::scene::{Light, Scene, SceneBuilder, SceneError};
use proptest::prelude::*;

mod generic;
pub use generic::*;

/// A closed polyhedron as data: its vertices, and its faces as vertex indices counter-clockwise
/// seen from outside ([`SceneBuilder::add_polyhedron`]).
pub type Polyhedron = (Vec<Point3<Q>>, Vec<Vec<usize>>);

/// Scene data ready for a [`SceneBuilder`]: laminae first, then boxes, then polyhedra, then
/// point lights, then linear lights.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SceneSpec {
    /// Laminae (simple planar polygons, two-sided).
    pub laminae: Vec<Vec<Point3<Q>>>,
    /// Axis-aligned boxes `[min, max]`.
    pub boxes: Vec<[Point3<Q>; 2]>,
    /// Closed convex polyhedra: vertices and faces (indices, counter-clockwise seen from
    /// outside).
    pub polyhedra: Vec<Polyhedron>,
    /// Point lights.
    pub lights: Vec<Point3<Q>>,
    /// Linear lights (segments `[a, b]`).
    pub linear: Vec<[Point3<Q>; 2]>,
}

impl SceneSpec {
    /// A builder holding the laminae, the boxes, the polyhedra and the lights, in this order.
    pub fn builder(&self) -> SceneBuilder {
        let mut b = Scene::builder();
        for l in &self.laminae {
            b.add_lamina(l.clone());
        }
        for [lo, hi] in &self.boxes {
            b.add_box(lo.clone(), hi.clone());
        }
        for (v, f) in &self.polyhedra {
            b.add_polyhedron(v.clone(), f.clone());
        }
        for l in &self.lights {
            b.add_light(Light::Point(l.clone()));
        }
        for [p, q] in &self.linear {
            b.add_light(Light::Linear([p.clone(), q.clone()]));
        }
        b
    }

    /// Every coordinate multiplied by `f` (exactly): the same scene up to scale, with the
    /// same degeneracies. With `f = 1/10` its coordinates are decimals like `0.3`, which are
    /// not doubles.
    ///
    /// ```
    /// use penumbra::generators::SceneSpec;
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{RationalBackend, Q};
    /// let s = SceneSpec { lights: vec![Point3::from_i64(3, 0, 5)], ..SceneSpec::default() };
    /// let t = s.scaled(&Q::from_ratio(1, 10));
    /// assert_eq!(t.lights[0].coord(0), &Q::from_ratio(3, 10));
    /// ```
    pub fn scaled(&self, f: &Q) -> SceneSpec {
        let s = |p: &Point3<Q>| Point3::new([0, 1, 2].map(|k| p.coord(k).clone() * f.clone()));
        SceneSpec {
            laminae: self
                .laminae
                .iter()
                .map(|l| l.iter().map(s).collect())
                .collect(),
            boxes: self.boxes.iter().map(|[a, b]| [s(a), s(b)]).collect(),
            polyhedra: self
                .polyhedra
                .iter()
                .map(|(v, f)| (v.iter().map(s).collect(), f.clone()))
                .collect(),
            lights: self.lights.iter().map(s).collect(),
            linear: self.linear.iter().map(|[a, b]| [s(a), s(b)]).collect(),
        }
    }

    /// The scene file (`docs/scene.md`) of this data, every number an exact `"p/q"` string:
    /// a drawn case saved for the command line or as a named test.
    ///
    /// ```
    /// use penumbra::generators::SceneSpec;
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{RationalBackend, Q};
    /// use penumbra::scene::Scene;
    /// let s = SceneSpec {
    ///     boxes: vec![[Point3::from_i64(0, 0, 0), Point3::from_i64(1, 1, 1)]],
    ///     lights: vec![Point3::new([Q::from_ratio(1, 3), Q::from_i64_exact(0), Q::from_i64_exact(5)])],
    ///     ..SceneSpec::default()
    /// };
    /// let text = s.to_json();
    /// assert!(text.contains(r#"{"point":["1/3","0","5"]}"#));
    /// let read = Scene::from_json_str(&text, std::path::Path::new(".")).unwrap();
    /// let built = s.build().unwrap();
    /// assert_eq!(format!("{:?}", read.vertices), format!("{:?}", built.vertices));
    /// assert_eq!(format!("{:?}", read.lights), format!("{:?}", built.lights));
    /// ```
    pub fn to_json(&self) -> String {
        use serde_json::{json, Value};
        let p = |x: &Point3<Q>| json!(x.coords().iter().map(to_ratio_string).collect::<Vec<_>>());
        let pts = |v: &[Point3<Q>]| Value::Array(v.iter().map(p).collect());
        let mut solids: Vec<Value> = self
            .laminae
            .iter()
            .map(|l| json!({"lamina": pts(l)}))
            .collect();
        solids.extend(
            self.boxes
                .iter()
                .map(|[lo, hi]| json!({"box": {"min": p(lo), "max": p(hi)}})),
        );
        solids.extend(
            self.polyhedra
                .iter()
                .map(|(v, f)| json!({"polyhedron": {"vertices": pts(v), "faces": f}})),
        );
        let mut lights: Vec<Value> = self.lights.iter().map(|l| json!({"point": p(l)})).collect();
        lights.extend(
            self.linear
                .iter()
                .map(|[a, b]| json!({"linear": [p(a), p(b)]})),
        );
        json!({"solids": solids, "lights": lights}).to_string()
    }

    /// The validated scene (see `docs/scene.md` for the checks).
    pub fn build(&self) -> Result<Scene, SceneError> {
        self.builder().build()
    }
}

/// The exact rational `n / d`.
fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn pt(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// The point `(x/2, y/2, z/2)`.
fn half(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::new([q(x, 2), q(y, 2), q(z, 2)])
}

/// The floor: the square `[-4, 4]²` at `z = 0`.
pub fn floor() -> Vec<Point3<Q>> {
    vec![pt(-4, -4, 0), pt(4, -4, 0), pt(4, 4, 0), pt(-4, 4, 0)]
}

/// The horizontal rectangle `[x0, x1] × [y0, y1]` at height `z`, counter-clockwise from above.
fn rect_z(x0: i64, y0: i64, x1: i64, y1: i64, z: i64) -> Vec<Point3<Q>> {
    vec![pt(x0, y0, z), pt(x1, y0, z), pt(x1, y1, z), pt(x0, y1, z)]
}

/// Keeps the specs that validate, as scenes.
pub fn valid(specs: impl Strategy<Value = SceneSpec>) -> impl Strategy<Value = Scene> {
    specs.prop_filter_map("scene does not validate", |s| s.build().ok())
}

/// 1–2 lights at lattice points above the scene (`|x|, |y| <= 4`, `z` in 4..=6).
fn lattice_lights() -> impl Strategy<Value = Vec<Point3<Q>>> {
    prop::collection::vec((-4i64..=4, -4i64..=4, 4i64..=6), 1..=2)
        .prop_map(|v| v.into_iter().map(|(x, y, z)| pt(x, y, z)).collect())
}

/// **Grid-snapped boxes**: the floor and 1–3 boxes with integer corners (`x, y` in -3..=2,
/// `z` in 0..=2, sides 1 or 2), lit by 1–2 lattice lights. Boxes touch, share faces, edges
/// and vertices, stand on the floor or float; interpenetrating draws are filtered out.
pub fn grid_boxes_spec() -> impl Strategy<Value = SceneSpec> {
    let boxes = prop::collection::vec(
        (
            (-3i64..=2, -3i64..=2, 0i64..=2),
            (1i64..=2, 1i64..=2, 1i64..=2),
        ),
        1..=3,
    );
    (boxes, lattice_lights()).prop_map(|(bs, lights)| SceneSpec {
        laminae: vec![floor()],
        boxes: bs
            .into_iter()
            .map(|((x, y, z), (dx, dy, dz))| [pt(x, y, z), pt(x + dx, y + dy, z + dz)])
            .collect(),
        lights,
        polyhedra: Vec::new(),
        linear: Vec::new(),
    })
}

/// [`grid_boxes_spec`], validated.
pub fn grid_boxes() -> impl Strategy<Value = Scene> {
    valid(grid_boxes_spec())
}

/// **Stacked boxes**: a column of 2–3 boxes of height 1 on the floor, each standing face to
/// face on the one below with an integer footprint (partly overlapping, equal, or
/// containing), and optionally a box touching the bottom one's `+x` face; 1–2 lights.
pub fn stacked_boxes_spec() -> impl Strategy<Value = SceneSpec> {
    let footprint = (-2i64..=1, -2i64..=1, 1i64..=2, 1i64..=2);
    (
        prop::collection::vec(footprint, 2..=3),
        any::<bool>(),
        lattice_lights(),
    )
        .prop_map(|(fs, side, lights)| {
            let mut boxes: Vec<[Point3<Q>; 2]> = fs
                .iter()
                .enumerate()
                .map(|(k, &(x, y, dx, dy))| {
                    let k = k as i64;
                    [pt(x, y, k), pt(x + dx, y + dy, k + 1)]
                })
                .collect();
            if side {
                let (x, y, dx, dy) = fs[0];
                boxes.push([pt(x + dx, y, 0), pt(x + dx + 1, y + dy, 1)]);
            }
            SceneSpec {
                laminae: vec![floor()],
                boxes,
                lights,
                polyhedra: Vec::new(),
                linear: Vec::new(),
            }
        })
}

/// [`stacked_boxes_spec`], validated.
pub fn stacked_boxes() -> impl Strategy<Value = Scene> {
    valid(stacked_boxes_spec())
}

/// **Touching and coplanar laminae**: the floor, 2–3 horizontal lattice rectangles at one
/// height `h` in 1..=2 (coplanar: overlapping, sharing edges or corners, or apart), and a
/// vertical rectangle in a plane `x = c` standing on the floor up to height `h` (touching the
/// floor along an edge, and the horizontal ones when it reaches them); 1–2 lights.
pub fn touching_laminae_spec() -> impl Strategy<Value = SceneSpec> {
    let rect = (-3i64..=2, -3i64..=2, 1i64..=2, 1i64..=2);
    (
        1i64..=2,
        prop::collection::vec(rect, 2..=3),
        (-3i64..=3, -3i64..=2, 1i64..=2),
        lattice_lights(),
    )
        .prop_map(|(h, rects, (c, y0, dy), lights)| {
            let mut laminae = vec![floor()];
            for (x, y, dx, dy) in rects {
                laminae.push(rect_z(x, y, x + dx, y + dy, h));
            }
            laminae.push(vec![
                pt(c, y0, 0),
                pt(c, y0 + dy, 0),
                pt(c, y0 + dy, h),
                pt(c, y0, h),
            ]);
            SceneSpec {
                laminae,
                boxes: Vec::new(),
                lights,
                polyhedra: Vec::new(),
                linear: Vec::new(),
            }
        })
}

/// [`touching_laminae_spec`], validated.
pub fn touching_laminae() -> impl Strategy<Value = Scene> {
    valid(touching_laminae_spec())
}

/// Candidate degenerate light positions of a box `[lo, hi]` (integer corners) on the floor
/// beside a vertical lamina: the box's vertices, the midpoints of its edges and faces, points
/// in the planes of its faces outside it, points of the floor and of its plane, and the
/// lamina's vertices and edge midpoints.
fn degenerate_positions(lo: [i64; 3], hi: [i64; 3], wall: &[Point3<Q>]) -> Vec<Point3<Q>> {
    let mut v = Vec::new();
    // Doubled coordinates: vertices, edge and face midpoints of the box.
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                let c = |a: usize, t: usize| lo[a] * (2 - t as i64) + hi[a] * t as i64;
                if [i, j, k].iter().filter(|&&t| t == 1).count() <= 2 {
                    v.push(half(c(0, i), c(1, j), c(2, k)));
                }
            }
        }
    }
    // In the planes of the box's faces, outside the box.
    v.push(half(2 * hi[0], 2 * hi[1] + 2, hi[2] + lo[2]));
    v.push(half(2 * lo[0] - 3, 2 * lo[1], 2 * hi[2]));
    v.push(half(2 * hi[0] + 1, 2 * hi[1] + 1, 2 * hi[2]));
    // On the floor, and in its plane beyond it.
    v.push(half(-5, 3, 0));
    v.push(half(11, 1, 0));
    // The wall's vertices and edge midpoints.
    for (i, a) in wall.iter().enumerate() {
        let b = &wall[(i + 1) % wall.len()];
        v.push(a.clone());
        v.push(Point3::new(
            [0, 1, 2].map(|k| (a.coord(k).clone() + b.coord(k).clone()) / q(2, 1)),
        ));
    }
    v
}

/// **Lights at degenerate positions**: the floor, a lattice box on it and a vertical lamina
/// (a wall in a plane `y = c`), lit by 1–2 lights chosen among the scene's vertices, the
/// midpoints of its edges, and points in the planes of its polygons (see the source for the
/// list). Lights inside the box are filtered out by validation; lights on its boundary stay.
pub fn degenerate_lights_spec() -> impl Strategy<Value = SceneSpec> {
    (
        (-2i64..=1, -2i64..=1, 1i64..=2, 1i64..=2, 1i64..=2),
        (-3i64..=3, -3i64..=1, 1i64..=2),
    )
        .prop_flat_map(|((x, y, dx, dy, dz), (c, x0, h))| {
            let lo = [x, y, 0];
            let hi = [x + dx, y + dy, dz];
            let wall = vec![
                pt(x0, c, 0),
                pt(x0 + 2, c, 0),
                pt(x0 + 2, c, h),
                pt(x0, c, h),
            ];
            let cands = degenerate_positions(lo, hi, &wall);
            prop::collection::vec(prop::sample::select(cands), 1..=2).prop_map(move |lights| {
                SceneSpec {
                    laminae: vec![floor(), wall.clone()],
                    boxes: vec![[pt(lo[0], lo[1], lo[2]), pt(hi[0], hi[1], hi[2])]],
                    lights,
                    polyhedra: Vec::new(),
                    linear: Vec::new(),
                }
            })
        })
}

/// [`degenerate_lights_spec`], validated.
pub fn degenerate_lights() -> impl Strategy<Value = Scene> {
    valid(degenerate_lights_spec())
}

/// **Four edges on one regulus**: four segments on distinct lattice rulings `x = a, z = a y`
/// (`a` in -3..=3) of the hyperbolic paraboloid `z = x y`, each from `y = t0` to `y = t1`
/// (`-3 <= t0 < t1 <= 3`). Their supporting lines have infinitely many transversals (the other
/// ruling, `y = b, z = b x`); the segments are stabbed exactly by the members with `b` in the
/// intersection of the four ranges `[t0, t1]`.
pub fn regulus_segments() -> impl Strategy<Value = Vec<Segment<Q>>> {
    let range = (-3i64..=2).prop_flat_map(|t0| (Just(t0), t0 + 1..=3));
    (
        prop::sample::subsequence((-3i64..=3).collect::<Vec<_>>(), 4).prop_shuffle(),
        prop::collection::vec(range, 4),
    )
        .prop_map(|(a, r)| {
            a.iter()
                .zip(r)
                .map(|(&a, (t0, t1))| Segment {
                    p: pt(a, t0, a * t0),
                    q: pt(a, t1, a * t1),
                })
                .collect()
        })
}

/// **Random generic scenes**: the floor, 1–3 boxes and a tilted triangle with coordinates
/// `n / 97` (no two coordinates equal by accident, nothing touching unless drawn so), lit by
/// 1–2 lights at generic points above; interpenetrating draws are filtered out.
pub fn generic_scene_spec() -> impl Strategy<Value = SceneSpec> {
    let coord = |lo: i64, hi: i64| (lo..=hi).prop_map(|n| q(n, 97));
    let bx = (
        (coord(-300, 200), coord(-300, 200), coord(1, 150)),
        (coord(30, 150), coord(30, 150), coord(30, 150)),
    );
    let p3 = move |zlo, zhi| {
        (coord(-350, 350), coord(-350, 350), coord(zlo, zhi))
            .prop_map(|(x, y, z)| Point3::new([x, y, z]))
    };
    (
        prop::collection::vec(bx, 1..=3),
        prop::collection::vec(p3(300, 400), 3),
        prop::collection::vec(p3(500, 700), 1..=2),
    )
        .prop_map(|(bs, tri, lights)| SceneSpec {
            laminae: vec![floor(), tri],
            boxes: bs
                .into_iter()
                .map(|((x, y, z), (dx, dy, dz))| {
                    let lo = Point3::new([x.clone(), y.clone(), z.clone()]);
                    [lo, Point3::new([x + dx, y + dy, z + dz])]
                })
                .collect(),
            lights,
            polyhedra: Vec::new(),
            linear: Vec::new(),
        })
}

/// [`generic_scene_spec`], validated.
pub fn generic_scene() -> impl Strategy<Value = Scene> {
    valid(generic_scene_spec())
}

/// **Decimal lattice**: [`grid_boxes_spec`] scaled by `1/10` — the same touching boxes and
/// lattice lights, at coordinates such as `0.3` that no double represents. Floating point
/// sees these degeneracies only up to rounding.
pub fn decimal_boxes_spec() -> impl Strategy<Value = SceneSpec> {
    grid_boxes_spec().prop_map(|s| s.scaled(&q(1, 10)))
}

/// [`decimal_boxes_spec`], validated.
pub fn decimal_boxes() -> impl Strategy<Value = Scene> {
    valid(decimal_boxes_spec())
}

/// **Linear lights along edges**: the floor and 1–2 unit lattice boxes (`x, y` in -3..=2,
/// heights 1 or 2), lit by one linear light placed on one of the four top edges of the last
/// box, chosen by `side`, from `s0` to `s1` edge lengths along it (`-2 <= s0 < s1 <= 2`):
/// the light lies along the edge, covers it, sticks out of it or only touches its end
/// (critical points at the light's ends). Variants move it off the edge: raised by one
/// unit (parallel to the edge), or tilted from above the edge down to beside the box, so
/// that it crosses the plane of the box's top face and may end in the floor's plane (face
/// critical points).
pub fn linear_lights_spec() -> impl Strategy<Value = SceneSpec> {
    (
        prop::collection::vec((-3i64..=2, -3i64..=2, 1i64..=2), 1..=2),
        0usize..4,
        (-2i64..=1).prop_flat_map(|s0| (Just(s0), s0 + 1..=2)),
        0usize..3,
    )
        .prop_map(|(bs, side, (s0, s1), variant)| {
            let &(x, y, h) = bs.last().expect("one box");
            // the top edge's start, direction and the outward normal of its side face
            let (o, d, out) = [
                ((x, y), (1, 0), (0, -1)),
                ((x + 1, y), (0, 1), (1, 0)),
                ((x + 1, y + 1), (-1, 0), (0, 1)),
                ((x, y + 1), (0, -1), (-1, 0)),
            ][side];
            let at = |s: i64, off: i64, z: i64| {
                pt(o.0 + s * d.0 + off * out.0, o.1 + s * d.1 + off * out.1, z)
            };
            let light = match variant {
                0 => [at(s0, 0, h), at(s1, 0, h)],
                1 => [at(s0, 0, h + 1), at(s1, 0, h + 1)],
                _ => [at(s0, 0, h + 1), at(s1, 1, h - 1)],
            };
            SceneSpec {
                laminae: vec![floor()],
                boxes: bs
                    .iter()
                    .map(|&(x, y, h)| [pt(x, y, 0), pt(x + 1, y + 1, h)])
                    .collect(),
                lights: Vec::new(),
                polyhedra: Vec::new(),
                linear: vec![light],
            }
        })
}

/// [`linear_lights_spec`], validated.
pub fn linear_lights() -> impl Strategy<Value = Scene> {
    valid(linear_lights_spec())
}

/// **Coincident critical points**: the floor, 1–2 unit lattice boxes beside the vertical plane
/// `y = 0` (`x` in -3..=2, `y` in 1..=2, heights 1 or 2) and their mirror images in it, lit by
/// one linear light lying in that plane, from `(x0, 0, z0)` to `(x1, 0, z1)` (`x0` in -4..=-1,
/// `x1` in 1..=4, heights 1..=3, so it may cross the boxes' top-face planes). The mirror
/// `y ↦ -y` maps the scene and the light onto themselves, so every critical point of a box
/// coincides with its mirror image's, at the same parameter exactly: two (or, with equal
/// heights, more) EV, EEE or face critical points at one parameter, on every draw that has
/// one. The shadows are mirror-symmetric as well.
pub fn mirrored_boxes_spec() -> impl Strategy<Value = SceneSpec> {
    (
        prop::collection::vec((-3i64..=2, 1i64..=2, 1i64..=2), 1..=2),
        (-4i64..=-1, 1i64..=4),
        (1i64..=3, 1i64..=3),
    )
        .prop_map(|(bs, (x0, x1), (z0, z1))| SceneSpec {
            laminae: vec![floor()],
            boxes: bs
                .iter()
                .flat_map(|&(x, y, h)| {
                    [
                        [pt(x, y, 0), pt(x + 1, y + 1, h)],
                        [pt(x, -y - 1, 0), pt(x + 1, -y, h)],
                    ]
                })
                .collect(),
            lights: Vec::new(),
            polyhedra: Vec::new(),
            linear: vec![[pt(x0, 0, z0), pt(x1, 0, z1)]],
        })
}

/// [`mirrored_boxes_spec`], validated.
pub fn mirrored_boxes() -> impl Strategy<Value = Scene> {
    valid(mirrored_boxes_spec())
}

/// The point `(a, y, a·y)` of the hyperbolic paraboloid `z = x·y`, with `a` and `y` in halves.
fn on_saddle(a: i64, y: i64) -> Point3<Q> {
    Point3::new([q(a, 2), q(y, 2), q(a * y, 4)])
}

/// **A linear light and edges on one regulus**: the floor, and 2–3 right triangles in the
/// planes `x = a` (`a` in halves, distinct, from 1/2 to 5/2) whose hypotenuses run along the
/// rulings `x = a, z = a·y` of the saddle `z = x·y`, lit by one linear light along the
/// ruling `x = 3` or `x = 7/2` of the same family (`y` from 1/2 to 3, in halves). The light
/// and every hypotenuse are lines of one regulus: every line `y = b, z = b·x` of the other
/// family meets them all, so from each light point with such a line the hypotenuses appear
/// concurrent (apparent vertices of three or more edges, at every point of an interval of the
/// light rather than at isolated critical points), their swath is the saddle itself, and its
/// section by the floor is the crossing line pair `x·y = 0` (the directrix case).
pub fn regulus_light_spec() -> impl Strategy<Value = SceneSpec> {
    let triangle = (
        1i64..=5,
        (1i64..=4).prop_flat_map(|y0| (Just(y0), y0 + 1..=6)),
        any::<bool>(),
    );
    (
        prop::collection::vec(triangle, 2..=3),
        6i64..=7,
        (1i64..=3).prop_flat_map(|y0| (Just(y0), y0 + 2..=6)),
    )
        .prop_filter("distinct planes", |(ts, _, _)| {
            ts.iter()
                .enumerate()
                .all(|(i, t)| ts[..i].iter().all(|u| u.0 != t.0))
        })
        .prop_map(|(ts, a0, (y0, y1))| SceneSpec {
            laminae: std::iter::once(floor())
                .chain(ts.iter().map(|&(a, (t0, t1), up)| {
                    // the right angle below or above the hypotenuse
                    let corner = if up { (t0, t1) } else { (t1, t0) };
                    vec![
                        on_saddle(a, t0),
                        on_saddle(a, t1),
                        Point3::new([q(a, 2), q(corner.0, 2), q(a * corner.1, 4)]),
                    ]
                }))
                .collect(),
            boxes: Vec::new(),
            lights: Vec::new(),
            polyhedra: Vec::new(),
            linear: vec![[on_saddle(a0, y0), on_saddle(a0, y1)]],
        })
}

/// [`regulus_light_spec`], validated.
pub fn regulus_light() -> impl Strategy<Value = Scene> {
    valid(regulus_light_spec())
}
