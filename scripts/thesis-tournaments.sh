#!/usr/bin/env bash
# The measurements behind the README's "Deviations from the thesis" and "Reference opponent"
# tables: each deviation of the tuned StrikerTwoWings switched back to the thesis alone, the
# thesis as written, the tuned team; each against naive, and csbp's strategies against the
# reference opponent. 20 seeded games each (seeds 1..20), 95 % CI of the mean goal difference.
#
#   bash scripts/thesis-tournaments.sh [GAMES] [OUT_DIR]
#
# Prints one line per pairing; the JSON of each is kept in OUT_DIR (default: a temp folder);
# TABLE=main, TABLE=deviations, TABLE=strategies (csbp's strategies against each other) or
# TABLE=round_robin (every pair of the shipped teams in
# configs/*/team.toml, each once as home) runs one part; DURATION=S plays S-second matches
# instead of the configured two halves (a loaded machine).
set -euo pipefail
games="${1:-20}"
out="${2:-$(mktemp -d)}"
root="$(cd "$(dirname "$0")/.." && pwd)"
csbp="${CSBP:-$root/target/release/csbp}"
duration=()
if [[ -n "${DURATION:-}" ]]; then
    duration=(--duration "$DURATION")
fi
variants="$out/variants"
mkdir -p "$variants"

# A copy of configs/two_wings with one [planning.strategy] key set to the thesis' value.
variant() {
    local name="$1" key="$2" value="$3"
    mkdir -p "$variants/$name"
    cp "$root"/configs/two_wings/robot*.toml "$variants/$name/"
    sed -e "s/^name = \"two_wings\"/name = \"$name\"/" "$root/configs/two_wings/team.toml" |
        grep -v "^$key = " >"$variants/$name/team.toml"
    if ! grep -q '^\[planning.strategy\]' "$variants/$name/team.toml"; then
        printf '\n[planning.strategy]\n' >>"$variants/$name/team.toml"
    fi
    printf '%s = %s\n' "$key" "$value" >>"$variants/$name/team.toml"
}
variant racers_all_wings racers '"all_wings"'
variant race_at_once race_timeout_s 0.0
variant successor_all successor_grace_s 0.0
variant no_kick_off_table kick_off_striker_from_table false
variant no_collapse striker_collapse false

run() {
    local home="$1" away="$2" label="$3"
    # Resumable: a pairing whose JSON is already in OUT_DIR is not played again.
    if [[ ! -s "$out/$label.json" ]]; then
        "$csbp" tournament --home "$home" --away "$away" --games "$games" --seed 1 "${duration[@]}" --json \
            >"$out/$label.json.part"
        mv "$out/$label.json.part" "$out/$label.json"
    fi
    python3 - "$out/$label.json" "$label" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
lo, hi = s["goal_difference_ci95"]
print(f'{sys.argv[2]:32s} GD {s["mean_goal_difference"]:+.2f} [{lo:+.2f}, {hi:+.2f}]  '
      f'W/D/L {s["wins"]}/{s["draws"]}/{s["losses"]}  one striker {100 * s["mean_one_striker_fraction"]:.1f} %  '
      f'switches/robot-min {s["mean_role_switches_per_robot_minute"]:.2f}')
PY
}

naive="$root/configs/naive/team.toml"
reference="$root/configs/reference/team.toml"
# In order of importance (a slow machine may stop early): the tuned team and the thesis as
# written against naive, csbp's strategies against the reference opponent, then each deviation
# switched back alone.
table="${TABLE:-all}"
if [[ "$table" == all || "$table" == main ]]; then
    run "$root/configs/two_wings/team.toml" "$naive" tuned_vs_naive
    run "$root/configs/thesis/team.toml" "$naive" thesis_vs_naive
    for team in two_wings thesis captain; do
        run "$root/configs/$team/team.toml" "$reference" "${team}_vs_reference"
    done
    run "$reference" "$naive" reference_vs_naive
    run "$root/configs/captain/team.toml" "$naive" captain_vs_naive
    run "$root/configs/offensive_defensive/team.toml" "$naive" offensive_defensive_vs_naive
fi
if [[ "$table" == all || "$table" == deviations ]]; then
    for v in racers_all_wings race_at_once successor_all no_kick_off_table no_collapse; do
        run "$variants/$v/team.toml" "$naive" "${v}_vs_naive"
    done
fi
if [[ "$table" == all || "$table" == strategies ]]; then
    # csbp's own strategies against each other: distributed (tuned), thesis as written, captain.
    run "$root/configs/two_wings/team.toml" "$root/configs/thesis/team.toml" two_wings_vs_thesis
    run "$root/configs/two_wings/team.toml" "$root/configs/captain/team.toml" two_wings_vs_captain
    run "$root/configs/thesis/team.toml" "$root/configs/captain/team.toml" thesis_vs_captain
fi
if [[ "$table" == round_robin ]]; then
    teams=()
    for file in "$root"/configs/*/team.toml; do
        teams+=("$(basename "$(dirname "$file")")")
    done
    for ((i = 0; i < ${#teams[@]}; i++)); do
        for ((j = i + 1; j < ${#teams[@]}; j++)); do
            run "$root/configs/${teams[i]}/team.toml" "$root/configs/${teams[j]}/team.toml" "${teams[i]}_vs_${teams[j]}"
        done
    done
fi
echo "JSON in $out"
