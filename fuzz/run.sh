#!/usr/bin/env bash
# Runs a fuzz target on stable Rust: the libFuzzer instrumentation flags cargo-fuzz would pass,
# allowed on stable by RUSTC_BOOTSTRAP=1 (no sanitizer; the code is safe Rust, panics are the
# bugs looked for). With cargo-fuzz installed, `RUSTC_BOOTSTRAP=1 cargo fuzz run decoder -s none`
# does the same.
#
#   fuzz/run.sh [decoder|emulator] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")"
target="${1:-decoder}"
seconds="${2:-60}"
export RUSTC_BOOTSTRAP=1
export RUSTFLAGS="${RUSTFLAGS:-} --cfg fuzzing -Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares -Cdebug-assertions -Coverflow-checks"
# An explicit --target keeps RUSTFLAGS off build scripts and proc macros (as cargo-fuzz does).
triple="$(rustc -vV | sed -n 's/^host: //p')"
cargo build --release --target "$triple" --bin "$target"
mkdir -p "corpus/$target" "artifacts/$target"
exec "target/$triple/release/$target" -max_total_time="$seconds" -artifact_prefix="artifacts/$target/" "corpus/$target"
