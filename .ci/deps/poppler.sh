#!/usr/bin/env bash
# poppler-utils: tests/vector_output.rs rasterizes gimbal's PDFs with pdftoppm.
set -euo pipefail
if command -v pdftoppm >/dev/null 2>&1; then
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >/dev/null
apt-get install -y -qq poppler-utils >/dev/null
command -v pdftoppm >/dev/null
