//! Fuzzes the mesh readers: arbitrary bytes as OBJ text and as OFF text, then the mesh through
//! `SceneBuilder::add_mesh(..).build()` (every check of `docs/scene.md`). Asserts no panic and
//! non-empty error messages.
#![no_main]

use libfuzzer_sys::fuzz_target;
use penumbra::scene::grid::{read_obj, read_off};
use penumbra::scene::Scene;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    for result in [read_obj(&text, "fuzz.obj"), read_off(&text, "fuzz.off")] {
        match result {
            Ok((vertices, faces)) => {
                if let Err(e) = Scene::builder().add_mesh(vertices, faces).build() {
                    assert!(
                        !e.to_string().trim().is_empty(),
                        "empty error message: {e:?}"
                    );
                }
            }
            Err(e) => assert!(
                !e.to_string().trim().is_empty(),
                "empty error message: {e:?}"
            ),
        }
    }
});
