#!/usr/bin/env bash
# The test command (README.md): installs what the tests need, checks format and lints, runs
# every test. Safe to run again: installers skip what is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

for installer in scripts/install-*.sh; do
  [ -e "$installer" ] || continue
  echo "== $installer"
  bash "$installer"
done

echo "== cargo fmt --check"
cargo fmt --all -- --check
# One build for the lints and the tests: clippy's driver compiles the crate's targets (lib, bin,
# unit and integration tests: what `cargo clippy --all-targets` checks) for `cargo test`, the
# way `cargo clippy` runs it for `cargo check` (its wrapper, its arguments), so the crate and its
# dependencies are compiled once instead of once to check and once to test. Any warning of
# rustc or clippy fails the build. A plain `cargo test` afterwards recompiles the crate's own
# targets (the wrapper is part of their fingerprint), not the dependencies.
clippy_driver="$(command -v clippy-driver || true)"
if [ -z "$clippy_driver" ]; then
  echo "test.sh: clippy-driver not found (rustup component add clippy)" >&2
  exit 1
fi
export RUSTC_WORKSPACE_WRAPPER="$clippy_driver"
export CLIPPY_ARGS="-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__"
echo "== cargo test, built by clippy-driver with -D warnings"
cargo test --all-targets --quiet
echo "== doc tests (incl. the compile-fail proofs of the control-path rule)"
cargo test --doc --quiet
