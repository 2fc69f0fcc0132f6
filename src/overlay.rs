//! 2D vector drawing over a rendered frame with tiny-skia: wireframes, axes, arrows.
//!
//! STUB: the overlay helper fills this in.
