//! Cameras: look-at, perspective and orthographic, orbit, framing bounds.
//!
//! STUB: written at integration.
