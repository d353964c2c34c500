//! Fuzz target: any bytes on the line of an emulated chain must never panic it, and what it
//! answers is always well-formed status packets.
#![no_main]

use std::time::Duration;

use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::dynamixel::decoder::DecodeEvent;
use csbp::hw::dynamixel::Decoder;
use csbp::hw::servo::ServoModel;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut chain = EmulatedChain::new(&[(0, ServoModel::Rx28), (1, ServoModel::Ax12), (2, ServoModel::Rx64)]);
    let mut replies = Vec::new();
    for chunk in data.chunks(17) {
        chain.handle(chunk, &mut replies);
        chain.step(Duration::from_millis(3));
    }
    let mut decoder = Decoder::new();
    let mut rest = replies.as_slice();
    while !rest.is_empty() {
        let taken = decoder.feed(rest);
        rest = &rest[taken..];
        while let Some(event) = decoder.next_event() {
            assert!(matches!(event, DecodeEvent::Frame(_)), "damaged answer {event:?}");
        }
    }
});
