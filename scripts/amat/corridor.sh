#!/usr/bin/env bash
# The aerocapture corridor of EDLA beside AMAT's, on the same inputs and world:
#   scripts/amat/corridor.sh
# Makes a scratch virtual environment (target/amat-venv) with the pinned AMAT 2.3.0 from PyPI
# (its own pinned numpy, scipy, …), exports each case's atmosphere from EDLA as a table, runs
# AMAT's overshoot and undershoot bisections (scripts/amat/corridor.py, AMAT set to EDLA's R and
# μ, no J2, no rotation) and `edla corridor`, and prints both with their times. AMAT takes about
# a minute per corridor here; nothing of it is committed.
set -euo pipefail
cd "$(dirname "$0")/../.."
VENV=target/amat-venv
if [ ! -x "$VENV/bin/python" ] || ! "$VENV/bin/python" -c "import AMAT" 2>/dev/null; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q "amat==2.3.0"
fi
cargo build -q --release
cargo build -q --release -p edla-core --example atmosphere_table
EDLA=target/release/edla
ATM=target/release/examples/atmosphere_table
OUT=target/amat-corridor
mkdir -p "$OUT"

# case: file, AMAT planet, R (m), μ, mass, C_D, D (m), L/D, R_n, h0 (km), v0 (km/s),
# apoapsis (km), bracket, β ratio (empty: lift)
run_case() {
  local file=$1 planet=$2 radius=$3 mu=$4 mass=$5 cd=$6 dia=$7 ld=$8 rn=$9 h0=${10} v0=${11}
  local apo=${12} steep=${13} shallow=${14} ratio=${15:-}
  local top; top=$(python3 -c "print(max(200, $h0 + 100))")
  "$ATM" "$file" "$top" 100 > "$OUT/$planet.dat"
  local area beta
  area=$(python3 -c "import math; print(math.pi * $dia ** 2 / 4)")
  beta=$(python3 -c "print($mass / ($cd * $area))")
  local amat edla_flags=()
  [ -n "$ratio" ] && edla_flags=(--drag-modulation --beta-ratio "$ratio")
  amat=$("$VENV/bin/python" scripts/amat/corridor.py "$planet" "$radius" "$mu" "$OUT/$planet.dat" \
    "$mass" "$beta" "$ld" "$area" "$rn" "$h0" "$v0" "$apo" "$steep" "$shallow" $ratio)
  "$EDLA" corridor "$file" --apoapsis-km "$apo" --bracket-deg="$steep,$shallow" "${edla_flags[@]}" \
    --json "$OUT/edla.json" > /dev/null
  python3 - "$OUT/edla.json" "$amat" "$file${ratio:+ (drag modulation ×$ratio)}" <<'PY'
import json, sys
e = json.load(open(sys.argv[1])); a = json.loads(sys.argv[2])
print(sys.argv[3])
for k in ("overshoot_flight_path_deg", "undershoot_flight_path_deg"):
    d = None if a[k] is None else e[k] - a[k]
    print(f"  {k:<28} EDLA {e[k]:12.6f}  AMAT {a[k]:12.6f}  difference {d:+.2e}°")
print(f"  time                         EDLA {e['solve_time_s']:.3f} s  AMAT {a['time_s']:.1f} s  ({a['time_s'] / e['solve_time_s']:.0f}×)")
PY
}

run_case scenarios/aerocapture/mars.toml mars 3396200 4.282837e13 3300 1.45 4.5 0.24 1.125 120 6.0 2000 -30 -2
run_case scenarios/aerocapture/mars.toml mars 3396200 4.282837e13 3300 1.45 4.5 0.24 1.125 120 6.0 2000 -30 -2 3
run_case scenarios/aerocapture/titan.toml titan 2574730 8.97814e12 3000 1.4 3.75 0.25 1.0 1000 6.5 1700 -50 -20
