#!/usr/bin/env bash
# Headless Chromium for tests/figure_gallery_browser.rs: it opens the figure
# gallery (gimbal figure all) in a real browser and checks that every image
# decodes. Debian's `chromium` package; installed only when missing.
set -euo pipefail
if command -v chromium >/dev/null 2>&1; then
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends chromium >/dev/null
command -v chromium >/dev/null
