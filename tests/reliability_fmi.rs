//! Property: random FMI 2.0 call sequences against both FMU models — any
//! call in any state, any value reference, NaN and out-of-range values, any
//! step size, saved and corrupted FMU states — return fmi2OK, fmi2Warning,
//! fmi2Error or fmi2Discard as the state table allows (never fmi2Fatal, the
//! status of a panic), and move the instance as the standard says. The fuzz
//! target `fmi_calls` runs the same driver with coverage guidance.

mod reliability_support;

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 40,
        // pinned: the same cases on every run (see docs/reliability.md)
        rng_seed: proptest::test_runner::RngSeed::Fixed(3889),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_fmi_call_sequences_follow_the_state_table(data in proptest::collection::vec(any::<u8>(), 0..400)) {
        reliability_support::fmi_calls::run(&data);
    }
}

#[test]
fn programs_get_past_initialization_into_steps() {
    // a controller program: initialized, then three steps of T/2 and a
    // state save/restore (op codes and argument bytes as the driver reads them)
    let before = reliability_support::fmi_calls::successful_steps();
    let data = [1u8, 0, 1, 1, 3, 1, 1, 3, 1, 1, 17, 3, 1, 1];
    reliability_support::fmi_calls::run(&data);
    let steps = reliability_support::fmi_calls::successful_steps() - before;
    assert!(steps >= 2, "{steps} successful steps");
}
