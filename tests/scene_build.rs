//! Scene builder: topology, orientation and one test per validation error (hand-built inputs;
//! expected values derived by hand, never copied from output).

use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Sign, Q};
use penumbra::scene::{Light, Scene, SceneBuilder, SceneError, SolidKind, MAX_FACE_VERTICES};

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::<Q>::from_i64(x, y, z)
}

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn dot(a: &[Q; 3], b: &[Q; 3]) -> Q {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}

fn tetra() -> (Vec<Point3<Q>>, Vec<Vec<usize>>) {
    (
        vec![p(0, 0, 0), p(1, 0, 0), p(0, 1, 0), p(0, 0, 1)],
        vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]],
    )
}

fn build_one(f: impl FnOnce(&mut SceneBuilder)) -> Result<Scene, SceneError> {
    let mut b = Scene::builder();
    f(&mut b);
    b.build()
}

#[test]
fn box_has_six_outward_quads_and_four_neighbours_each() {
    let s = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 4, 6));
    })
    .unwrap();
    assert_eq!(s.solids.len(), 1);
    assert_eq!(s.solids[0].kind, SolidKind::Box);
    assert_eq!(s.polygons.len(), 6);
    assert_eq!(s.vertices.len(), 8);
    assert_eq!(s.edges.len(), 12);
    let centre = [q(1, 1), q(2, 1), q(3, 1)];
    for (i, poly) in s.polygons.iter().enumerate() {
        assert_eq!(poly.vertices.len(), 4);
        // the face centroid minus the box centre points outwards: normal · (c - centre) > 0
        let mut c = [q(0, 1), q(0, 1), q(0, 1)];
        for v in s.polygon_points(i) {
            c = [0, 1, 2].map(|k| c[k].clone() + v.coord(k).clone() * q(1, 4));
        }
        let d = [0, 1, 2].map(|k| c[k].clone() - centre[k].clone());
        assert!(
            dot(&poly.normal, &d) > q(0, 1),
            "face {i} normal points inwards"
        );
        // the centre is behind every face, a far point in front of the face it faces
        assert_eq!(s.is_front_facing(i, &p(1, 2, 3)), Sign::Negative);
        // every vertex lies on the plane
        for v in s.polygon_points(i) {
            assert_eq!(dot(&poly.normal, v.coords()), poly.offset);
        }
    }
    assert_eq!(s.is_front_facing(5, &p(1, 2, 100)), Sign::Positive); // +z face
    assert_eq!(s.is_front_facing(5, &p(7, 7, 6)), Sign::Zero);
    // opposite faces (-x,+x), (-y,+y), (-z,+z) are the pairs (0,1), (2,3), (4,5)
    for a in 0..6 {
        let opposite = a ^ 1;
        for b in 0..6 {
            let expect = b != a && b != opposite;
            assert_eq!(s.adjacent(a, b), expect, "faces {a} {b}");
        }
        assert_eq!((0..6).filter(|&b| s.adjacent(a, b)).count(), 4);
    }
    // half-edges: polygons[0] traverses a -> b, polygons[1] b -> a
    for e in &s.edges {
        assert!(e.a < e.b);
        let traverses = |pid: usize, u: usize, v: usize| {
            let vs = &s.polygons[pid].vertices;
            (0..vs.len()).any(|i| vs[i] == u && vs[(i + 1) % vs.len()] == v)
        };
        assert!(traverses(e.polygons[0], e.a, e.b));
        assert!(traverses(e.polygons[1], e.b, e.a));
    }
    for (pid, poly) in s.polygons.iter().enumerate() {
        for (i, &eid) in poly.edges.iter().enumerate() {
            let e = &s.edges[eid];
            let (u, v) = (poly.vertices[i], poly.vertices[(i + 1) % 4]);
            assert_eq!((e.a, e.b), (u.min(v), u.max(v)));
            assert!(e.polygons.contains(&pid));
        }
    }
}

