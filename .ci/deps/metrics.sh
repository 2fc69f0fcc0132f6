#!/usr/bin/env bash
# The real reference implementations that tests/metrics_reference.rs and
# tests/metrics_report.rs compare gimbal against: pixelmatch 7 and 8 (and
# odiff, for benches/metrics_speed.sh) from npm, NVIDIA's flip-evaluator from
# PyPI, and Debian's chromium for the report's browser check.
# Idempotent and quiet: each part installs only when missing. The folder is
# the one the tests look in: $GIMBAL_METRICS_DEPS, else <temp dir>/gimbal-metrics-deps.
set -euo pipefail
deps="${GIMBAL_METRICS_DEPS:-${TMPDIR:-/tmp}/gimbal-metrics-deps}"
mkdir -p "$deps/node"

updated=""
apt_install() { # PKG: Debian's package, as root, with one apt-get update per run
  if [ "$(id -u)" != 0 ]; then
    echo "metrics.sh: $1 is missing and this is not root; install Debian's $1 package" >&2
    return 1
  fi
  if [ -z "$updated" ]; then apt-get update -qq; updated=yes; fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$1" >/dev/null
}

have_node_packages() {
  for package in pm7 pm8 pngjs odiff-bin; do
    [ -f "$deps/node/node_modules/$package/package.json" ] || return 1
  done
}
if ! have_node_packages; then
  cd "$deps/node"
  [ -f package.json ] || echo '{"name":"gimbal-metrics-deps","private":true}' > package.json
  npm install --silent --no-audit --no-fund pm7@npm:pixelmatch@7 pm8@npm:pixelmatch@8 pngjs odiff-bin >/dev/null
  cd - >/dev/null
fi

if ! "$deps/venv/bin/python" -c 'import flip_evaluator, numpy' 2>/dev/null; then
  # Debian's python3 makes venvs only with its python3-venv package.
  python3 -m venv "$deps/venv" 2>/dev/null || { apt_install python3-venv && rm -rf "$deps/venv" && python3 -m venv "$deps/venv"; }
  "$deps/venv/bin/pip" install --quiet --disable-pip-version-check flip-evaluator numpy
fi

if ! command -v chromium >/dev/null 2>&1; then
  apt_install chromium || true
fi
