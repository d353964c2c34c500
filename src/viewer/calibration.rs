//! The colour calibration of a real robot's camera, as the viewer's calibration page does it:
//! the latest camera frame (from a camera, a frame file or the simulated camera), the colour
//! table being edited, and the edits the page asks for — the YUV values of the pixels in a
//! rectangle of the frame the page showed go to one colour class — and saving the table to its
//! `*.ctab` file. Every request is checked here; a bad one is refused with what was wrong.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::hw::camera::{CameraFrame, ColourClass};
use crate::vision::{table_file, ColourTable};

/// The page's edit: assign the pixels of the rectangle from (`x0`, `y0`) to (`x1`, `y1`)
/// (corners in either order, both inside) of frame number `frame` to class `class`.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Assign {
    pub frame: u64,
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
    pub class: String,
}

/// What an edit changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Assigned {
    pub pixels: usize,
    /// Table cells that had another class before.
    pub cells_changed: usize,
}

/// Why the page's request was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CalibrationError {
    #[error("no camera frame yet from {0}")]
    NoFrame(String),
    #[error("the edit is for frame {asked}, the page shows frame {current} now: freeze the image before editing")]
    OtherFrame { asked: u64, current: u64 },
    #[error("class {0:?} is not a colour class; one of: {1}")]
    UnknownClass(String, String),
    #[error("the rectangle ({x0}, {y0})–({x1}, {y1}) is not inside the {width}×{height} image")]
    OutsideImage { x0: u32, y0: u32, x1: u32, y1: u32, width: u32, height: u32 },
    #[error("{0}")]
    Save(String),
}

/// The calibration state: the frame shown, the table edited, where it is saved.
#[derive(Debug, Clone)]
pub struct Calibration {
    pub source_name: String,
    pub table_file: PathBuf,
    pub table: ColourTable,
    frame: Option<CameraFrame>,
    frame_number: u64,
    frozen: bool,
    edits: u64,
    saved: bool,
    source_error: Option<String>,
}

/// What the page shows about the calibration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CalibrationState {
    pub source: String,
    pub table_file: String,
    /// The frame shown (0: none yet).
    pub frame: u64,
    pub width: u32,
    pub height: u32,
    pub frozen: bool,
    pub edits: u64,
    /// Every edit is in the table file.
    pub saved: bool,
    pub classes: Vec<String>,
    /// The camera's latest error while it delivers no frames (a robot gone, a garbled stream).
    pub source_error: Option<String>,
}

/// The name the page uses for a class (the table files' snake case).
pub fn class_name(class: ColourClass) -> String {
    serde_json::to_value(class).ok().and_then(|v| v.as_str().map(str::to_string)).unwrap_or_default()
}

fn class_named(name: &str) -> Result<ColourClass, CalibrationError> {
    ColourClass::ALL.iter().copied().find(|&c| class_name(c) == name).ok_or_else(|| {
        let names: Vec<String> = ColourClass::ALL.iter().map(|&c| class_name(c)).collect();
        CalibrationError::UnknownClass(name.to_string(), names.join(", "))
    })
}

impl Calibration {
    /// Edits `table`, saved to `table_file`, with frames from `source_name`.
    pub fn new(source_name: impl Into<String>, table: ColourTable, table_file: &Path) -> Calibration {
        Calibration {
            source_name: source_name.into(),
            table_file: table_file.to_path_buf(),
            table,
            frame: None,
            frame_number: 0,
            frozen: false,
            edits: 0,
            saved: true,
            source_error: None,
        }
    }

    /// The camera's latest error (None: frames come).
    pub fn set_source_error(&mut self, error: Option<String>) {
        self.source_error = error;
    }

    /// A new frame from the camera; ignored (false) while the image is frozen.
    pub fn offer(&mut self, frame: CameraFrame) -> bool {
        if self.frozen && self.frame.is_some() {
            return false;
        }
        self.frame = Some(frame);
        self.frame_number += 1;
        true
    }

    /// Holds the frame shown (for editing) or lets new frames in again.
    pub fn freeze(&mut self, frozen: bool) {
        self.frozen = frozen;
    }

    pub fn frame(&self) -> Option<&CameraFrame> {
        self.frame.as_ref()
    }

    pub fn state(&self) -> CalibrationState {
        let (width, height) = self.frame.as_ref().map_or((0, 0), |f| (f.image.width(), f.image.height()));
        CalibrationState {
            source: self.source_name.clone(),
            table_file: self.table_file.display().to_string(),
            frame: self.frame_number,
            width,
            height,
            frozen: self.frozen,
            edits: self.edits,
            saved: self.saved,
            classes: ColourClass::ALL.iter().map(|&c| class_name(c)).collect(),
            source_error: self.source_error.clone(),
        }
    }

