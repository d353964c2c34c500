//! The colour table: its file survives a round trip, known pixels get their class, damaged or
//! foreign files are refused at load with the file and the reason, the shipped tables load.

use std::path::Path;

use csbp::hw::camera::ColourClass;
use csbp::vision::table_file::{self, TableFileError, TableFormatError};
use csbp::vision::{hand_made::hand_made_table, ChannelBits, ColourTable, VisionConfig};
use csbp::vocabulary::robot::Generation;
use sha2::{Digest, Sha256};

use crate::painter;

fn scratch(name: &str) -> std::path::PathBuf {
    let directory = std::env::temp_dir().join(format!("csbp-vision-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    directory.join(name)
}

#[test]
fn a_table_file_round_trips_and_classifies_known_pixels() {
    let mut table = hand_made_table();
    // A calibrated cell the rules would not give: a dull orange.
    let dull = painter::yuv(150.0, 110.0, 60.0);
    table.set(table.index(dull.y, dull.u, dull.v), ColourClass::Orange);
    let file = scratch("round_trip.ctab");
    table_file::save(&table, &file).unwrap();
    let loaded = table_file::load(&file).unwrap();
    assert_eq!(loaded, table);
    for (colour, class) in [
        (painter::orange(), ColourClass::Orange),
        (painter::yellow(), ColourClass::Yellow),
        (painter::blue(), ColourClass::Blue),
        (painter::green(), ColourClass::Field),
        (painter::white(), ColourClass::White),
        (painter::dark(), ColourClass::Dark),
        (painter::magenta(), ColourClass::Magenta),
        (painter::background(), ColourClass::Unknown),
        (dull, ColourClass::Orange),
    ] {
        assert_eq!(loaded.classify_yuv(colour), class, "{colour:?}");
    }
}

fn refused(bytes: &[u8], name: &str) -> (String, TableFormatError) {
    let file = scratch(name);
    std::fs::write(&file, bytes).unwrap();
    match table_file::load(&file) {
        Err(error @ TableFileError::Corrupt { .. }) => {
            let message = error.to_string();
            assert!(message.contains(&file.display().to_string()), "{message}");
            let TableFileError::Corrupt { reason, .. } = error else { unreachable!() };
            (message, reason)
        }
        other => panic!("{name}: {other:?}"),
    }
}

/// The bytes with their checksum made right again (a writer's bug, not a damaged disk).
fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
    let body = bytes.len() - 32;
    let checksum = Sha256::digest(&bytes[..body]);
    bytes[body..].copy_from_slice(&checksum);
    bytes
}

#[test]
fn corrupt_table_files_are_refused_with_the_file_and_the_reason() {
    let table = ColourTable::standard(ColourClass::Field);
    let good = table_file::encode(&table);
    let (message, reason) = refused(b"GIF89a not a table at all, just some bytes here....", "foreign.ctab");
    assert_eq!(reason, TableFormatError::BadMagic);
    assert!(message.contains("magic"), "{message}");
    assert!(matches!(refused(&good[..good.len() - 3], "truncated.ctab").1, TableFormatError::WrongLength { .. }));
    let mut flipped = good.clone();
    flipped[19] ^= 0x40;
    assert_eq!(refused(&flipped, "flipped.ctab").1, TableFormatError::Checksum);
    let mut version = good.clone();
    version[8] = 7;
    assert_eq!(refused(&resealed(version), "version.ctab").1, TableFormatError::UnsupportedVersion(7));
    let mut class = good.clone();
    class[18] = 42;
    assert!(matches!(refused(&resealed(class), "class.ctab").1, TableFormatError::UnknownClass { value: 42, .. }));
    let mut short = good.clone();
    short[19] = 0; // the one run now covers only 2^16·… cells less than the table
    short[20] = 0;
    assert!(matches!(refused(&resealed(short), "short.ctab").1, TableFormatError::WrongCellCount { .. }));
    let mut bits = good;
    bits[10] = 9;
    assert!(matches!(refused(&resealed(bits), "bits.ctab").1, TableFormatError::BadBits { y: 9, .. }));
    let missing = table_file::load(Path::new("configs/vision/2009/robot9.ctab")).unwrap_err();
    assert!(matches!(missing, TableFileError::Read { .. }) && missing.to_string().contains("robot9.ctab"));
}

#[test]
fn every_robot_has_a_shipped_table_that_loads_and_knows_the_rendered_colours() {
    let config = VisionConfig::shipped().unwrap();
    let colours = csbp::sim::config::SimConfig::defaults().unwrap().render.colours;
    for generation in [Generation::Gen2009, Generation::Gen2008] {
        for number in 1..=3 {
            let file = config.colour_table_file(generation, number);
            let table = table_file::load(&file).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(table.bits(), ChannelBits::STANDARD);
            for class in ColourClass::ALL {
                assert_eq!(table.classify_yuv(colours.of(class)), class, "{}: {class:?}", file.display());
            }
        }
    }
}
