//! Helpers shared by the integration tests.

#![allow(dead_code)]

#[cfg(feature = "render")]
pub mod snapshot;
