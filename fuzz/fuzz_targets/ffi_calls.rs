//! C ABI call sequences (see `tests/reliability_support/ffi_calls.rs` for
//! the calls and the properties checked).
#![no_main]

#[path = "../../tests/reliability_support/bytes.rs"]
mod bytes;
#[path = "../../tests/reliability_support/ffi_calls.rs"]
mod ffi_calls;

libfuzzer_sys::fuzz_target!(|data: &[u8]| ffi_calls::run(data));
