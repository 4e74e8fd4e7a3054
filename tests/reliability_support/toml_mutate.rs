//! Mutations of a valid scenario file for the parser's fuzz target
//! (`scenario_toml`) and property test (`tests/reliability_config.rs`): the
//! paper's `scenarios/paper.toml` with bytes, numbers, keys and lines
//! replaced, so that most inputs get past the TOML syntax into validation.
#![allow(dead_code)]

use super::bytes::Bytes;
use auv_formation::config::Scenario;

/// The paper's scenario file.
pub const PAPER: &str = include_str!("../../scenarios/paper.toml");

const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-0.0",
    "0",
    "1e308",
    "-1e308",
    "5e-324",
    "1e-300",
    "-1",
    "18446744073709551615",
    "9223372036854775807",
    "-9223372036854775808",
    "[]",
    "[1.0]",
    "[nan, nan, nan]",
    "\"\"",
    "\"leader\"",
    "\"follower\"",
    "true",
    "{}",
    "[[vehicles]]",
    "[[obstacles]]",
    "[faults]",
    "[[faults.stuck_actuators]]",
    "dropout_probability = 0.5",
    "= 1",
    "\n",
    "#",
    "'",
    "\"\"\"",
    "role = \"leader\"",
    "offset = [1e308, 0, 0]",
];

/// Apply up to four mutations chosen by `data` to the paper's file.
pub fn mutate(data: &[u8]) -> String {
    let mut b = Bytes::new(data);
    let mut text = PAPER.to_string();
    let rounds = 1 + b.below(4);
    for _ in 0..rounds {
        let len = text.len();
        if len == 0 {
            break;
        }
        // a char boundary at or after a random position
        let mut at = (b.u32() as usize) % len;
        while !text.is_char_boundary(at) {
            at += 1;
        }
        let end_of = |s: &str, from: usize| {
            s[from..]
                .find(|c: char| c.is_whitespace() || c == ',' || c == ']')
                .map_or(s.len(), |k| from + k)
        };
        match b.below(10) {
            0 => {
                let tok = TOKENS[b.below(TOKENS.len())];
                let end = end_of(&text, at);
                text.replace_range(at..end, tok);
            }
            1 => {
                let tok = TOKENS[b.below(TOKENS.len())];
                text.insert_str(at, tok);
            }
            2 => {
                let end = (at + 1 + b.below(16)).min(len);
                let mut end = end;
                while !text.is_char_boundary(end) {
                    end += 1;
                }
                text.replace_range(at..end, "");
            }
            3 => {
                // a line duplicated elsewhere
                let lines: Vec<&str> = text.lines().collect();
                let l = lines[b.below(lines.len())].to_string();
                text.insert_str(at, &format!("\n{l}\n"));
            }
            4..=7 => {
                // a number replaced by another number (keeps the syntax)
                if let Some(k) = text[at..].find(|c: char| c.is_ascii_digit()) {
                    let s = at + k;
                    let e = end_of(&text, s);
                    let v = b.f64_in(-1e4, 1e4);
                    text.replace_range(s..e, &format!("{v:?}"));
                }
            }
            8 => {
                let raw = [b.u8()];
                text.insert_str(at, &String::from_utf8_lossy(&raw));
            }
            _ => {
                // a number replaced by a special one (NaN, inf, huge, …)
                if let Some(k) = text[at..].find(|c: char| c.is_ascii_digit()) {
                    let s = at + k;
                    let e = end_of(&text, s);
                    let tok = TOKENS[b.below(10)];
                    text.replace_range(s..e, tok);
                }
            }
        }
    }
    text
}

/// Parse and validate `text`; a scenario that passes must also write back
/// to TOML that parses to the same scenario (checked by the caller via the
/// return value). Panics are the failures the callers look for.
pub fn parse(text: &str) -> Option<Scenario> {
    let s = Scenario::from_toml_str(text).ok()?;
    let again = s.to_toml_string().expect("a valid scenario writes to TOML");
    let back = Scenario::from_toml_str(&again).expect("a written scenario parses again");
    assert_eq!(
        back.to_toml_string().expect("write"),
        again,
        "write → parse → write is stable"
    );
    Some(s)
}