#[test]
fn lamina_has_two_opposite_faces_sharing_edges() {
    let s = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(2, 0, 0), p(2, 1, 0), p(0, 1, 0)]);
    })
    .unwrap();
    assert_eq!(s.polygons.len(), 2);
    assert_eq!(s.edges.len(), 4);
    assert_eq!(s.polygons[0].vertices, vec![0, 1, 2, 3]);
    assert_eq!(s.polygons[1].vertices, vec![3, 2, 1, 0]);
    // counter-clockwise seen from +z: face 0 faces +z, face 1 faces -z
    assert!(s.polygons[0].normal[2] > q(0, 1));
    assert!(s.polygons[1].normal[2] < q(0, 1));
    for e in &s.edges {
        let mut ps = e.polygons;
        ps.sort();
        assert_eq!(ps, [0, 1]);
    }
    assert!(s.adjacent(0, 1));
    assert_eq!(s.is_front_facing(0, &p(1, 1, 5)), Sign::Positive);
    assert_eq!(s.is_front_facing(1, &p(1, 1, 5)), Sign::Negative);
}

#[test]
fn genus_one_square_torus_has_euler_characteristic_zero() {
    // outer square [0,3]^2, hole [1,2]^2, z in [0,1]; vertex ids: ring r (0 outer, 1 inner),
    // corner i, level z -> 8 z + 4 r + i
    let o = [(0, 0), (3, 0), (3, 3), (0, 3)];
    let h = [(1, 1), (2, 1), (2, 2), (1, 2)];
    let mut vs = Vec::new();
    for z in 0..2 {
        for ring in [o, h] {
            for (x, y) in ring {
                vs.push(p(x, y, z));
            }
        }
    }
    let id = |z: usize, r: usize, i: usize| 8 * z + 4 * r + i % 4;
    let mut faces = Vec::new();
    for i in 0..4 {
        faces.push(vec![
            id(1, 0, i),
            id(1, 0, i + 1),
            id(1, 1, i + 1),
            id(1, 1, i),
        ]); // top
        faces.push(vec![
            id(0, 0, i),
            id(0, 1, i),
            id(0, 1, i + 1),
            id(0, 0, i + 1),
        ]); // bottom
        faces.push(vec![
            id(0, 0, i),
            id(0, 0, i + 1),
            id(1, 0, i + 1),
            id(1, 0, i),
        ]); // outer
        faces.push(vec![
            id(0, 1, i + 1),
            id(0, 1, i),
            id(1, 1, i),
            id(1, 1, i + 1),
        ]); // inner
    }
    let s = build_one(|b| {
        b.add_polyhedron(vs, faces);
    })
    .unwrap();
    let (v, e, f) = (
        s.vertices.len() as i64,
        s.edges.len() as i64,
        s.polygons.len() as i64,
    );
    assert_eq!((v, e, f), (16, 32, 16));
    assert_eq!(v - e + f, 0);
    // the hole is outside, the ring is inside: a light in the hole is accepted
    let mut b = Scene::builder();
    let torus = s
        .polygons
        .iter()
        .map(|p| p.vertices.clone())
        .collect::<Vec<_>>();
    b.add_polyhedron(s.vertices.clone(), torus.clone());
    b.add_light(Light::Point(Point3::new([q(3, 2), q(3, 2), q(1, 2)])));
    assert!(b.build().is_ok());
    let mut b = Scene::builder();
    b.add_polyhedron(s.vertices.clone(), torus);
    b.add_light(Light::Point(Point3::new([q(1, 2), q(3, 2), q(1, 2)])));
    assert_eq!(
        b.build().unwrap_err(),
        SceneError::LightInsideSolid { light: 0, solid: 0 }
    );
}

#[test]
fn tetrahedron_accepted() {
    let (v, f) = tetra();
    let s = build_one(|b| {
        b.add_polyhedron(v, f);
    })
    .unwrap();
    assert_eq!(
        (s.vertices.len(), s.edges.len(), s.polygons.len()),
        (4, 6, 4)
    );
}

