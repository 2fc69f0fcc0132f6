#!/usr/bin/env bash
# The real reference implementations that tests/metrics_reference.rs and
# tests/metrics_report.rs compare gimbal against: pixelmatch 7 and 8 (and
# odiff for the speed table) from npm, NVIDIA's flip-evaluator from PyPI,
# and Debian's chromium for the report's browser check.
# Idempotent: each part installs only when missing. The folder is the one the
# tests look in: $GIMBAL_METRICS_DEPS, else <system temp dir>/gimbal-metrics-deps.
set -euo pipefail
deps="${GIMBAL_METRICS_DEPS:-${TMPDIR:-/tmp}/gimbal-metrics-deps}"
mkdir -p "$deps/node"

if [ ! -f "$deps/node/node_modules/pm7/package.json" ] || [ ! -f "$deps/node/node_modules/pm8/package.json" ] \
  || [ ! -f "$deps/node/node_modules/pngjs/package.json" ] || [ ! -f "$deps/node/node_modules/odiff-bin/package.json" ]; then
  (cd "$deps/node" && [ -f package.json ] || echo '{"name":"gimbal-metrics-deps","private":true}' > package.json
   cd "$deps/node" && npm install --silent --no-audit --no-fund \
     pm7@npm:pixelmatch@7 pm8@npm:pixelmatch@8 pngjs odiff-bin >/dev/null)
fi

if [ ! -x "$deps/venv/bin/python" ] || ! "$deps/venv/bin/python" -c 'import flip_evaluator, numpy' 2>/dev/null; then
  python3 -m venv "$deps/venv"
  "$deps/venv/bin/pip" install --quiet --disable-pip-version-check flip-evaluator numpy
fi

if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    echo "metrics.sh: chromium is missing and we are not root; install Debian's chromium package" >&2
  fi
fi
