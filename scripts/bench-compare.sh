#!/usr/bin/env bash
# Side-by-side speed comparison of a base revision and the working tree (issue 15).
#
#   scripts/bench-compare.sh REV [ROUNDS]
#
# Builds REV in a temporary git worktree (removed at the end; the binary reads its shipped
# configs from it while it runs) with its own target directory, builds the working tree,
# both in release, then runs `csbp bench match --json` and `csbp bench sim-world --json` for
# both binaries interleaved (base, tree, base, tree, … ROUNDS times, default 3) on the same
# machine in the same run, and prints a table: each figure's median over the rounds for both
# revisions and the ratio tree / base. Each round also starts each side's robot process on its
# own servo emulator's pty (`csbp servo-emulator`, `--serial`, team and GameController ports on
# loopback), lets it stand for CSBP_COMPARE_ROBOT_SECONDS (default 20) and reads its peak
# resident memory (VmHWM): `csbp robot` of both sides, and the tree's `csbp-robot` as a robot
# runs it (built with `--profile robot`, docs/deployment.md) against the base's release
# `csbp-robot`, or its `csbp robot` when the base has none. The machine is noisy; only the
# ratios of one run mean anything. Each run's CPU time (user + system) is measured from outside
# too, and virtual seconds per CPU second printed beside the wall figures: on a loaded machine
# those move less.
#
# Environment:
#   CSBP_COMPARE_DIR   where the base worktree and its target directory live
#                      (default: target/bench-compare inside the working tree; the target
#                      directory is kept so a second run only rebuilds what changed)
#   CSBP_BENCH_ARGS    extra arguments for both benches (e.g. "--seed 3")
#   CSBP_COMPARE_WORLD_SECONDS  virtual seconds of each `bench sim-world` run (default 1200: the
#                      bench's own default of 300 is well under a second of CPU, too short
#                      for a shared machine's swings)
#   CSBP_COMPARE_ROBOT_SECONDS  how long each robot process stands before its peak memory is
#                      read (default 20)
#   CSBP_COMPARE_REBUILD  set: rebuild the base even if its binary (named by the full commit
#                      hash, so it cannot be stale) is already there
set -euo pipefail

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
    echo "usage: scripts/bench-compare.sh REV [ROUNDS]" >&2
    exit 2
fi
rev_name="$1"
rounds="${2:-3}"
case "$rounds" in
    '' | *[!0-9]* | 0) echo "bench-compare: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2 ;;
esac
world_seconds="${CSBP_COMPARE_WORLD_SECONDS:-1200}"
case "$world_seconds" in
    '' | *[!0-9]* | 0) echo "bench-compare: CSBP_COMPARE_WORLD_SECONDS must be a positive whole number of seconds, got '$world_seconds'" >&2; exit 2 ;;
esac

tree="$(git rev-parse --show-toplevel)"
rev="$(git -C "$tree" rev-parse --verify --quiet "$rev_name^{commit}")" || {
    echo "bench-compare: '$rev_name' is not a commit in $tree" >&2
    exit 2
}
short="$(git -C "$tree" rev-parse --short "$rev")"
compare_dir="${CSBP_COMPARE_DIR:-$tree/target/bench-compare}"
base_checkout="$compare_dir/src-$short"
base_target="$compare_dir/target-$short"
mkdir -p "$compare_dir"

cleanup() {
    if [ -d "$base_checkout" ]; then
        git -C "$tree" worktree remove --force "$base_checkout" >/dev/null 2>&1 || true
    fi
}
trap cleanup EXIT

base_bin="$compare_dir/csbp-$rev"
cleanup
git -C "$tree" worktree add --detach --force "$base_checkout" "$rev" >/dev/null 2>&1
# The checkout stays until the end: the binary reads its shipped configs and motions from it.
if [ -x "$base_bin" ] && [ -z "${CSBP_COMPARE_REBUILD:-}" ]; then
    echo "bench-compare: base $short already built ($base_bin; CSBP_COMPARE_REBUILD=1 rebuilds it)" >&2
