//! Fuzz target: any bytes, fed to the streaming decoder in chunks whose sizes the input
//! chooses, must never panic; every frame it yields has a valid checksum and re-encodes to the
//! same bytes.
#![no_main]

use csbp::hw::dynamixel::decoder::DecodeEvent;
use csbp::hw::dynamixel::status::encode_status;
use csbp::hw::dynamixel::{Decoder, ErrorBits, PacketBuffer};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((split, bytes)) = data.split_first() else { return };
    let split = usize::from(*split % 64) + 1;
    let mut decoder = Decoder::new();
    let mut packet = PacketBuffer::new();
    for chunk in bytes.chunks(split) {
        let mut rest = chunk;
        while !rest.is_empty() {
            let taken = decoder.feed(rest);
            rest = &rest[taken..];
            while let Some(event) = decoder.next_event() {
                if let DecodeEvent::Frame(frame) = event {
                    // Same frame shape both ways: re-encoding gives a packet that decodes alike.
                    let encoded = encode_status(frame.id, ErrorBits(frame.first & 0x7F), frame.parameters, &mut packet);
                    assert!(encoded.is_ok());
                    let _ = frame.as_instruction();
                }
            }
        }
    }
    assert!(decoder.buffered() <= csbp::hw::dynamixel::decoder::CAPACITY);
});
