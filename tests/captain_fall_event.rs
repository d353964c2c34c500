//! R-EXT-3: the fall as an event. Both paths of `csbp bench reaction` — the fall event straight
//! to the Role level, and the 2009 polling chain through Motion and Behavior statuses — turn
//! every injected fall into exactly one stand-up command on the body port (the speed is the
//! benchmark's business, not a test's).

#[test]
fn every_fall_reaches_the_stand_up_command_on_both_paths() {
    let result = csbp::bench::reaction::measure(30, 7).expect("both paths stand the robot up after every fall");
    assert_eq!(result.event_path.falls, 30);
    assert_eq!(result.polling_chain.falls, 30);
    assert!(result.event_path.p50_us > 0.0 && result.polling_chain.p50_us > 0.0);
}
