//! The running robot picks up a new colour table without a restart: a thread of its own looks
//! at the robot's table file every `process.colour_table_poll_ms` (by the asset lookup a
//! restart would use: the working directory, the asset directory, the built-in copy). When the
//! file's time stamp or size changed and its bytes differ from the table in use, it is read
//! and checked (`vision::table_file::decode`: magic, version, runs, checksum):
//!
//! * a good table goes to the camera thread, which uses it from the next frame on (and says
//!   so: [`CameraNews::TableReloaded`]);
//! * a corrupt or unreadable file is refused, naming the file and the reason
//!   ([`CameraNews::TableRefused`], the robot's alarm); the robot keeps the table it has, and
//!   a later good save is picked up again.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender};
use std::sync::Arc;
use std::time::{Duration, SystemTime};

use tokio::sync::mpsc::UnboundedSender;

use super::camera_reader::CameraNews;
use crate::vision::{table_file, ColourTable};

/// Which file is watched, and how often.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TableWatch {
    /// The robot's table file as its vision config names it (e.g. `configs/vision/2009/robot1.ctab`).
    pub file: PathBuf,
    pub poll: Duration,
}

/// A checked table for the camera thread, with the file it came from.
pub type TableUpdate = (ColourTable, String);

/// The file on disk the lookup reads now, its modification time and size (None: only the
/// built-in copy, or nothing).
fn stamp(file: &Path) -> Option<(PathBuf, Option<SystemTime>, u64)> {
    let on_disk = crate::assets::resolve(file);
    let metadata = std::fs::metadata(&on_disk).ok()?;
    Some((on_disk, metadata.modified().ok(), metadata.len()))
}

/// Starts the watch on a thread of its own; it ends when `stop` is set or the camera thread is
/// gone. Refusals go straight to the robot (`news`); good tables to the receiver returned.
pub fn start(watch: TableWatch, news: UnboundedSender<CameraNews>, stop: Arc<AtomicBool>) -> Receiver<TableUpdate> {
    let (tables, updates) = std::sync::mpsc::channel();
    let file = watch.file.display().to_string();
    let spawned = std::thread::Builder::new().name("colour-table".into()).spawn(move || {
        run(&watch, &news, &tables, &stop);
    });
    if let Err(e) = spawned {
        tracing::error!("colour table {file}: cannot start the watch: {e}");
    }
    updates
}

fn run(watch: &TableWatch, news: &UnboundedSender<CameraNews>, tables: &Sender<TableUpdate>, stop: &AtomicBool) {
    let mut seen = stamp(&watch.file);
    // The bytes the vision was started with (read once more: the start-up load succeeded).
    let mut in_use = crate::assets::read_bytes(&watch.file).ok();
    loop {
        std::thread::sleep(watch.poll);
        if stop.load(Ordering::Relaxed) {
            return;
        }
        let now = stamp(&watch.file);
        if now == seen {
            continue;
        }
        seen = now;
        let name = seen.as_ref().map_or_else(|| watch.file.clone(), |(path, ..)| path.clone()).display().to_string();
        let bytes = match crate::assets::read_bytes(&watch.file) {
            Ok(bytes) => bytes,
            Err(reason) => {
                let _ = news.send(CameraNews::TableRefused(format!(
                    "colour table {name}: cannot read it: {reason}; keeping the table in use"
                )));
                continue;
            }
        };
        if in_use.as_ref() == Some(&bytes) {
            continue;
        }
        match table_file::decode(&bytes) {
            Ok(table) => {
                in_use = Some(bytes);
                if tables.send((table, name)).is_err() {
                    return;
                }
            }
            Err(reason) => {
                let _ = news.send(CameraNews::TableRefused(format!(
                    "colour table {name}: refused: {reason}; keeping the table in use"
                )));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::ColourClass;

    #[test]
    fn a_changed_table_is_handed_over_and_a_corrupt_one_is_refused_by_name() {
        let dir = std::env::temp_dir().join(format!("csbp-table-watch-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("robot1.ctab");
        let first = ColourTable::standard(ColourClass::Field);
        table_file::save(&first, &file).unwrap();
        let (news, mut inbox) = tokio::sync::mpsc::unbounded_channel();
        let stop = Arc::new(AtomicBool::new(false));
        let updates = start(TableWatch { file: file.clone(), poll: Duration::from_millis(10) }, news, stop.clone());
        std::thread::sleep(Duration::from_millis(50));

        let mut second = first.clone();
        second.set(0, ColourClass::Orange);
        table_file::save(&second, &file).unwrap();
        let (table, name) = updates.recv_timeout(Duration::from_secs(5)).unwrap();
        assert_eq!(table, second);
        assert_eq!(name, file.display().to_string());

        let mut damaged = table_file::encode(&second);
        damaged.truncate(damaged.len() - 1);
        std::fs::write(&file, damaged).unwrap();
        let deadline = std::time::Instant::now() + Duration::from_secs(5);
        let refused = loop {
            match inbox.try_recv() {
                Ok(CameraNews::TableRefused(reason)) => break reason,
                Ok(other) => panic!("only the refusal: {other:?}"),
                Err(_) if std::time::Instant::now() < deadline => std::thread::sleep(Duration::from_millis(10)),
                Err(_) => panic!("the corrupt table was not refused within 5 s"),
            }
        };
        assert!(refused.contains(&file.display().to_string()) && refused.contains("keeping"), "{refused}");
        assert!(updates.try_recv().is_err(), "a corrupt table is not handed over");
        stop.store(true, Ordering::Relaxed);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
