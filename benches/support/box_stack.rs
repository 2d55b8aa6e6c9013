//! The public discontinuity-meshing benchmark's box stack
//! (`../shared/testdata/discontinuitymesh/box-stack.obj`, read from beside the repository),
//! shared by the benches and the report examples (`#[path]`-included).

/// The OBJ text of `box-stack.obj`.
pub fn box_stack_obj() -> String {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/testdata/discontinuitymesh/box-stack.obj"
    );
    std::fs::read_to_string(path).expect("box-stack.obj in ../shared/testdata")
}