#[test]
fn non_planar_face() {
    let e = build_one(|b| {
        b.add_box(p(5, 5, 5), p(6, 6, 6));
        b.add_lamina(vec![p(0, 0, 0), p(1, 0, 0), p(1, 1, 0), p(0, 1, 1)]);
    });
    assert_eq!(
        e.unwrap_err(),
        SceneError::NonPlanarFace { solid: 1, face: 0 }
    );
}

#[test]
fn degenerate_faces() {
    let collinear = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(1, 0, 0), p(2, 0, 0)]);
    });
    assert_eq!(
        collinear.unwrap_err(),
        SceneError::DegenerateFace { solid: 0, face: 0 }
    );
    let two = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(1, 0, 0)]);
    });
    assert_eq!(
        two.unwrap_err(),
        SceneError::DegenerateFace { solid: 0, face: 0 }
    );
    let (v, mut f) = tetra();
    f[3] = vec![1, 2];
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert_eq!(
        e.unwrap_err(),
        SceneError::DegenerateFace { solid: 0, face: 3 }
    );
}

#[test]
fn self_intersecting_faces() {
    let bowtie = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(2, 2, 0), p(2, 0, 0), p(0, 1, 0)]);
    });
    assert_eq!(
        bowtie.unwrap_err(),
        SceneError::SelfIntersectingFace { solid: 0, face: 0 }
    );
    // a spike folding back along its incoming edge: (0,0) (2,0) (1,0)... area is nonzero
    let fold = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(4, 0, 0), p(2, 0, 0), p(2, 2, 0)]);
    });
    assert_eq!(
        fold.unwrap_err(),
        SceneError::SelfIntersectingFace { solid: 0, face: 0 }
    );
    // a non-convex simple polygon (an L shape) with a straight-through vertex is fine
    let ok = build_one(|b| {
        b.add_lamina(vec![
            p(0, 0, 0),
            p(1, 0, 0),
            p(2, 0, 0),
            p(2, 1, 0),
            p(1, 1, 0),
            p(1, 2, 0),
            p(0, 2, 0),
        ]);
    });
    assert!(ok.is_ok());
}

#[test]
fn repeated_vertices() {
    let (v, mut f) = tetra();
    f[3] = vec![1, 2, 2, 3];
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert_eq!(
        e.unwrap_err(),
        SceneError::RepeatedVertex {
            solid: 0,
            face: 3,
            vertex: 2
        }
    );
    let lamina = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(1, 0, 0), p(0, 0, 0), p(0, 1, 0)]);
    });
    assert_eq!(
        lamina.unwrap_err(),
        SceneError::RepeatedVertex {
            solid: 0,
            face: 0,
            vertex: 2
        }
    );
}

#[test]
fn vertex_out_of_range() {
    let (v, mut f) = tetra();
    f[2] = vec![0, 3, 7];
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert_eq!(
        e.unwrap_err(),
        SceneError::VertexOutOfRange {
            solid: 0,
            face: 2,
            index: 7
        }
    );
}

#[test]
fn non_manifold_edge() {
    let (mut v, mut f) = tetra();
    v.push(p(1, -1, -1));
    f.push(vec![0, 1, 4]);
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert_eq!(
        e.unwrap_err(),
        SceneError::NonManifoldEdge {
            solid: 0,
            a: 0,
            b: 1
        }
    );
}

#[test]
fn open_mesh() {
    let (v, mut f) = tetra();
    f.pop(); // drop the slanted face 1 2 3
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert_eq!(
        e.unwrap_err(),
        SceneError::OpenMesh {
            solid: 0,
            a: 1,
            b: 2
        }
    );
}

#[test]
fn inconsistent_orientation() {
    let (v, mut f) = tetra();
    f[0].reverse(); // bottom 0 1 2 now traverses 0->1 like face [0,1,3]
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert!(matches!(
        e.unwrap_err(),
        SceneError::InconsistentOrientation { solid: 0, .. }
    ));
}

