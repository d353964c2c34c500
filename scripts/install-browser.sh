#!/usr/bin/env bash
# Installs Debian's headless browser for the viewer's end-to-end test (tests/viewer/viewer_browser.rs):
# `chromium` and `chromium-driver`. Idempotent and quick when both are already there; runs
# `apt-get update` at most once per call, quietly. Needs root (or sudo) only when installing.
set -euo pipefail

have() { command -v "$1" >/dev/null 2>&1; }

if have chromium && have chromedriver; then
    exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    if have sudo; then SUDO="sudo"; else
        echo "install-browser: chromium/chromedriver missing and not root (no sudo)" >&2
        exit 1
    fi
fi

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends chromium chromium-driver >/dev/null

if ! have chromium || ! have chromedriver; then
    echo "install-browser: chromium or chromedriver still missing after apt-get install" >&2
    exit 1
fi
