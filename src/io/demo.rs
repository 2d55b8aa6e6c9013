//! The built-in demonstration scenes of `penumbra demo`, after the paper's point-light figures.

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
];
