# Runs NVIDIA's flip-evaluator (PyPI) on every pair of a manifest and prints
# the LDR-FLIP mean and the largest per-pixel difference to gimbal's error map.
# Used by tests/metrics_reference.rs; not part of gimbal.
# usage: python flip_mean.py MANIFEST.json
# The manifest is [{ "name", "expected", "actual", "gimbal_map" }], gimbal_map a raw
# little-endian f32 file of the error map (row-major).
import importlib.metadata
import json
import sys

import flip_evaluator
import numpy

out = {"version": importlib.metadata.version("flip-evaluator"), "pairs": {}}
for pair in json.load(open(sys.argv[1])):
    error_map, mean, _ = flip_evaluator.evaluate(pair["expected"], pair["actual"], "LDR", applyMagma=False)
    ours = numpy.fromfile(pair["gimbal_map"], dtype="<f4").reshape(error_map.shape[0], error_map.shape[1])
    reference = error_map.reshape(ours.shape)
    out["pairs"][pair["name"]] = {
        "mean": float(mean),
        "max_pixel_difference": float(numpy.abs(reference.astype(numpy.float64) - ours).max()) if ours.size else 0.0,
    }
print(json.dumps(out))
