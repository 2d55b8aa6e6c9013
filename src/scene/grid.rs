//! The public discontinuity-meshing benchmark's scene recipe (`testdata/discontinuitymesh/`):
//! an N × N grid of box stacks, under a point or a linear light; and a grid of boxes under a
//! linear light (the linear-light benchmarks, `docs/bench/linear-light.md`).

use super::build::SceneBuilder;
use super::error::SceneError;
use super::mesh::{parse_obj, parse_off};
use crate::kernel::Point3;
use crate::num::{RationalBackend, Q};

/// A mesh: exact vertices and faces as 0-based vertex indices.
pub type Mesh = (Vec<Point3<Q>>, Vec<Vec<usize>>);

/// Reads OBJ text into exact vertices and 0-based faces (`file` names it in errors), as the
/// scene's `{"mesh": ...}` loader does.
pub fn read_obj(text: &str, file: &str) -> Result<Mesh, SceneError> {
    parse_obj(text, file)
}

/// Reads OFF text into exact vertices and 0-based faces (`file` names it in errors), as the
/// scene's `{"mesh": ...}` loader does for `.off` files.
///
/// ```
/// use penumbra::scene::grid::read_off;
/// let (v, f) = read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off").unwrap();
/// assert_eq!((v.len(), f), (3, vec![vec![0, 1, 2]]));
/// assert!(read_off("OFF\n1 0\n0 0\n", "bad.off").is_err());
/// ```
pub fn read_off(text: &str, file: &str) -> Result<Mesh, SceneError> {
    parse_off(text, file)
}

/// Adds the benchmark's grid of step `n` to `builder`: `n × n` copies of the mesh, copy
/// `(i, j)` rotated about the y axis by `((67 i + 79 j) mod 4)` quarter turns (exact) and
/// translated by `(10 i, 0, 10 j)`. With `box-stack.obj` that is `48 n²` faces.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// use penumbra::scene::{grid::add_box_stack_grid, Scene};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // A unit cube as the "stack": 2 × 2 copies, 10 apart.
/// let v: Vec<_> = (0..8).map(|i| p(i & 1, (i >> 1) & 1, (i >> 2) & 1)).collect();
/// let f = vec![vec![0, 2, 3, 1], vec![4, 5, 7, 6], vec![0, 1, 5, 4], vec![2, 6, 7, 3], vec![0, 4, 6, 2], vec![1, 3, 7, 5]];
/// let mut b = Scene::builder();
/// add_box_stack_grid(&mut b, &v, &f, 2);
/// assert_eq!(b.build().unwrap().polygons.len(), 24);
/// ```
pub fn add_box_stack_grid(
    builder: &mut SceneBuilder,
    vertices: &[Point3<Q>],
    faces: &[Vec<usize>],
    n: usize,
) {
    for i in 0..n {
        for j in 0..n {
            let quarter = (67 * i + 79 * j) % 4;
            let moved: Vec<Point3<Q>> = vertices
                .iter()
                .map(|v| {
                    let [x, y, z] = v.coords();
                    let (x, z) = match quarter {
                        0 => (x.clone(), z.clone()),
                        1 => (z.clone(), -x.clone()),
                        2 => (-x.clone(), -z.clone()),
                        _ => (-z.clone(), x.clone()),
                    };
                    Point3::new([
                        x + Q::from_i64_exact(10 * i as i64),
                        y.clone(),
                        z + Q::from_i64_exact(10 * j as i64),
                    ])
                })
                .collect();
            builder.add_mesh(moved, faces.to_vec());
        }
    }
}

/// The benchmark scene of step `n` built from `box-stack.obj`'s text: the grid, and a point
/// light standing in for the benchmark's distant sun — along the sun direction (azimuth 210°,
/// elevation 65°: `(cos e sin a, sin e, −cos e cos a)` ≈ (−0.211, 0.906, 0.366), to three
/// decimals) 200 units from the grid's centre.
pub fn box_stack_benchmark(obj_text: &str, n: usize) -> Result<super::Scene, SceneError> {
    let mut b = super::Scene::builder();
    let at = box_stack_grid_and_sun(&mut b, obj_text, n)?;
    b.add_light(super::Light::Point(at(0)));
    b.build()
}

