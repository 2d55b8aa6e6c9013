//! Layer 7 — input/output of the command-line tool.
pub mod stab_json;
