//! Scenario parser: any text, and mutations of the paper's file, through
//! `Scenario::from_toml_str` (parse + validate) and a write/parse round
//! trip of whatever validates — no input may panic.
#![no_main]

#[path = "../../tests/reliability_support/bytes.rs"]
mod bytes;
#[path = "../../tests/reliability_support/toml_mutate.rs"]
mod toml_mutate;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Some((&mode, rest)) = data.split_first() {
        if mode & 1 == 0 {
            toml_mutate::parse(&toml_mutate::mutate(rest));
        } else {
            toml_mutate::parse(&String::from_utf8_lossy(rest));
        }
    }
});
