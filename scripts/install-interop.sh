#!/usr/bin/env bash
# Installs what the Dynamixel interop test (tests/hardware/hw_interop_python.rs) needs: the official
# ROBOTIS Python SDK (PyPI `dynamixel-sdk`) and pyserial. Idempotent and quiet: when both
# import already, it does nothing.
set -euo pipefail

PYTHON="${PYTHON:-python3}"

if "$PYTHON" -c 'import dynamixel_sdk, serial' >/dev/null 2>&1; then
    exit 0
fi

if ! "$PYTHON" -m pip --version >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1; then
        apt-get update -qq && apt-get install -y -qq python3-pip >/dev/null
    fi
fi

# Debian's system Python refuses plain `pip install` (PEP 668); allow it there.
extra=()
if "$PYTHON" -m pip install --help 2>/dev/null | grep -q -- '--break-system-packages'; then
    if "$PYTHON" -c 'import sys; sys.exit(0 if sys.prefix == sys.base_prefix else 1)' \
        && [ -e "$("$PYTHON" -c 'import sysconfig; print(sysconfig.get_path("stdlib"))')/EXTERNALLY-MANAGED" ]; then
        extra=(--break-system-packages)
    fi
fi

"$PYTHON" -m pip install --quiet --disable-pip-version-check --root-user-action=ignore "${extra[@]}" dynamixel-sdk pyserial

"$PYTHON" -c 'import dynamixel_sdk, serial' 
