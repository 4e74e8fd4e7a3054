//! Property: random sequences of C ABI calls (any order, any values: NaN,
//! ±inf, NULL where a pointer may be tested, wrong lengths, indices out of
//! range) over the optimizer, plant, agent, formation and metrics handles
//! always return a status — never `AUVF_STATUS_PANIC` — with a message on
//! failure, and leave the handles usable. The fuzz target `ffi_calls` runs
//! the same driver with coverage guidance.

mod reliability_support;

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 48,
        // pinned: the same cases on every run (see docs/reliability.md)
        rng_seed: proptest::test_runner::RngSeed::Fixed(4081),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_c_abi_call_sequences_return_statuses(data in proptest::collection::vec(any::<u8>(), 0..600)) {
        reliability_support::ffi_calls::run(&data);
    }
}

#[test]
fn a_realistic_program_reaches_every_handle_s_deep_calls() {
    // the driver's calls are reachable (one that never got past creation
    // would pass the property vacuously): plant, formation, 2 agents and
    // metrics; then periods, agent periods and queries
    // (op codes and their argument bytes as the driver reads them)
    let mut data = vec![0u8, 2, 3, 0, 3, 1, 17];
    for _ in 0..3 {
        data.extend_from_slice(&[24, 25, 11]);
    }
    data.extend_from_slice(&[23, 2, 1]);
    reliability_support::ffi_calls::run(&data);
    let st = reliability_support::ffi_calls::stats();
    for f in [
        "auvf_plant_new_from_file",
        "auvf_formation_new_from_file",
        "auvf_agent_new_from_file",
        "auvf_metrics_new",
        "auvf_formation_step",
        "auvf_agent_solve",
        "auvf_agent_share_contacts",
        "auvf_metrics_record_solves",
        "auvf_plant_advance",
        "auvf_formation_faults",
    ] {
        assert!(
            st.get(f).is_some_and(|(ok, _)| *ok > 0),
            "{f}: {:?}",
            st.get(f)
        );
    }
}
