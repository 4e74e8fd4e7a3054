//! FMI 2.0 call sequences against both FMU models (see
//! `tests/reliability_support/fmi_calls.rs` for the calls and the
//! properties checked).
#![no_main]

#[path = "../../tests/reliability_support/bytes.rs"]
mod bytes;
#[path = "../../tests/reliability_support/ffi_calls.rs"]
mod ffi_calls;
#[path = "../../tests/reliability_support/fmi_calls.rs"]
mod fmi_calls;

libfuzzer_sys::fuzz_target!(|data: &[u8]| fmi_calls::run(data));