#[test]
fn inverted_orientation() {
    let (v, mut f) = tetra();
    for face in &mut f {
        face.reverse();
    }
    let e = build_one(|b| {
        b.add_polyhedron(v, f);
    });
    assert_eq!(e.unwrap_err(), SceneError::InvertedOrientation { solid: 0 });
}

#[test]
fn inverted_boxes() {
    let flat = build_one(|b| {
        b.add_box(p(0, 0, 0), p(1, 0, 1));
    });
    assert_eq!(
        flat.unwrap_err(),
        SceneError::InvertedBox { solid: 0, axis: 1 }
    );
    let swapped = build_one(|b| {
        b.add_box(p(0, 0, 0), p(1, 1, 1));
        b.add_box(p(3, 5, 5), p(2, 6, 6));
    });
    assert_eq!(
        swapped.unwrap_err(),
        SceneError::InvertedBox { solid: 1, axis: 0 }
    );
}

#[test]
fn boxes_stacked_face_to_face_touch() {
    let s = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 2, 2));
        b.add_box(p(0, 0, 2), p(2, 2, 4)); // same footprint
        b.add_box(p(1, 1, 4), p(3, 3, 5)); // half overlapping footprint
        b.add_box(p(2, 0, 0), p(3, 1, 1)); // beside the first, sharing part of a face
        b.add_box(p(3, 1, 1), p(4, 2, 2)); // meeting the previous along an edge
        b.add_box(p(4, 2, 2), p(5, 3, 3)); // and this one at a vertex
    });
    assert!(s.is_ok(), "{:?}", s.err());
}

#[test]
fn overlapping_boxes_interpenetrate() {
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 2, 2));
        b.add_box(p(10, 10, 10), p(11, 11, 11));
        b.add_box(p(1, 1, 1), p(3, 3, 3));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 2 });
    // overlapping by a rational sliver
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(1, 1, 1));
        b.add_box(Point3::new([q(999, 1000), q(0, 1), q(0, 1)]), p(2, 1, 1));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
}

#[test]
fn box_inside_box_interpenetrates() {
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(10, 10, 10));
        b.add_box(p(4, 4, 4), p(5, 5, 5));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // inside and touching the big box's faces from within: same orientation on a shared face
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(4, 4, 4));
        b.add_box(p(0, 0, 0), p(1, 1, 1));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // identical boxes
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(1, 1, 1));
        b.add_box(p(0, 0, 0), p(1, 1, 1));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
}

