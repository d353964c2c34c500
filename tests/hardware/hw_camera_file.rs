//! Recorded camera frames: a written sequence reads back frame for frame; a damaged frame is one
//! error naming the file, the frame's index and what was expected, and the frames after it are
//! still read.

use std::io::Cursor;
use std::time::Duration;

use csbp::clock::Timestamp;
use csbp::hw::camera::frame_file::HEADER_BYTES;
use csbp::hw::camera::{
    CameraError, CameraFrame, FrameFileReader, FrameFileWriter, FrameProblem, FrameSource, HeadJoints, Yuv, YuyvImage,
};

fn frame(index: u8) -> CameraFrame {
    let mut image = YuyvImage::filled(8, 4, Yuv { y: 10 * index, u: 100 + index, v: 200 - index }).unwrap();
    image.set_pixel(3, 2, Yuv { y: 255, u: index, v: 7 });
    CameraFrame {
        exposure: Timestamp(Duration::from_micros(83_333 * u64::from(index) + 17)),
        image,
        head: HeadJoints { pan: 0.1 * f64::from(index) - 0.3, tilt: 0.25 },
    }
}

fn recording(frames: &[CameraFrame]) -> Vec<u8> {
    let mut writer = FrameFileWriter::new(Vec::new()).unwrap();
    for frame in frames {
        writer.write_frame(frame).unwrap();
    }
    writer.into_inner()
}

/// Every outcome of reading the recording to its end.
fn read_all(bytes: Vec<u8>) -> Vec<Result<CameraFrame, CameraError>> {
    let mut reader = FrameFileReader::new("match.frames".into(), Cursor::new(bytes)).unwrap();
    let mut out = Vec::new();
    for _ in 0..100 {
        match reader.next_frame() {
            Ok(Some(frame)) => out.push(Ok(frame)),
            Ok(None) => return out,
            Err(error) => out.push(Err(error)),
        }
    }
    panic!("the reader never ended: {out:?}");
}

/// Byte offset of frame `index`'s header in a recording of equal frames of `frame_bytes`.
fn header_at(index: usize, frame_bytes: usize) -> usize {
    8 + index * (HEADER_BYTES + frame_bytes)
}

#[test]
fn a_recording_reads_back_frame_for_frame() {
    let frames: Vec<CameraFrame> = (0..4).map(frame).collect();
    let read = read_all(recording(&frames));
    let read: Vec<CameraFrame> = read.into_iter().map(Result::unwrap).collect();
    assert_eq!(read, frames);
    // And through a file on disk.
    let path = std::env::temp_dir().join(format!("csbp-frames-{}.bin", std::process::id()));
    let mut writer = FrameFileWriter::create(&path).unwrap();
    for frame in &frames {
        writer.write_frame(frame).unwrap();
    }
    writer.flush().unwrap();
    drop(writer);
    let mut reader = FrameFileReader::open(&path).unwrap();
    assert_eq!(reader.next_frame().unwrap(), Some(frames[0].clone()));
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn a_truncated_frame_is_one_error_and_the_next_frame_is_still_read() {
    let frames: Vec<CameraFrame> = (0..3).map(frame).collect();
    let size = frames[0].image.bytes().len();
    let mut bytes = recording(&frames);
    // Frame 1 loses 10 bytes of its pixels: its header still claims the full size.
    let cut = header_at(1, size) + HEADER_BYTES + 5;
    bytes.drain(cut..cut + 10);
    let read = read_all(bytes);
    assert_eq!(read.len(), 3, "{read:?}");
    assert_eq!(read[0].as_ref().unwrap(), &frames[0]);
    let error = read[1].as_ref().unwrap_err();
    assert_eq!(error.index, 1);
    assert_eq!(error.problem, FrameProblem::Truncated { expected: size, got: size - 10 });
    let message = error.to_string();
    assert!(
        message.contains("match.frames") && message.contains("frame 1") && message.contains("expected 64 bytes"),
        "{message}"
    );
    assert_eq!(read[2].as_ref().unwrap(), &frames[2]);
}

#[test]
fn a_wrongly_sized_or_foreign_frame_is_skipped() {
    let frames: Vec<CameraFrame> = (0..3).map(frame).collect();
    let size = frames[0].image.bytes().len();
    let mut bytes = recording(&frames);
    // Frame 0 claims to be 10×4 (80 bytes) but carries 64: the sizes disagree.
    bytes[header_at(0, size) + 8] = 10;
    // Frame 1 is in another pixel format.
    bytes[header_at(1, size) + 4..header_at(1, size) + 8].copy_from_slice(b"MJPG");
    let read = read_all(bytes);
    assert_eq!(read.len(), 3, "{read:?}");
    assert_eq!(
        read[0].as_ref().unwrap_err().problem,
        FrameProblem::WrongSize { width: 10, height: 4, expected: 80, got: 64 }
    );
    let foreign = read[1].as_ref().unwrap_err();
    assert_eq!(foreign.problem, FrameProblem::UnsupportedFormat { found: "MJPG".into() });
    assert!(foreign.to_string().contains("expected \"YUYV\""), "{foreign}");
    assert_eq!(read[2].as_ref().unwrap(), &frames[2]);
}

#[test]
fn garbage_between_frames_and_a_cut_off_end_are_reported() {
    let frames: Vec<CameraFrame> = (0..2).map(frame).collect();
    let size = frames[0].image.bytes().len();
    let mut bytes = recording(&frames);
    let between = header_at(1, size);
    bytes.splice(between..between, b"noise!".iter().copied());
    // The last frame is cut off in its pixels (the recorder died).
    bytes.truncate(bytes.len() - 3);
    let read = read_all(bytes);
    assert_eq!(read.len(), 3, "{read:?}");
    assert_eq!(read[0].as_ref().unwrap(), &frames[0]);
    assert!(matches!(read[1].as_ref().unwrap_err().problem, FrameProblem::NoHeader { skipped: 6, .. }), "{read:?}");
    assert_eq!(read[2].as_ref().unwrap_err().problem, FrameProblem::Truncated { expected: size, got: size - 3 });
    // Not a recording at all: refused when opened.
    let refused = FrameFileReader::new("photo.jpg".into(), Cursor::new(b"\xff\xd8\xff\xe0 JFIF".to_vec()));
    let error = refused.err().unwrap();
    assert!(error.to_string().contains("photo.jpg") && error.to_string().contains("CSBPCAM1"), "{error}");
}
