use penumbra::kernel::Point2;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, visible_parts, LightDelimiter, Options};
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let r: usize = std::env::args().nth(2).unwrap().parse().unwrap();
    let scene = Scene::load(std::path::Path::new(&path)).unwrap();
    let s = scene_shadows(
        &scene,
        &Options {
            threads: Some(1),
            ..Default::default()
        },
    )
    .unwrap();
    let Light::Linear([a, b]) = &scene.lights[0] else {
        panic!()
    };
    let ra = &s.receivers[r];
    let poly = &scene.polygons[r];
    println!(
        "receiver {r}: solid {} face {} normal {:?} axis {}",
        poly.solid,
        poly.face,
        poly.normal.clone().map(|c| c.to_f64()),
        ra.axis
    );
    for e in [16usize, 17, 18, 19, 28, 29, 30, 31] {
        let ed = &scene.edges[e];
        println!(
            "edge {e}: {:?} -> {:?} polys {:?}",
            scene.vertices[ed.a].coords().clone().map(|c| c.to_string()),
            scene.vertices[ed.b].coords().clone().map(|c| c.to_string()),
            ed.polygons
        );
    }
    println!(
        "arrangement: V {} E {} F {}, curves: {}",
        ra.arrangement.num_vertices(),
        ra.arrangement.num_edges(),
        ra.arrangement.num_faces(),
        ra.arrangement.curve_faces().is_some()
    );
    println!("linear edges on it: {:?}", ra.linear);
    for k in 0..ra.faces.len() {
        let x = ra.sample_point(&scene, k);
        let parts = visible_parts(&scene, r, &x, a.coords(), b.coords());
        let show: Vec<_> = parts
            .iter()
            .map(|p| {
                (
                    p.from.to_f64(),
                    p.to.to_f64(),
                    p.delimiters.clone().map(|d| match d {
                        LightDelimiter::Edges(e) => format!("E{e:?}"),
                        o => format!("{o:?}"),
                    }),
                )
            })
            .collect();
        println!(
            "face {} at {:?}: {:?}",
            ra.faces[k].face,
            x.clone().map(|c| c.to_f64()),
            show
        );
    }
    // a grid of points on the receiver
    let pts: Vec<Point2<Q>> = scene
        .polygon_points(r)
        .map(|p| penumbra::kernel::drop_axis(p.coords(), ra.axis))
        .collect();
    println!(
        "corners {:?}",
        pts.iter()
            .map(|p| p.coords().clone().map(|c| c.to_f64()))
            .collect::<Vec<_>>()
    );
    let n = 12;
    for i in 1..n {
        for j in 1..n {
            let u = Q::from_ratio(i, n);
            let v = Q::from_ratio(j, n);
            let lo = [0, 1].map(|k| pts.iter().map(|p| p.coords()[k].clone()).min().unwrap());
            let hi = [0, 1].map(|k| pts.iter().map(|p| p.coords()[k].clone()).max().unwrap());
            let x2 = [
                lo[0].clone()
                    + (hi[0].clone() - lo[0].clone()) * u.clone()
                    + Q::from_ratio(1, 1000003),
                lo[1].clone()
                    + (hi[1].clone() - lo[1].clone()) * v.clone()
                    + Q::from_ratio(1, 999983),
            ];
            let loc = ra.arrangement.locate(&x2);
            let x = ra.lift(&scene, &Point2::new(x2.clone()));
            let parts = visible_parts(&scene, r, &x, a.coords(), b.coords());
            let d: Vec<_> = parts
                .iter()
                .map(|p| {
                    p.delimiters.clone().map(|d| match d {
                        LightDelimiter::Edges(e) => format!("E{e:?}"),
                        o => format!("{o:?}"),
                    })
                })
                .collect();
            println!(
                "{:?} {:?} {:?}",
                x2.clone().map(|c| (c.to_f64() * 1000.0).round() / 1000.0),
                loc,
                d
            );
        }
    }
}
