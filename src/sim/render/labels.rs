//! The truth behind a rendered image: per pixel the colour class it really shows and which
//! object of the scene it belongs to (for colour calibration and for tests of the vision).

use serde::{Deserialize, Serialize};

use crate::hw::camera::ColourClass;
use crate::world::percepts::GoalColour;

/// Which object a pixel shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum SceneObject {
    /// Nothing of the field: beyond the carpet, above the field, or outside the lens's view.
    #[default]
    Background,
    /// The green carpet.
    Carpet,
    /// A painted line or the centre circle.
    Line,
    Ball,
    /// A goal post, the crossbar or the goal's walls of this colour.
    Goal(GoalColour),
    /// The pole on the side of the goal of this colour (its colour at top and bottom).
    Pole(GoalColour),
    /// The robot at this index of the scene's robots.
    Robot(u16),
}

/// Per pixel (row by row from the top left) the true colour class and object.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelImage {
    width: u32,
    height: u32,
    classes: Vec<ColourClass>,
    objects: Vec<SceneObject>,
}

impl LabelImage {
    pub(super) fn new(width: u32, height: u32) -> LabelImage {
        let pixels = width as usize * height as usize;
        LabelImage {
            width,
            height,
            classes: vec![ColourClass::Unknown; pixels],
            objects: vec![SceneObject::Background; pixels],
        }
    }

    /// The classes and objects to write, row by row.
    pub(super) fn parts_mut(&mut self) -> (&mut [ColourClass], &mut [SceneObject]) {
        (&mut self.classes, &mut self.objects)
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour classes, row by row.
    pub fn classes(&self) -> &[ColourClass] {
        &self.classes
    }

    /// The objects, row by row.
    pub fn objects(&self) -> &[SceneObject] {
        &self.objects
    }

    fn index(&self, x: u32, y: u32) -> Option<usize> {
        (x < self.width && y < self.height).then(|| y as usize * self.width as usize + x as usize)
    }

    pub fn class(&self, x: u32, y: u32) -> Option<ColourClass> {
        self.classes.get(self.index(x, y)?).copied()
    }

    pub fn object(&self, x: u32, y: u32) -> Option<SceneObject> {
        self.objects.get(self.index(x, y)?).copied()
    }

    /// How many pixels show `object`.
    pub fn count(&self, object: SceneObject) -> usize {
        self.objects.iter().filter(|&&o| o == object).count()
    }

    /// The pixels showing `object`: their centroid (pixel centres) and bounding box
    /// (min x, min y, max x, max y, inclusive), or None when none does.
    pub fn extent(&self, object: SceneObject) -> Option<ObjectExtent> {
        let mut extent: Option<ObjectExtent> = None;
        let (mut sum_x, mut sum_y) = (0.0, 0.0);
        for (index, _) in self.objects.iter().enumerate().filter(|(_, &o)| o == object) {
            let (x, y) = ((index % self.width as usize) as u32, (index / self.width as usize) as u32);
            sum_x += f64::from(x) + 0.5;
            sum_y += f64::from(y) + 0.5;
            let e = extent.get_or_insert(ObjectExtent { pixels: 0, centroid: (0.0, 0.0), min: (x, y), max: (x, y) });
            e.pixels += 1;
            e.min = (e.min.0.min(x), e.min.1.min(y));
            e.max = (e.max.0.max(x), e.max.1.max(y));
        }
        extent.map(|mut e| {
            e.centroid = (sum_x / e.pixels as f64, sum_y / e.pixels as f64);
            e
        })
    }
}

/// Where an object lies in the image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectExtent {
    pub pixels: usize,
    /// Mean of the pixel centres (x, y).
    pub centroid: (f64, f64),
    pub min: (u32, u32),
    pub max: (u32, u32),
}
