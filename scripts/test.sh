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
echo "== cargo clippy"
cargo clippy --all-targets --quiet -- -D warnings
echo "== cargo test"
cargo test --all-targets --quiet
echo "== doc tests (incl. the compile-fail proofs of the control-path rule)"
cargo test --doc --quiet
