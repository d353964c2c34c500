//! A labelled frame: a camera image and, per pixel, the colour class it shows (from the renderer,
//! which knows what it drew, or painted by a person), the input of colour calibration.
//!
//! The labelled-frame file (`*.lfrm`), version 1, little-endian:
//!
//! | bytes | what |
//! |---|---|
//! | 8 | magic `CSBPLFRM` |
//! | 2 | format version, 1 |
//! | 4 + 4 | width and height (pixels; the width even) |
//! | 8 + 8 | head pan and tilt at exposure (radians, f64) |
//! | 2·w·h | the image, YUYV |
//! | w·h | the labels, one byte per pixel row by row: the `ColourClass` value, or 255 for a pixel without a label |

use std::path::{Path, PathBuf};

use crate::hw::camera::{ColourClass, FrameError, HeadJoints, YuyvImage};

pub const MAGIC: &[u8; 8] = b"CSBPLFRM";
pub const VERSION: u16 = 1;
/// The stored value of a pixel without a label.
pub const NO_LABEL: u8 = 255;
const HEADER: usize = 8 + 2 + 8 + 16;

/// An image and its labels.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelledFrame {
    pub image: YuyvImage,
    pub head: HeadJoints,
    /// One per pixel, row by row; None where the pixel is not labelled.
    pub labels: Vec<Option<ColourClass>>,
}

#[derive(Debug, thiserror::Error)]
pub enum LabelledFrameError {
    #[error("labelled frame {file}: cannot read it: {reason}")]
    Read { file: PathBuf, reason: std::io::Error },
    #[error("labelled frame {file}: cannot write it: {reason}")]
    Write { file: PathBuf, reason: std::io::Error },
    #[error("labelled frame {file}: refused: {reason}")]
    Corrupt { file: PathBuf, reason: String },
}

impl LabelledFrame {
    /// A frame with its labels (as many as pixels).
    pub fn new(image: YuyvImage, head: HeadJoints, labels: Vec<Option<ColourClass>>) -> Option<LabelledFrame> {
        (labels.len() == image.width() as usize * image.height() as usize).then_some(LabelledFrame {
            image,
            head,
            labels,
        })
    }

    pub fn encode(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(HEADER + self.image.bytes().len() + self.labels.len());
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&VERSION.to_le_bytes());
        bytes.extend_from_slice(&self.image.width().to_le_bytes());
        bytes.extend_from_slice(&self.image.height().to_le_bytes());
        bytes.extend_from_slice(&self.head.pan.to_le_bytes());
        bytes.extend_from_slice(&self.head.tilt.to_le_bytes());
        bytes.extend_from_slice(self.image.bytes());
        bytes.extend(self.labels.iter().map(|label| label.map_or(NO_LABEL, |class| class as u8)));
        bytes
    }

    pub fn decode(bytes: &[u8]) -> Result<LabelledFrame, String> {
        if bytes.len() < HEADER {
            return Err(format!("{} bytes is shorter than the {HEADER}-byte header", bytes.len()));
        }
        if &bytes[..8] != MAGIC {
            return Err("it does not start with the magic CSBPLFRM".into());
        }
        let version = u16::from_le_bytes([bytes[8], bytes[9]]);
        if version != VERSION {
            return Err(format!("format version {version} is not supported (this csbp reads version {VERSION})"));
        }
        let word = |at: usize| u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]);
        let float = |at: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&bytes[at..at + 8]);
            f64::from_le_bytes(b)
        };
        let (width, height) = (word(10), word(14));
        let head = HeadJoints { pan: float(18), tilt: float(26) };
        if !(head.pan.is_finite() && head.tilt.is_finite()) {
            return Err("the head angles are not numbers".into());
        }
        let image_length =
            crate::hw::camera::image::yuyv_length(width, height).map_err(|e: FrameError| e.to_string())?;
        let pixels = image_length / 2;
        let expected = HEADER + image_length + pixels;
        if bytes.len() != expected {
            return Err(format!(
                "a {width}×{height} labelled frame takes {expected} bytes, the file has {}",
                bytes.len()
            ));
        }
        let image = YuyvImage::from_bytes(width, height, bytes[HEADER..HEADER + image_length].to_vec())
            .map_err(|e| e.to_string())?;
        let mut labels = Vec::with_capacity(pixels);
        for (pixel, &value) in bytes[HEADER + image_length..].iter().enumerate() {
            labels.push(match value {
                NO_LABEL => None,
                value => Some(ColourClass::from_u8(value).ok_or_else(|| {
                    format!("pixel {pixel} has the label {value}, not a colour class (0..=8) nor {NO_LABEL}")
                })?),
            });
        }
        Ok(LabelledFrame { image, head, labels })
    }

    pub fn load(file: &Path) -> Result<LabelledFrame, LabelledFrameError> {
        let bytes =
            std::fs::read(file).map_err(|reason| LabelledFrameError::Read { file: file.to_path_buf(), reason })?;
        LabelledFrame::decode(&bytes).map_err(|reason| LabelledFrameError::Corrupt { file: file.to_path_buf(), reason })
    }

    pub fn save(&self, file: &Path) -> Result<(), LabelledFrameError> {
        std::fs::write(file, self.encode())
            .map_err(|reason| LabelledFrameError::Write { file: file.to_path_buf(), reason })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::Yuv;

    #[test]
    fn a_labelled_frame_survives_its_file_and_damage_is_refused() {
        let image = YuyvImage::filled(4, 2, Yuv { y: 90, u: 100, v: 110 }).unwrap();
        let mut labels = vec![Some(ColourClass::Field); 8];
        labels[3] = None;
        labels[5] = Some(ColourClass::Orange);
        let frame = LabelledFrame::new(image, HeadJoints { pan: 0.3, tilt: 0.4 }, labels).unwrap();
        let bytes = frame.encode();
        assert_eq!(LabelledFrame::decode(&bytes).unwrap(), frame);
        let mut bad = bytes.clone();
        *bad.last_mut().unwrap() = 77;
        assert!(LabelledFrame::decode(&bad).unwrap_err().contains("label 77"));
        assert!(LabelledFrame::decode(&bytes[..bytes.len() - 1]).unwrap_err().contains("takes"));
    }
}
