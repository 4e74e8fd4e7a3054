//! Property: the scenario parser never panics — on mutations of the paper's
//! file (bytes, numbers, keys and lines replaced: most get past the syntax
//! into validation) and on arbitrary text; whatever validates writes back
//! to TOML that parses to the same text. The fuzz target `scenario_toml`
//! checks the same with coverage guidance.

mod reliability_support;

use proptest::prelude::*;
use reliability_support::toml_mutate;

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 400,
        // pinned: the same cases on every run (see docs/reliability.md)
        rng_seed: proptest::test_runner::RngSeed::Fixed(3087),
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_paper_toml_never_panics(data in proptest::collection::vec(any::<u8>(), 0..96)) {
        toml_mutate::parse(&toml_mutate::mutate(&data));
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,200}") {
        toml_mutate::parse(&text);
    }
}

#[test]
fn the_unmutated_file_is_the_paper_scenario() {
    let s = toml_mutate::parse(toml_mutate::PAPER).expect("paper.toml validates");
    assert_eq!(s, auv_formation::config::Scenario::paper());
}

#[test]
fn mutations_reach_validation() {
    // the mutator is useful only if many mutants are valid TOML that then
    // passes or fails validation, rather than all failing on syntax; about a
    // third are (33.8 % of 5,000 on this file), so 1,000 mutants put the
    // bound of 27 % more than 4 standard deviations below the expected count
    let (mut toml_ok, mut valid) = (0, 0);
    let mut x = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..1000 {
        let data: Vec<u8> = (0..32)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x as u8
            })
            .collect();
        let text = toml_mutate::mutate(&data);
        if text.parse::<toml::Table>().is_ok() {
            toml_ok += 1;
            valid += usize::from(toml_mutate::parse(&text).is_some());
        }
    }
    assert!(
        toml_ok > 270,
        "only {toml_ok} of 1000 mutants are valid TOML"
    );
    assert!(
        valid < toml_ok,
        "no mutant fails validation ({valid} of {toml_ok})"
    );
    assert!(valid > 0, "every mutant fails validation");
}

#[test]
fn the_fault_scenarios_are_the_paper_s_with_faults_only() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/faults");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        let mut s = auv_formation::config::Scenario::load(&p).unwrap();
        assert!(!s.faults.is_empty(), "{} injects no fault", p.display());
        s.faults = Default::default();
        assert_eq!(
            s,
            auv_formation::config::Scenario::paper(),
            "{}",
            p.display()
        );
        n += 1;
    }
    assert_eq!(n, 3);
}
