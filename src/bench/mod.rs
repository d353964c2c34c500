//! Benchmarks behind `csbp bench …`. Each prints numbers with the baseline they compare to.

pub mod core;
pub mod hierarchy;
