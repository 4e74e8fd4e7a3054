//! Call-sequence drivers shared by the property tests (`tests/reliability_*.rs`)
//! and the fuzz targets (`fuzz/fuzz_targets/`): each turns a byte string
//! into a program of calls and checks the properties after every call.
#![allow(dead_code)]

pub mod bytes;
pub mod ffi_calls;
pub mod fmi_calls;
pub mod toml_mutate;
