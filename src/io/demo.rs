//! The built-in demonstration scenes of `penumbra demo`, after the paper's point- and
//! linear-light figures.

/// A built-in scene: its name (the output sub-directory) and its JSON text.
pub struct DemoScene {
    /// Directory name and title.
    pub name: &'static str,
    /// What it shows.
    pub about: &'static str,
    /// The scene JSON (`docs/scene.md`).
    pub json: &'static str,
}

/// The demo scenes.
pub const DEMOS: &[DemoScene] = &[
    DemoScene {
        name: "two-tetrahedra",
        about: "Fig. 7: two tetrahedra under a point light; the nearer casts on the farther and both on the floor",
        json: include_str!("../../examples/scenes/two-tetrahedra.json"),
    },
    DemoScene {
        name: "boxes",
        about: "Figs. 5 and 9: boxes stacked face to face on a floor and a tilted lamina; one light at a box's top vertex (the paper's favourite place), one above",
        json: include_str!("../../examples/scenes/boxes.json"),
    },
    DemoScene {
        name: "linear-short",
        about: "Fig. 10: a short linear light with no critical point; the endpoints' edges and the segments traced by the box's vertices",
        json: include_str!("../../examples/scenes/linear-short.json"),
    },
    DemoScene {
        name: "linear-tetrahedra",
        about: "Figs. 11-14 and 17: the two tetrahedra of Fig. 7 under a linear light; EV and face critical points, the endpoints' edges, traced edges, edges cast at planar critical points",
        json: include_str!("../../examples/scenes/linear-tetrahedra.json"),
    },
    DemoScene {
        name: "linear-face",
        about: "Figs. 15 and 18: EEE critical points (four-edge stabbers), conic arcs traced by apparent vertices, and a face critical point where the light crosses the box's top plane",
        json: include_str!("../../examples/scenes/linear-face.json"),
    },
    DemoScene {
        name: "area-triangle",
        about: "Fig. 20: a triangular area light over one rectangular blocker; umbra, penumbrae and lit faces, every mesh vertex inside the floor of degree 4",
        json: include_str!("../../examples/scenes/area-triangle.json"),
    },
    DemoScene {
        name: "area-box",
        about: "Fig. 23: a quadrilateral area light over a box on the floor; the three sets: edges cast from the light's vertices (VE), from its edges (EV), and from inside it (the box's vertices and edges aligned, its faces seen edge-on)",
        json: include_str!("../../examples/scenes/area-box.json"),
    },
    DemoScene {
        name: "area-eee",
        about: "Interior critical conics (paper §4): a quadrilateral area light over a tower and a bar whose edges, with a light edge or with each other, are seen aligned three at a time (EEE); their shadow edges are exact conic arcs",
        json: include_str!("../../examples/scenes/area-eee.json"),
    },
    DemoScene {
        name: "sun",
        about: "Lights at infinity, exactly: a distant point light (parallel shadows) and a 6-sided sun 5 degrees across (a polygon of directions); each computed as a finite light in its own exact projective frame",
        json: include_str!("../../examples/scenes/sun.json"),
    },
];
