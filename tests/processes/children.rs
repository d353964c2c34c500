//! The child processes of a multi-process test, killed and reaped when the test ends, also when
//! it fails half-way.

use std::process::Child;

pub struct Processes(pub Vec<Child>);

impl Drop for Processes {
    fn drop(&mut self) {
        for child in &mut self.0 {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}