/// The benchmark scene of step `n` as published: the grid under the benchmark's sun, a
/// distant area light (azimuth 210°, elevation 65°, `"up": "y"`, angular diameter 32.25
/// arcminutes) as a regular polygon of `sides` directions (the `sun` helper of the scene
/// file, `super::sun`: rational directions, exactly those doubles).
pub fn box_stack_sun_benchmark(
    obj_text: &str,
    n: usize,
    sides: usize,
) -> Result<super::Scene, SceneError> {
    let mut b = super::Scene::builder();
    let (vs, fs) = read_obj(obj_text, "box-stack.obj")?;
    add_box_stack_grid(&mut b, &vs, &fs, n);
    b.add_light(super::Light::DistantArea(benchmark_sun(sides).directions()));
    b.build()
}

/// The box-stack benchmark's sun with `sides` sides.
pub fn benchmark_sun(sides: usize) -> super::sun::Sun {
    super::sun::Sun {
        azimuth_deg: 210.0,
        elevation_deg: 65.0,
        diameter_arcmin: 32.25,
        sides,
        up: super::sun::Up::Y,
    }
}

/// The box-stack grid of step `n` under a linear light: the segment of length 10 along x
/// centred where [`box_stack_benchmark`] puts its point light.
pub fn box_stack_linear_benchmark(obj_text: &str, n: usize) -> Result<super::Scene, SceneError> {
    let mut b = super::Scene::builder();
    let at = box_stack_grid_and_sun(&mut b, obj_text, n)?;
    b.add_light(super::Light::Linear([at(-5), at(5)]));
    b.build()
}

/// Adds the grid; returns the sun point shifted by `dx` along x.
fn box_stack_grid_and_sun(
    b: &mut SceneBuilder,
    obj_text: &str,
    n: usize,
) -> Result<impl Fn(i64) -> Point3<Q>, SceneError> {
    let (vs, fs) = read_obj(obj_text, "box-stack.obj")?;
    add_box_stack_grid(b, &vs, &fs, n);
    let c = 5 * (n as i64 - 1);
    // Exact decimals: centre (c, 0, c) + 200 · (−0.211, 0.906, 0.366).
    let q =
        |whole: i64, thousandths: i64| Q::from_i64_exact(whole) + Q::from_ratio(thousandths, 1000);
    Ok(move |dx: i64| Point3::new([q(c + dx, -42200), q(0, 181200), q(c, 73200)]))
}

/// `k × k` unit boxes of heights 1 to 3, 3 apart, on a floor, under a slanted linear light
/// of length about 4 above the grid's corner (crossing some face planes).
///
/// ```
/// use penumbra::scene::grid::boxes_under_linear_light;
/// let s = boxes_under_linear_light(2).unwrap();
/// assert_eq!(s.polygons.len(), 2 + 4 * 6);
/// ```
pub fn boxes_under_linear_light(k: i64) -> Result<super::Scene, SceneError> {
    let mut b = super::Scene::builder();
    let e = 3 * k + 2;
    b.add_lamina(vec![
        Point3::from_i64(-4, -4, 0),
        Point3::from_i64(e, -4, 0),
        Point3::from_i64(e, e, 0),
        Point3::from_i64(-4, e, 0),
    ]);
    for i in 0..k {
        for j in 0..k {
            let h = 1 + (i + 2 * j) % 3;
            b.add_box(
                Point3::from_i64(3 * i, 3 * j, 0),
                Point3::from_i64(3 * i + 1, 3 * j + 1, h),
            );
        }
    }
    let p = |x: i64, y: i64, z: i64| {
        Point3::new([
            Q::from_ratio(x, 7),
            Q::from_ratio(y, 7),
            Q::from_ratio(z, 7),
        ])
    };
    b.add_light(super::Light::Linear([p(-10, -17, 61), p(18, -3, 66)]));
    b.build()
}
