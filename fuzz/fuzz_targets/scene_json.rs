//! Fuzzes the scene reader: arbitrary bytes as scene JSON (UTF-8 text through
//! `Scene::from_json_str`, other bytes through `Scene::load` on a temporary file) must never
//! panic, and every error must display a non-empty message.
#![no_main]

use libfuzzer_sys::fuzz_target;
use penumbra::scene::Scene;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let result = match std::str::from_utf8(data) {
        // Mesh references resolve in a directory that does not exist: `Io` errors.
        Ok(text) => Scene::from_json_str(text, Path::new("/nonexistent/penumbra-fuzz")),
        Err(_) => {
            let path =
                std::env::temp_dir().join(format!("penumbra-fuzz-{}.json", std::process::id()));
            std::fs::write(&path, data).expect("write temp file");
            let r = Scene::load(&path);
            let _ = std::fs::remove_file(&path);
            assert!(
                matches!(r, Err(penumbra::scene::SceneError::NotUtf8 { .. })),
                "non-UTF-8 bytes must be NotUtf8: {r:?}"
            );
            r
        }
    };
    if let Err(e) = result {
        assert!(
            !e.to_string().trim().is_empty(),
            "empty error message: {e:?}"
        );
    }
});