    /// Assigns the YUV values of the rectangle's pixels to the class.
    pub fn assign(&mut self, edit: &Assign) -> Result<Assigned, CalibrationError> {
        let class = class_named(&edit.class)?;
        let Some(frame) = &self.frame else { return Err(CalibrationError::NoFrame(self.source_name.clone())) };
        if edit.frame != self.frame_number {
            return Err(CalibrationError::OtherFrame { asked: edit.frame, current: self.frame_number });
        }
        let image = &frame.image;
        let (width, height) = (image.width(), image.height());
        if edit.x0.max(edit.x1) >= width || edit.y0.max(edit.y1) >= height {
            let Assign { x0, y0, x1, y1, .. } = *edit;
            return Err(CalibrationError::OutsideImage { x0, y0, x1, y1, width, height });
        }
        let mut cells = BTreeSet::new();
        let mut pixels = 0;
        for y in edit.y0.min(edit.y1)..=edit.y0.max(edit.y1) {
            for x in edit.x0.min(edit.x1)..=edit.x0.max(edit.x1) {
                if let Some(colour) = image.pixel(x, y) {
                    cells.insert(self.table.index(colour.y, colour.u, colour.v));
                    pixels += 1;
                }
            }
        }
        let mut cells_changed = 0;
        for &cell in &cells {
            if self.table.cells().get(cell) != Some(&class) {
                self.table.set(cell, class);
                cells_changed += 1;
            }
        }
        self.edits += 1;
        self.saved &= cells_changed == 0;
        Ok(Assigned { pixels, cells_changed })
    }

    /// Writes the table to its file: to a file beside it, then renamed over it, so that a robot
    /// watching the file (`process_per_robot::table_watch`) never reads half a table.
    pub fn save(&mut self) -> Result<PathBuf, CalibrationError> {
        let mut partial = self.table_file.clone().into_os_string();
        partial.push(".saving");
        let partial = PathBuf::from(partial);
        table_file::save(&self.table, &partial).map_err(|e| CalibrationError::Save(e.to_string()))?;
        std::fs::rename(&partial, &self.table_file).map_err(|e| {
            let _ = std::fs::remove_file(&partial);
            CalibrationError::Save(format!("colour table {}: cannot write it: {e}", self.table_file.display()))
        })?;
        self.saved = true;
        Ok(self.table_file.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clock::Timestamp;
    use crate::hw::camera::{HeadJoints, Yuv, YuyvImage};

    fn frame() -> CameraFrame {
        let mut image = YuyvImage::filled(8, 4, Yuv { y: 90, u: 100, v: 100 }).unwrap();
        image.set_pair(2, 1, 170, 170, 60, 210);
        CameraFrame { exposure: Timestamp::ZERO, image, head: HeadJoints::default() }
    }

    fn edit(frame: u64, class: &str) -> Assign {
        Assign { frame, x0: 3, y0: 1, x1: 2, y1: 1, class: class.into() }
    }

    #[test]
    fn an_edit_assigns_the_pixels_colours_and_nothing_else() {
        let mut calibration =
            Calibration::new("test", ColourTable::standard(ColourClass::Unknown), Path::new("/nonexistent/t.ctab"));
        assert_eq!(calibration.assign(&edit(1, "orange")), Err(CalibrationError::NoFrame("test".into())));
        calibration.offer(frame());
        let done = calibration.assign(&edit(1, "orange")).unwrap();
        assert_eq!(done, Assigned { pixels: 2, cells_changed: 1 });
        assert_eq!(calibration.table.classify(170, 60, 210), ColourClass::Orange);
        assert_eq!(calibration.table.classify(90, 100, 100), ColourClass::Unknown);
        assert!(!calibration.state().saved);
    }

    #[test]
    fn bad_edits_say_what_is_wrong() {
        let mut calibration =
            Calibration::new("test", ColourTable::standard(ColourClass::Unknown), Path::new("/nonexistent/t.ctab"));
        calibration.offer(frame());
        let unknown = calibration.assign(&edit(1, "purple")).unwrap_err().to_string();
        assert!(unknown.contains("\"purple\"") && unknown.contains("orange"), "{unknown}");
        let outside = Assign { x1: 8, ..edit(1, "field") };
        assert!(calibration.assign(&outside).unwrap_err().to_string().contains("8×4"));
        calibration.offer(frame());
        assert_eq!(calibration.assign(&edit(1, "field")), Err(CalibrationError::OtherFrame { asked: 1, current: 2 }));
        calibration.freeze(true);
        assert!(!calibration.offer(frame()), "a frozen image keeps its frame");
        assert!(calibration.save().unwrap_err().to_string().contains("/nonexistent/t.ctab"));
    }
}
