//! A YUYV (YUV 4:2:2) image as cameras of this class deliver it: two bytes per pixel, each pair
//! of pixels stored as `Y0 U Y1 V` (the two pixels share U and V).

use std::fmt;

/// One pixel's luma and chroma.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Yuv {
    pub y: u8,
    pub u: u8,
    pub v: u8,
}

/// A frame that cannot be an image of the size it claims.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    #[error("image width {0} is not even (YUYV stores pixels in pairs)")]
    OddWidth(u32),
    #[error("image of {width}×{height} is empty or too large")]
    BadSize { width: u32, height: u32 },
    #[error("frame of {width}×{height} YUYV needs {expected} bytes, got {actual}")]
    WrongLength { width: u32, height: u32, expected: usize, actual: usize },
}

/// A YUYV image.
#[derive(Clone, PartialEq, Eq)]
pub struct YuyvImage {
    width: u32,
    height: u32,
    data: Vec<u8>,
}

impl fmt::Debug for YuyvImage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "YuyvImage({}×{})", self.width, self.height)
    }
}

/// Bytes a YUYV image of this size takes, when the size is valid.
pub fn yuyv_length(width: u32, height: u32) -> Result<usize, FrameError> {
    if width % 2 != 0 {
        return Err(FrameError::OddWidth(width));
    }
    let bytes = (width as usize).checked_mul(height as usize).and_then(|pixels| pixels.checked_mul(2));
    match bytes {
        Some(bytes) if width > 0 && height > 0 && bytes <= 64 << 20 => Ok(bytes),
        _ => Err(FrameError::BadSize { width, height }),
    }
}

impl YuyvImage {
    /// An image filled with one colour.
    pub fn filled(width: u32, height: u32, colour: Yuv) -> Result<YuyvImage, FrameError> {
        let length = yuyv_length(width, height)?;
        let mut data = Vec::with_capacity(length);
        for _ in 0..length / 4 {
            data.extend_from_slice(&[colour.y, colour.u, colour.y, colour.v]);
        }
        Ok(YuyvImage { width, height, data })
    }

    /// An image from the bytes a camera delivered; refused when they do not fit the size.
    pub fn from_bytes(width: u32, height: u32, data: Vec<u8>) -> Result<YuyvImage, FrameError> {
        let expected = yuyv_length(width, height)?;
        if data.len() != expected {
            return Err(FrameError::WrongLength { width, height, expected, actual: data.len() });
        }
        Ok(YuyvImage { width, height, data })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// The raw YUYV bytes, row by row.
    pub fn bytes(&self) -> &[u8] {
        &self.data
    }

    /// The raw bytes, to render into in place (the length cannot change).
    pub fn bytes_mut(&mut self) -> &mut [u8] {
        &mut self.data
    }

    fn offset(&self, x: u32, y: u32) -> Option<usize> {
        (x < self.width && y < self.height).then(|| (y as usize * self.width as usize + (x & !1) as usize) * 2)
    }

    /// The pixel at (x, y) (column, row from the top left), or None outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<Yuv> {
        let at = self.offset(x, y)?;
        let quad = self.data.get(at..at + 4)?;
        let luma = if x % 2 == 0 { quad[0] } else { quad[2] };
        Some(Yuv { y: luma, u: quad[1], v: quad[3] })
    }

    /// Writes the pixel at (x, y); the chroma is shared with the other pixel of its pair, so the
    /// pair's U and V become this pixel's. Outside the image nothing happens.
    pub fn set_pixel(&mut self, x: u32, y: u32, colour: Yuv) {
        let Some(at) = self.offset(x, y) else { return };
        let Some(quad) = self.data.get_mut(at..at + 4) else { return };
        quad[if x % 2 == 0 { 0 } else { 2 }] = colour.y;
        quad[1] = colour.u;
        quad[3] = colour.v;
    }

    /// Writes both pixels of the pair starting at even column `x & !1`.
    pub fn set_pair(&mut self, x: u32, y: u32, left: u8, right: u8, u: u8, v: u8) {
        let Some(at) = self.offset(x, y) else { return };
        if let Some(quad) = self.data.get_mut(at..at + 4) {
            quad.copy_from_slice(&[left, u, right, v]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixels_share_chroma_in_pairs() {
        let mut image = YuyvImage::filled(4, 2, Yuv { y: 10, u: 20, v: 30 }).unwrap();
        image.set_pixel(1, 1, Yuv { y: 200, u: 90, v: 100 });
        assert_eq!(image.pixel(1, 1), Some(Yuv { y: 200, u: 90, v: 100 }));
        assert_eq!(image.pixel(0, 1), Some(Yuv { y: 10, u: 90, v: 100 }));
        assert_eq!(image.pixel(2, 1), Some(Yuv { y: 10, u: 20, v: 30 }));
        assert_eq!(image.pixel(4, 0), None);
        assert_eq!(&image.bytes()[8..12], &[10, 90, 200, 100]);
    }

    #[test]
    fn wrong_sizes_are_refused() {
        assert_eq!(YuyvImage::filled(3, 2, Yuv::default()), Err(FrameError::OddWidth(3)));
        assert!(matches!(
            YuyvImage::from_bytes(4, 2, vec![0; 15]),
            Err(FrameError::WrongLength { expected: 16, actual: 15, .. })
        ));
    }
}
