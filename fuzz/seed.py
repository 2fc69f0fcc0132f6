#!/usr/bin/env python3
"""Writes the seed corpora for gimbal's fuzz targets into fuzz/corpus/<target>/.

Seeds come from assets/ (meshes, materials, scenes, the texture), golden/ (PNG
pairs) and tests/data/fuzz/ (every saved regression input, so the fuzzer starts
from what once broke gimbal). The corpora are not committed: run this again to
rebuild them. Usage: python3 fuzz/seed.py
"""

import re
import struct
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "fuzz" / "corpus"
MAX_SEED = 16 * 1024
OP = re.compile(
    r'"((?:translate|scale|shear|reflect|rotate-x|rotate-y|rotate-z|rotate-2d|euler|axis|quat|matrix'
    r"|perspective|ortho|basis) [^\"]*)\""
)


def put(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


def png_pair(threshold, flags, first, second):
    """The png_diff layout: threshold, flags, u32 LE length of the first PNG, both PNGs."""
    return bytes([threshold, flags]) + struct.pack("<I", len(first)) + first + second


def main():
    # The big spheres and torus only slow each run down; the small meshes reach the same code.
    for path in sorted((ROOT / "assets/meshes").glob("*.obj")):
        if path.stat().st_size <= MAX_SEED:
            put("obj", path.name, path.read_bytes())
    for path in sorted((ROOT / "assets/meshes").glob("*.mtl")):
        put("mtl", path.name, path.read_bytes())
    scenes = sorted((ROOT / "assets/scenes").rglob("*.toml"))
    for path in scenes:
        put("scene", path.name, path.read_bytes())
        ops = OP.findall(path.read_text())
        if ops:
            put("op", path.name + ".ops", "\n".join(ops).encode())
    goldens = sorted((ROOT / "golden").glob("*.png"), key=lambda p: p.stat().st_size)[:6]
    images = [p.read_bytes() for p in goldens] + [(ROOT / "assets/textures/checker.png").read_bytes()]
    for i, first in enumerate(images):
        put("png_diff", f"same_{i}", png_pair(0, 0, first, first))
        put("png_diff", f"other_{i}", png_pair(8, 1, first, images[(i + 1) % len(images)]))
    saved = ROOT / "tests/data/fuzz"
    for path in sorted(saved.glob("*/*")) if saved.is_dir() else []:
        put(path.parent.name, "regression_" + path.name, path.read_bytes())
    for target in sorted(p.name for p in CORPUS.iterdir()):
        print(f"{target}: {len(list((CORPUS / target).iterdir()))} seeds")


if __name__ == "__main__":
    main()
