//! Rendering a running match's frames while the match goes on: frames exposed at one body
//! cycle are rendered by helper threads while the arbiter runs the robots' vision,
//! self-localisation and planning, and are taken back when the world delivers them, a few body
//! cycles later — a real camera's readout and transfer take time too
//! (`perception.delivery_cycles`; each cycle of delay lets the threads even out a busy cycle's
//! frames over the quieter ones). The world queues a cycle's shots before it takes the frames
//! due back; while one of those is still being rendered it renders a queued shot itself (a due
//! frame no thread has started, else a later one) instead of waiting idle. Each frame is
//! rendered whole by one thread (splitting a frame's rows among threads costs more in joins
//! than it gains when the arbiter keeps a core busy meanwhile).
//!
//! Determinism: a frame's bytes depend only on its [`Shot`] (taken on the arbiter at the
//! exposure, with the robot's own noise generator), and the world takes every frame back, in
//! the order of the shots, before it goes on. Which thread renders a shot, and when, changes
//! nothing but the wall time. A shot whose rendering panics on a helper goes back to the queue
//! and the helper stops: the world then renders it itself (and fails as a match rendering on
//! one thread would).

use std::collections::{BTreeMap, VecDeque};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

use super::shot::{Developed, Renderers, Shot};

/// Shots waiting for their frames, and the helper threads that render them.
pub struct FramePipeline {
    renderers: Renderers,
    helpers: usize,
    queue: Arc<Queue>,
    threads: Vec<JoinHandle<()>>,
    /// The number of the next shot submitted, and of the oldest not yet taken back.
    next: u64,
    oldest: u64,
}

/// What the world and the helpers share.
#[derive(Default)]
struct Queue {
    state: Mutex<QueueState>,
    /// Signalled when a shot is queued, a frame is done or the queue closes.
    changed: Condvar,
}

#[derive(Default)]
struct QueueState {
    /// Shots no thread has started, by number, oldest first.
    waiting: VecDeque<(u64, Shot)>,
    /// Frames done and not yet taken back, by shot number.
    done: BTreeMap<u64, Developed>,
    closed: bool,
}

impl Queue {
    fn lock(&self) -> MutexGuard<'_, QueueState> {
        // A helper that panicked holds no lock while rendering: the state is whole.
        self.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

impl FramePipeline {
    /// A pipeline rendering on `threads` threads in all: the world's own (while it waits) and
    /// `threads − 1` helpers, started with the first shot. One thread: no helper, the world
    /// renders every shot when it takes the frames back.
    pub fn new(renderers: Renderers, threads: usize) -> FramePipeline {
        FramePipeline {
            renderers,
            helpers: threads.max(1) - 1,
            queue: Arc::new(Queue::default()),
            threads: Vec::new(),
            next: 0,
            oldest: 0,
        }
    }

    /// The cameras the shots are rendered with (each helper has its own copy).
    pub fn renderers(&self) -> &Renderers {
        &self.renderers
    }

    /// Queues `shot` for the helpers.
    pub fn submit(&mut self, shot: Shot) {
        if self.threads.len() < self.helpers {
            self.start_helpers();
        }
        self.queue.lock().waiting.push_back((self.next, shot));
        self.next += 1;
        self.queue.changed.notify_one();
    }

    /// The number the next shot submitted gets: the frames of the shots submitted before it
    /// are [`Self::developed_before`] that number.
    pub fn next_number(&self) -> u64 {
        self.next
    }

    /// The frames of the shots numbered below `end` not yet taken back, in the order of
    /// submission. While one of them is still being rendered on a helper, this thread renders
    /// the oldest shot no thread has started (a later one, perhaps) instead of waiting idle.
    pub fn developed_before(&mut self, end: u64) -> Vec<Developed> {
        let end = end.min(self.next);
        let mut frames = Vec::with_capacity((end.saturating_sub(self.oldest)) as usize);
        let mut state = self.queue.lock();
        while self.oldest < end {
            if let Some(frame) = state.done.remove(&self.oldest) {
                frames.push(frame);
                self.oldest += 1;
            } else if let Some((number, shot)) = state.waiting.pop_front() {
                drop(state);
                let frame = shot.develop(&self.renderers);
                state = self.queue.lock();
                state.done.insert(number, frame);
            } else {
                state = self.queue.changed.wait(state).unwrap_or_else(|poisoned| poisoned.into_inner());
            }
        }
        frames
    }

    fn start_helpers(&mut self) {
        while self.threads.len() < self.helpers {
            let (queue, renderers) = (self.queue.clone(), self.renderers.clone());
            match std::thread::Builder::new().name("csbp-render".into()).spawn(move || help(&queue, &renderers)) {
                Ok(thread) => self.threads.push(thread),
                Err(error) => {
                    tracing::warn!(%error, "no render helper thread; the match's thread renders its frames");
                    self.helpers = self.threads.len();
                }
            }
        }
    }
}

/// A helper's life: render the oldest waiting shot, until the queue closes.
fn help(queue: &Queue, renderers: &Renderers) {
    let mut state = queue.lock();
    loop {
        if state.closed {
            return;
        }
        let Some((number, shot)) = state.waiting.pop_front() else {
            state = queue.changed.wait(state).unwrap_or_else(|poisoned| poisoned.into_inner());
            continue;
        };
        drop(state);
        let spare = shot.clone();
        let developed = catch_unwind(AssertUnwindSafe(|| shot.develop(renderers)));
        state = queue.lock();
        match developed {
            Ok(frame) => {
                state.done.insert(number, frame);
                queue.changed.notify_all();
            }
            Err(_) => {
                tracing::error!(shot = number, "rendering a frame panicked; the match's thread takes it over");
                state.waiting.push_front((number, spare));
                queue.changed.notify_all();
                return;
            }
        }
    }
}

impl Drop for FramePipeline {
    /// Closes the queue and waits for the helpers to finish the shots in hand.
    fn drop(&mut self) {
        self.queue.lock().closed = true;
        self.queue.changed.notify_all();
        for thread in self.threads.drain(..) {
            let _ = thread.join();
        }
    }
}
