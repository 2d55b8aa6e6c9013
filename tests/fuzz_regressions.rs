//! Inputs found by the fuzz targets, kept as regression tests (the bytes inline).

use penumbra::num::{parse_rational, Q};
use penumbra::scene::grid::read_obj;

/// `scene_mesh` (CI run of 2026-12-14): an over-long number whose 40th byte falls inside a
/// multi-byte character panicked while the `TooLarge` message was truncated.
#[test]
fn too_large_number_message_with_multibyte_text() {
    let mut text = "-324E9029/99~9".to_string();
    text.push_str(&"\u{ffff}".repeat(40));
    let long = format!("1{}", "0".repeat(3000)) + "\u{e9}\u{e9}";
    for t in [text.as_str(), long.as_str()] {
        if let Err(e) = parse_rational::<Q>(t) {
            assert!(!e.to_string().is_empty());
        }
    }
    // The crash input itself, as OBJ text.
    let mut obj = b"\x0cv\x0c-02E68\x0c-324E9029/99~9".to_vec();
    obj.extend(std::iter::repeat_n(0xffu8, 64));
    let text = String::from_utf8_lossy(&obj);
    if let Err(e) = read_obj(&text, "crash.obj") {
        assert!(!e.to_string().is_empty());
    }
    // A too-large decimal whose 40th byte is inside 'é' (2 bytes): digits then é's.
    let t = format!("{}{}", "9".repeat(39), "\u{e9}".repeat(2000));
    if let Err(e) = parse_rational::<Q>(&t) {
        assert!(!e.to_string().is_empty());
    }
}
