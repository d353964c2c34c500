//! The working memory of one renderer, kept from frame to frame: a 320×240 frame needs about
//! 2 MB of planes, and allocating them afresh each frame costs more in page faults than
//! colouring the pixels. Nothing in it carries over from one frame to the next but the memory:
//! every pixel and every list is written before it is read.

use super::culling::Culling;
use super::sensor::Planes;
use super::solids::Solid;

/// Per-frame scratch space of a [`super::Renderer`].
#[derive(Debug, Clone)]
pub struct FrameBuffers {
    /// The sharp image, then (swapped) the blurred one.
    pub planes: Planes,
    /// The blur's output before the swap.
    pub blurred: Planes,
    /// The frame's solids in the scene's order, relative to the optical centre.
    pub solids: Vec<Solid>,
    /// The same in the order the rays test them (see [`Culling`]).
    pub relative: Vec<Solid>,
    pub culling: Culling,
    /// The sensor noise's random bits, one per pixel pair.
    pub noise_bits: Vec<u64>,
}

impl FrameBuffers {
    pub fn new(width: u32, height: u32) -> FrameBuffers {
        FrameBuffers {
            planes: Planes::new(width, height),
            blurred: Planes::new(width, height),
            solids: Vec::new(),
            relative: Vec::new(),
            culling: Culling::default(),
            noise_bits: Vec::new(),
        }
    }
}
