//! The Motion level: the only level that drives actuators (R-ARCH-4). Its scenarios (walk,
//! static motions, kicks, …) talk to the body through a [`BodyLink`].

use std::cell::{RefCell, RefMut};
use std::rc::Rc;

use crate::vocabulary::body::BodyPort;

/// Marker of the Motion level.
pub enum Motion {}

/// The body as the Motion level's scenarios see it.
#[derive(Clone)]
pub struct BodyLink(Rc<RefCell<Box<dyn BodyPort>>>);

impl BodyLink {
    pub fn new(port: Box<dyn BodyPort>) -> Self {
        BodyLink(Rc::new(RefCell::new(port)))
    }
    pub fn port(&self) -> RefMut<'_, Box<dyn BodyPort>> {
        self.0.borrow_mut()
    }
}