else
    echo "bench-compare: building base $short in $base_checkout (target $base_target)" >&2
    (cd "$base_checkout" && CARGO_TARGET_DIR="$base_target" cargo build --release --quiet --bins)
    cp "$base_target/release/csbp" "$base_bin"
    if [ -x "$base_target/release/csbp-robot" ]; then
        cp "$base_target/release/csbp-robot" "$base_bin-robot"
    fi
fi

echo "bench-compare: building the working tree" >&2
tree_target="${CARGO_TARGET_DIR:-$tree/target}"
(cd "$tree" && cargo build --release --quiet --bins)
# The robot's program as it is deployed: the `robot` profile (its first build compiles every
# dependency again, for that profile).
(cd "$tree" && cargo build --profile robot --quiet --bin csbp-robot)
tree_bin="$compare_dir/csbp-tree"
cp "$tree_target/release/csbp" "$tree_bin"
cp "$tree_target/robot/csbp-robot" "$tree_bin-robot"
# Peak memory counts the pages of the binary the process maps, and how many the kernel maps
# depends on how the file came into the page cache (just written, or read from disk): a kept
# base binary read back from disk mapped about 1 MB less than the same bytes freshly copied.
# Both sides run from a fresh copy, so only the code differs.
base_run="$compare_dir/csbp-base-run"
cp "$base_bin" "$base_run"
base_robot_program=()
if [ -x "$base_bin-robot" ]; then
    cp "$base_bin-robot" "$base_run-robot"
    base_robot_program=("$base_run-robot")
else
    base_robot_program=("$base_run" robot)
fi
tree_label="tree ($(git -C "$tree" rev-parse --short HEAD)$(git -C "$tree" diff --quiet HEAD || echo '+dirty'))"

results="$compare_dir/results.jsonl"
: >"$results"
read -r -a extra <<<"${CSBP_BENCH_ARGS:-}"
for round in $(seq 1 "$rounds"); do
    for bench in match sim-world; do
        bench_args=()
        if [ "$bench" = sim-world ]; then bench_args=(--seconds "$world_seconds"); fi
        for side in base tree; do
            if [ "$side" = base ]; then bin="$base_run"; else bin="$tree_bin"; fi
            echo "bench-compare: round $round/$rounds: $side bench $bench" >&2
            # The child's CPU time (user + system, from wait4) is recorded beside its own
            # figures: on a machine other people load, wall time measures them as much as the
            # code, CPU time much less.
            python3 -c '
import json, os, subprocess, sys
side, bench, round_, command = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
child = subprocess.Popen(command, stdout=subprocess.PIPE)
out = child.stdout.read()
_, status, usage = os.wait4(child.pid, 0)
if status != 0:
    sys.exit(f"bench-compare: {command} failed with status {status}")
result = json.loads(out)
cpu = usage.ru_utime + usage.ru_stime
virtual = result.get("sim_seconds", result.get("virtual_seconds"))
result["cpu_seconds"] = cpu
if isinstance(virtual, (int, float)) and cpu > 0:
    result["virtual_seconds_per_cpu_second"] = virtual / cpu
print(json.dumps({"side": side, "bench": bench, "round": round_, "result": result}))
' "$side" "$bench" "$round" "$bin" bench "$bench" --json "${bench_args[@]}" "${extra[@]}" >>"$results"
        done
    done
    for side in base tree; do
        if [ "$side" = base ]; then
            bin="$base_run"; dir="$base_checkout"; program=("${base_robot_program[@]}")
        else
            bin="$tree_bin"; dir="$tree"; program=("$tree_bin-robot")
        fi
        for bench in robot robot-program; do
            if [ "$bench" = robot ]; then command=("$bin" robot); else command=("${program[@]}"); fi
            echo "bench-compare: round $round/$rounds: $side ${command[*]##*/} standing ${CSBP_COMPARE_ROBOT_SECONDS:-20} s" >&2
            # The robot on its own side's emulator, from its own side's source tree (a revision
            # without built-in configs reads them from there).
            python3 -c '
