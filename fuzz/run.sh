#!/usr/bin/env bash
# Runs one gimbal fuzz target for a time budget, one process, with the limits the
# robustness issue sets: no input over 1 s, no more than 1 GiB of memory.
#
#   fuzz/run.sh TARGET SECONDS        TARGET: obj, mtl, scene, op or png_diff
#
# There is no nightly toolchain here, so cargo-fuzz runs the stable one with
# RUSTC_BOOTSTRAP=1 (which unlocks -Zsanitizer and the coverage flags it passes).
# SANITIZER=none skips AddressSanitizer where its runtime is missing. Crashes land
# in fuzz/artifacts/TARGET/; the corpus grows in fuzz/corpus/TARGET/ (not committed;
# fuzz/seed.py rebuilds its seeds). See docs/robustness.md.
set -euo pipefail
cd "$(dirname "$0")"
if [ $# -ne 2 ]; then
  echo "usage: fuzz/run.sh TARGET SECONDS   (targets: $(ls fuzz_targets | sed 's/\.rs$//' | tr '\n' ' '))" >&2
  exit 2
fi
target=$1
seconds=$2
[ -f "fuzz_targets/$target.rs" ] || { echo "no fuzz target $target" >&2; exit 2; }
[ -d "corpus/$target" ] || python3 seed.py
dict=()
[ -f "dict/$target.dict" ] && dict=("-dict=dict/$target.dict")
export RUSTC_BOOTSTRAP=1
exec cargo fuzz run --sanitizer "${SANITIZER:-address}" "$target" "corpus/$target" -- \
  -max_total_time="$seconds" -timeout=1 -rss_limit_mb=1024 -print_final_stats=1 -max_len=16384 "${dict[@]}"
