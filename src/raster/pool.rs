//! Recycling of the large per-frame buffers (set-up triangles, clip-space vertices).
//!
//! A 1M-triangle frame needs about 100 MB of short-lived buffers; allocating them
//! fresh every frame made the kernel (page faults, zeroing) half of the setup time.
//! Buffers are returned here when a frame is dropped and handed out again to the
//! next one. The pool is process-wide, bounded ([`MAX_POOLED`] buffers per type), and
//! never affects results: a buffer is cleared before use ([`Pool::take`]), or its
//! taker overwrites every element ([`Pool::take_overwritten`]).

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

    /// An empty vector with room for at least `capacity` elements, recycled if possible:
    /// the smallest free one that is large enough, else the largest (which grows least).
    /// Handing out any buffer instead made small ones regrow and large ones sit in
    /// small roles, so a steady state still reallocated every frame.
    pub fn take(&self, capacity: usize) -> Vec<T> {
        let recycled = {
            // A poisoned lock only means another thread panicked mid-push: the list is still valid.
            let mut free = self.free.lock().unwrap_or_else(|e| e.into_inner());
            best_fit(&free, capacity).map(|at| free.swap_remove(at))
        };
        let mut buffer = recycled.unwrap_or_default();
        buffer.clear();
        buffer.reserve(capacity);
        buffer
    }

    /// A vector of exactly `len` elements for a caller that overwrites every one
    /// of them: recycled as [`Pool::take`] does, but its old elements are kept
    /// rather than cleared and refilled with `fill` (only a part past the recycled
    /// length is filled). A steady state then writes each element once, not twice:
    /// the vertex stage of a mesh of 500k vertices cleared 16 MB per frame before.
    pub fn take_overwritten(&self, len: usize, fill: T) -> Vec<T>
    where
        T: Clone,
    {
        let recycled = {
            let mut free = self.free.lock().unwrap_or_else(|e| e.into_inner());
            best_fit(&free, len).map(|at| free.swap_remove(at))
        };
        let mut buffer = recycled.unwrap_or_default();
        buffer.truncate(len);
        buffer.resize(len, fill);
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

/// The index in `free` of the smallest buffer holding `capacity` elements, else of the
/// largest one; `None` when `free` is empty.
fn best_fit<T>(free: &[Vec<T>], capacity: usize) -> Option<usize> {
    let fits = free.iter().enumerate().filter(|(_, b)| b.capacity() >= capacity);
    let smallest_fit = fits.min_by_key(|(_, b)| b.capacity()).map(|(at, _)| at);
    smallest_fit.or_else(|| free.iter().enumerate().max_by_key(|(_, b)| b.capacity()).map(|(at, _)| at))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn take_hands_out_the_smallest_buffer_that_fits() {
        let pool: Pool<u8> = Pool::new();
        for capacity in [100, 10, 1000] {
            pool.give(Vec::with_capacity(capacity));
        }
        let capacities = |taken: Vec<u8>| taken.capacity();
        assert_eq!(capacities(pool.take(50)), 100);
        assert_eq!(capacities(pool.take(5)), 10);
        // None left that fits 2000: the largest grows.
        assert!(capacities(pool.take(2000)) >= 2000);
        assert_eq!(capacities(pool.take(0)), 0, "empty pool: a fresh vector");
    }

    #[test]
    fn take_overwritten_has_the_length_asked_for_and_keeps_old_elements() {
        let pool: Pool<u8> = Pool::new();
        pool.give(vec![7; 10]);
        // Shorter: cut, nothing rewritten.
        assert_eq!(pool.take_overwritten(4, 0), [7; 4]);
        pool.give(vec![7; 3]);
        // Longer: the tail filled.
        assert_eq!(pool.take_overwritten(5, 0), [7, 7, 7, 0, 0]);
        assert_eq!(pool.take_overwritten(2, 1), [1, 1], "empty pool: a fresh vector");
    }
}