import json, socket, subprocess, sys, time
side, bench, round_, seconds, directory, emulator = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5], sys.argv[6]
command = sys.argv[7:]
def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return str(s.getsockname()[1])
body = subprocess.Popen([emulator, "servo-emulator"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, cwd=directory)
robot = None
try:
    pty = body.stdout.readline().decode().strip()
    if not pty.startswith("/dev/"):
        sys.exit(f"bench-compare: the servo emulator printed {pty!r}, not its pty")
    robot = subprocess.Popen(command + ["--config", "configs/two_wings/robot1.toml", "--serial", pty,
                             "--group-interface", "127.0.0.1", "--team-port", free_port(),
                             "--gc-port", free_port(), "--gc-return-port", free_port()],
                             stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=directory)
    time.sleep(seconds)
    if robot.poll() is not None:
        sys.exit(f"bench-compare: {command} stopped with status {robot.returncode} before its memory was read")
    status = open(f"/proc/{robot.pid}/status").read()
    peak = next(int(line.split()[1]) for line in status.splitlines() if line.startswith("VmHWM:"))
finally:
    for process in (robot, body):
        if process is not None:
            process.kill()
            process.wait()
print(json.dumps({"side": side, "bench": bench, "round": round_, "result": {"peak_memory_kb": peak}}))
' "$side" "$bench" "$round" "${CSBP_COMPARE_ROBOT_SECONDS:-20}" "$dir" "$bin" "${command[@]}" >>"$results"
        done
    done
done

python3 - "$results" "$short" "$tree_label" <<'PY'
import json, statistics, sys

path, base_label, tree_label = sys.argv[1], sys.argv[2], sys.argv[3]
rows = [json.loads(line) for line in open(path)]

# (bench, figure, higher is better)
FIGURES = [
    ("match", "virtual_per_wall", True),
    ("match", "virtual_seconds_per_cpu_second", True),
    ("match", "wall_seconds", False),
    ("match", "cpu_seconds", False),
    ("match", "peak_memory_mib", False),
    ("sim-world", "virtual_seconds_per_wall_second", True),
    ("sim-world", "virtual_seconds_per_cpu_second", True),
    ("sim-world", "wall_us_per_robot_tick", False),
    ("sim-world", "cpu_seconds", False),
    ("sim-world", "peak_memory_kb", False),
    ("robot", "peak_memory_kb", False),
    ("robot-program", "peak_memory_kb", False),
]

def values(bench, figure, side):
    return [r["result"][figure] for r in rows
            if r["bench"] == bench and r["side"] == side and isinstance(r["result"].get(figure), (int, float))]

print(f"{'bench':<13} {'figure':<34} {'base ' + base_label:>14} {tree_label:>20} {'tree/base':>10}")
for bench, figure, higher in FIGURES:
    base, tree = values(bench, figure, "base"), values(bench, figure, "tree")
    if not base or not tree:
        continue
    b, t = statistics.median(base), statistics.median(tree)
    ratio = t / b if b else float("nan")
    better = "higher is better" if higher else "lower is better"
    print(f"{bench:<13} {figure:<34} {b:>14.2f} {t:>20.2f} {ratio:>9.2f}x  ({better})")

# Same configuration, same seed: the simulation itself must not have changed.
for bench, key in [("sim-world", "log_hash"), ("match", "events"), ("match", "score")]:
    seen = {side: {json.dumps(r["result"].get(key)) for r in rows if r["bench"] == bench and r["side"] == side}
            for side in ("base", "tree")}
    same = seen["base"] == seen["tree"]
    print(f"{bench:<13} {key:<34} {'identical' if same else 'DIFFERENT: ' + str(seen)}")
rounds = max((r["round"] for r in rows), default=0)
print(f"(median of {rounds} interleaved rounds per figure, base and tree alternating on the same machine)")
print("(robot: `csbp robot` on both sides; robot-program: the tree's `csbp-robot` of the robot profile against")
print(" the base's release `csbp-robot`, or its `csbp robot` when it has none; each standing on its side's servo")
print(" emulator, peak resident memory)")
PY
