//! Helpers shared by integration tests.
pub mod kernel_inputs;
pub mod raycast;
