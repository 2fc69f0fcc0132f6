//! Recycling of the large per-frame buffers (set-up triangles, clip-space vertices).
//!
//! A 1M-triangle frame needs about 100 MB of short-lived buffers; allocating them
//! fresh every frame made the kernel (page faults, zeroing) half of the setup time.
//! Buffers are returned here when a frame is dropped and handed out again to the
//! next one. The pool is process-wide, bounded ([`MAX_POOLED`] buffers per type), and
//! never affects results: a buffer is always cleared before use.

use std::sync::Mutex;

/// Buffers kept per pool at most; beyond that they are freed.
pub(crate) const MAX_POOLED: usize = 4096;

/// A free list of vectors of one element type.
pub(crate) struct Pool<T> {
    free: Mutex<Vec<Vec<T>>>,
}

impl<T> Pool<T> {
    /// An empty pool (usable in a `static`).
    pub const fn new() -> Self {
        Self { free: Mutex::new(Vec::new()) }
    }

    /// An empty vector with room for at least `capacity` elements, recycled if possible.
    pub fn take(&self, capacity: usize) -> Vec<T> {
        // A poisoned lock only means another thread panicked mid-push: the list is still valid.
        let recycled = self.free.lock().unwrap_or_else(|e| e.into_inner()).pop();
        let mut buffer = recycled.unwrap_or_default();
        buffer.clear();
        buffer.reserve(capacity);
        buffer
    }

    /// Returns a vector for reuse.
    pub fn give(&self, buffer: Vec<T>) {
        if buffer.capacity() == 0 {
            return;
        }
        let mut free = self.free.lock().unwrap_or_else(|e| e.into_inner());
        if free.len() < MAX_POOLED {
            free.push(buffer);
        }
    }
}
