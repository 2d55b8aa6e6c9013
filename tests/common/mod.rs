//! Helpers shared by integration tests.
pub mod backproj;
pub mod cli;
pub mod kernel_inputs;
pub mod mirror;
pub mod raycast;
pub mod scenes;
pub mod sweep;
