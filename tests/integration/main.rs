//! Every integration test but the golden suite, in one binary: one module per
//! area (transform, mesh, raster, overlay, scene, CLI), so a fresh clone links
//! two test binaries instead of forty. Filter by module, e.g.
//! `cargo test --test integration raster_clip`.

mod raster_support;
mod vector_support;

mod bench_memory;
mod cli_matrix;
mod cli_render;
mod docs_examples;
mod figure_gallery_browser;
mod figure_polish;
mod figure_presets;
mod figure_primitives;
mod fuzz_regressions;
mod golden_cli;
mod golden_cli_scenes;
mod golden_diff;
mod keywords;
mod mesh_assets;
mod mesh_load;
mod mesh_primitives;
mod metrics;
mod metrics_reference;
mod metrics_report;
mod obj_real_world;
mod ops;
mod ops_planar;
mod overlay;
mod painter;
mod pdf_coverage;
mod pdf_font;
mod raster_bounds;
mod raster_clip;
mod raster_coverage;
mod raster_depth;
mod raster_properties;
mod raster_shading;
mod raster_simd_paths;
mod robust_errors;
mod robust_limits;
mod robust_outputs;
mod scene_animation;
mod scene_check_cli;
mod scene_encode;
mod scene_errors;
mod scene_golden;
mod scene_hierarchy;
mod scene_ops;
mod scene_overlays;
mod scene_raster_panels;
mod scene_render;
mod scene_robustness;
mod text_docs;
mod text_labels;
mod text_robustness;
mod text_scripts;
mod transform_atomic;
mod transform_axis;
mod transform_basis;
mod transform_euler;
mod transform_general;
mod transform_quat;
mod vector_output;
mod yaw_pitch_roll;