#[test]
fn tetrahedron_inside_box_and_crossing() {
    let (v, f) = tetra();
    // the tetrahedron (edge 1) well inside a box: caught though no faces meet
    let inside: Vec<Point3<Q>> = v
        .iter()
        .map(|x| Point3::new([0, 1, 2].map(|k| x.coord(k).clone() + q(1, 1))))
        .collect();
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(5, 5, 5));
        b.add_polyhedron(inside, f.clone());
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // its apex poking into a box from below
    let poke: Vec<Point3<Q>> = v
        .iter()
        .map(|x| {
            Point3::new([
                x.coord(0).clone(),
                x.coord(1).clone(),
                x.coord(2).clone() - q(1, 2),
            ])
        })
        .collect();
    let e = build_one(|b| {
        b.add_polyhedron(poke.clone(), f.clone());
        b.add_box(p(-5, -5, 0), p(5, 5, 1));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // the same tetrahedron touching the box only with its apex: fine
    let e = build_one(|b| {
        b.add_polyhedron(poke, f);
        b.add_box(p(-5, -5, 1), p(5, 5, 2)); // apex (0,0,1/2) below z = 1
        b.add_box(Point3::new([q(0, 1), q(0, 1), q(1, 2)]), p(1, 1, 1)); // apex at its corner
    });
    assert!(e.is_ok(), "{:?}", e.err());
}

#[test]
fn laminae_and_boxes() {
    let sq = |z: Q| {
        vec![
            Point3::new([q(0, 1), q(0, 1), z.clone()]),
            Point3::new([q(2, 1), q(0, 1), z.clone()]),
            Point3::new([q(2, 1), q(2, 1), z.clone()]),
            Point3::new([q(0, 1), q(2, 1), z]),
        ]
    };
    // lying flat on the box's top face: touching
    let ok = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 2, 1));
        b.add_lamina(sq(q(1, 1)));
    });
    assert!(ok.is_ok());
    // bigger than the face, still in its plane: touching
    let ok = build_one(|b| {
        b.add_box(p(0, 0, 0), p(1, 1, 1));
        b.add_lamina(vec![p(-1, -1, 1), p(3, -1, 1), p(3, 3, 1), p(-1, 3, 1)]);
    });
    assert!(ok.is_ok());
    // standing on the top face (perpendicular, touching along a segment)
    let ok = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 2, 1));
        b.add_lamina(vec![p(0, 1, 1), p(2, 1, 1), p(2, 1, 3), p(0, 1, 3)]);
    });
    assert!(ok.is_ok());
    // cutting through the box
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 2, 1));
        b.add_lamina(sq(q(1, 2)));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // wholly inside the box
    let e = build_one(|b| {
        b.add_lamina(vec![p(1, 1, 1), p(2, 1, 1), p(1, 2, 1)]);
        b.add_box(p(0, 0, 0), p(3, 3, 3));
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // poking in only with a corner region
    let e = build_one(|b| {
        b.add_box(p(0, 0, 0), p(2, 2, 2));
        b.add_lamina(vec![p(1, 1, 1), p(5, 1, 1), p(5, 5, 1)]);
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
}

#[test]
fn laminae_crossing_and_touching() {
    let horizontal = vec![p(0, 0, 0), p(4, 0, 0), p(4, 4, 0), p(0, 4, 0)];
    // a vertical lamina through the middle of the horizontal one: crossing
    let e = build_one(|b| {
        b.add_lamina(horizontal.clone());
        b.add_lamina(vec![p(2, -1, -1), p(2, 5, -1), p(2, 5, 1), p(2, -1, 1)]);
    });
    assert_eq!(e.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    // vertical lamina standing on the horizontal one (T): touching
    let ok = build_one(|b| {
        b.add_lamina(horizontal.clone());
        b.add_lamina(vec![p(2, 1, 0), p(2, 3, 0), p(2, 3, 2), p(2, 1, 2)]);
    });
    assert!(ok.is_ok());
    // sharing an edge at an angle: touching
    let ok = build_one(|b| {
        b.add_lamina(horizontal.clone());
        b.add_lamina(vec![p(4, 0, 0), p(4, 4, 0), p(6, 4, 3), p(6, 0, 3)]);
    });
    assert!(ok.is_ok());
    // crossing the plane outside the other polygon: no contact
    let ok = build_one(|b| {
        b.add_lamina(horizontal.clone());
        b.add_lamina(vec![p(5, 0, -1), p(5, 4, -1), p(5, 4, 1), p(5, 0, 1)]);
    });
    assert!(ok.is_ok());
    // coplanar overlapping laminae are allowed (a degenerate family)
    let ok = build_one(|b| {
        b.add_lamina(horizontal.clone());
        b.add_lamina(vec![p(1, 1, 0), p(6, 1, 0), p(6, 6, 0), p(1, 6, 0)]);
    });
    assert!(ok.is_ok());
    // a triangle whose vertex pierces the square's interior from below, the triangle's
    // plane crossing the square: only the vertex (2,2,0) meets it -> touching
    let ok = build_one(|b| {
        b.add_lamina(horizontal.clone());
        b.add_lamina(vec![p(2, 2, 0), p(1, 1, -2), p(3, 1, -2)]);
    });
    assert!(ok.is_ok());
}

#[test]
fn lights_inside_on_and_outside() {
    let cube = |b: &mut SceneBuilder| {
        b.add_box(p(0, 0, 0), p(2, 2, 2));
    };
    let with = |l: Light| {
        build_one(|b| {
            cube(b);
            b.add_light(Light::Point(p(10, 10, 10)));
            b.add_light(l);
        })
    };
    let inside = SceneError::LightInsideSolid { light: 1, solid: 0 };
    assert_eq!(with(Light::Point(p(1, 1, 1))).unwrap_err(), inside);
    assert!(with(Light::Point(p(1, 1, 2))).is_ok()); // on the top face
    assert!(with(Light::Point(p(2, 2, 2))).is_ok()); // at a vertex
    assert!(with(Light::Point(p(2, 1, 2))).is_ok()); // on an edge
    assert!(with(Light::Point(Point3::new([q(1, 3), q(1, 7), q(-1, 100)]))).is_ok());
    // a linear light through the box with both ends outside
    assert_eq!(
        with(Light::Linear([p(-1, 1, 1), p(3, 1, 1)])).unwrap_err(),
        inside
    );
    // along the top face, and along an edge: on the boundary
    assert!(with(Light::Linear([p(-1, 1, 2), p(3, 1, 2)])).is_ok());
    assert!(with(Light::Linear([p(0, 0, -1), p(0, 0, 3)])).is_ok());
    // one end inside
    assert_eq!(
        with(Light::Linear([p(1, 1, 1), p(1, 1, 5)])).unwrap_err(),
        inside
    );
    // an area light cutting the box with all vertices outside
    let cut = vec![p(-1, -1, 1), p(3, -1, 1), p(3, 3, 1), p(-1, 3, 1)];
    assert_eq!(with(Light::Area(cut)).unwrap_err(), inside);
    // an area light lying on the top face
    let on = vec![p(0, 0, 2), p(1, 0, 2), p(1, 1, 2)];
    assert!(with(Light::Area(on)).is_ok());
    // lights on laminae are fine
    let ok = build_one(|b| {
        b.add_lamina(vec![p(0, 0, 0), p(4, 0, 0), p(0, 4, 0)]);
        b.add_light(Light::Point(p(1, 1, 0)));
    });
    assert!(ok.is_ok());
}

#[test]
fn degenerate_lights() {
    let with = |l: Light| {
        build_one(|b| {
            b.add_light(l);
        })
    };
    let is_degenerate = |r: Result<Scene, SceneError>| {
        matches!(r, Err(SceneError::DegenerateLight { light: 0, .. }))
    };
    assert!(is_degenerate(with(Light::Linear([p(1, 2, 3), p(1, 2, 3)]))));
    assert!(is_degenerate(with(Light::Area(vec![
        p(0, 0, 0),
        p(1, 1, 1)
    ]))));
    assert!(is_degenerate(with(Light::Area(vec![
        p(0, 0, 0),
        p(1, 1, 1),
        p(2, 2, 2)
    ]))));
    assert!(is_degenerate(with(Light::Area(vec![
        p(0, 0, 0),
        p(1, 0, 0),
        p(1, 1, 0),
        p(0, 1, 1)
    ]))));
    assert!(with(Light::Linear([p(0, 0, 0), p(0, 0, 1)])).is_ok());
    assert!(with(Light::Area(vec![p(0, 0, 5), p(1, 0, 5), p(0, 1, 5)])).is_ok());
}

#[test]
fn too_large_face() {
    let pts: Vec<Point3<Q>> = (0..=MAX_FACE_VERTICES as i64)
        .map(|i| p(i, i * i, 0))
        .collect();
    let e = build_one(|b| {
        b.add_lamina(pts);
    });
    assert!(
        matches!(e.unwrap_err(), SceneError::TooLarge { limit, .. } if limit == MAX_FACE_VERTICES)
    );
}

#[test]
fn error_messages_name_the_element() {
    let e = SceneError::NonPlanarFace { solid: 3, face: 5 }.to_string();
    assert!(e.contains("solid 3") && e.contains("face 5"), "{e}");
    let e = SceneError::Interpenetrating { a: 1, b: 4 }.to_string();
    assert!(e.contains('1') && e.contains('4'), "{e}");
    let e = SceneError::LightInsideSolid { light: 2, solid: 7 }.to_string();
    assert!(e.contains("light 2") && e.contains("solid 7"), "{e}");
}
