#!/usr/bin/env bash
# Side-by-side timing of gimbal's metrics and the tools they reproduce, on one
# 3840×2160 pair (gimbal's demo scene at SSAA 1 and 4), in one run. Needs a
# release build and the references of .ci/deps/metrics.sh.
#   cargo build --release && bash benches/metrics_speed.sh
# Prints a Markdown table: wall and CPU (user + sys) seconds, best of RUNS.
# WORK=DIR keeps the rendered pair there between runs.
set -euo pipefail
cd "$(dirname "$0")/.."
deps="${GIMBAL_METRICS_DEPS:-${TMPDIR:-/tmp}/gimbal-metrics-deps}"
runs="${RUNS:-3}"
gimbal=target/release/gimbal
work="${WORK:-$(mktemp -d)}"
[ -n "${WORK:-}" ] || trap 'rm -rf "$work"' EXIT

# The scene names its meshes relative to its folder: keep that layout.
if [ ! -f "$work/b.png" ]; then
mkdir -p "$work/scenes" && ln -sf "$PWD/assets/meshes" "$work/meshes" && ln -sf "$PWD/assets/textures" "$work/textures"
sed -e 's/^size = .*/size = [3840, 2160]/' -e 's/^ssaa = .*/ssaa = 1/' assets/scenes/demo.toml > "$work/scenes/a.toml"
sed -e 's/^size = .*/size = [3840, 2160]/' -e 's/^ssaa = .*/ssaa = 4/' assets/scenes/demo.toml > "$work/scenes/b.toml"
"$gimbal" render "$work/scenes/a.toml" -o "$work/a.png" >/dev/null
"$gimbal" render "$work/scenes/b.toml" -o "$work/b.png" >/dev/null
fi
# A harder pair: every third pixel of b nudged by ±1..4 in one channel, as noise.
if [ ! -f "$work/c.png" ]; then
NODE_PATH="$deps/node/node_modules" node -e '
const { PNG } = require("pngjs"); const fs = require("fs");
const img = PNG.sync.read(fs.readFileSync(process.argv[1]));
let s = 12345;
for (let i = 0; i < img.data.length; i += 12) {
  s = (s * 1103515245 + 12345) >>> 0;
  const c = i + (s >>> 8) % 3, d = 1 + (s >>> 16) % 4;
  img.data[c] = Math.min(255, Math.max(0, img.data[c] + ((s & 1) ? d : -d)));
}
fs.writeFileSync(process.argv[2], PNG.sync.write(img));' "$work/b.png" "$work/c.png"
fi

# best wall / cpu time of $runs runs of a command (exit status ignored: 1 means "different")
measure() {
  local best_wall=999999 best_cpu=999999
  for _ in $(seq "$runs"); do
    /usr/bin/time -o "$work/time" -f '%e %U %S' "$@" >/dev/null 2>&1 || true
    read -r wall user sys < <(tail -1 "$work/time")
    best_wall=$(awk -v a="$best_wall" -v b="$wall" 'BEGIN{print (b<a)?b:a}')
    best_cpu=$(awk -v a="$best_cpu" -v u="$user" -v s="$sys" 'BEGIN{c=u+s; print (c<a)?c:a}')
  done
  echo "$best_wall $best_cpu"
}

row() { # label, then the command
  local label="$1"; shift
  read -r wall cpu <<<"$(measure "$@")"
  printf '| %s | %.2f | %.2f |\n' "$label" "$wall" "$cpu"
}

cat > "$work/flip.py" <<'PY'
import sys, flip_evaluator
flip_evaluator.evaluate(sys.argv[1], sys.argv[2], "LDR")
PY

table() { # title, expected, actual
A="$2" B="$3"
echo "| $1 | wall s | CPU s |"
echo "|---|---|---|"
row "gimbal diff --metric exact" "$gimbal" diff "$A" "$B"
row "gimbal diff --metric yiq --threshold 0.1" "$gimbal" diff "$A" "$B" --metric yiq --threshold 0.1
row "gimbal diff --metric yiq --threshold 0.1 --aa" "$gimbal" diff "$A" "$B" --metric yiq --threshold 0.1 --aa
row "odiff $(node -p "require('$deps/node/node_modules/odiff-bin/package.json').version") --threshold 0.1" \
  "$deps/node/node_modules/odiff-bin/bin/odiff" "$A" "$B" --threshold 0.1
row "odiff --threshold 0.1 --antialiasing" \
  "$deps/node/node_modules/odiff-bin/bin/odiff" "$A" "$B" --threshold 0.1 --antialiasing
row "pixelmatch 7.2 (node $(node --version)) threshold 0.1 includeAA" \
  node "$deps/node/node_modules/pm7/bin/pixelmatch" "$A" "$B" "" 0.1 true
row "pixelmatch 7.2 threshold 0.1 (AA detection)" \
  node "$deps/node/node_modules/pm7/bin/pixelmatch" "$A" "$B" "" 0.1 false
row "gimbal diff --metric oklab --aa" "$gimbal" diff "$A" "$B" --metric oklab --aa
row "pixelmatch 8.0 threshold 0.1 (AA detection)" \
  node "$deps/node/node_modules/pm8/bin/pixelmatch" "$A" "$B" "" 0.1 false
row "gimbal diff --metric flip" "$gimbal" diff "$A" "$B" --metric flip
row "flip-evaluator $("$deps/venv/bin/python" -c 'import importlib.metadata as m; print(m.version("flip-evaluator"))') (Python, LDR)" \
  "$deps/venv/bin/python" "$work/flip.py" "$A" "$B"
}
table "3840×2160: demo scene SSAA 1 vs 4" "$work/a.png" "$work/b.png"
echo
table "3840×2160: SSAA 4 vs noise on every third pixel" "$work/b.png" "$work/c.png"
