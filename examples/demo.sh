#!/usr/bin/env bash
# The main job: a simulated day in the water tunnel with the CSDL model, from calibration to
# plots, into demo-out/. Every number comes from the mock tunnel: the data are SIMULATED.
set -euo pipefail
cd "$(dirname "$0")/.."
TUNNELLAB=${TUNNELLAB:-build/app/tunnellab}
OUT=${1:-demo-out}
DB="$OUT/tunnellab.db"

say() { printf '\n\033[1m-- %s\033[0m\n' "$*"; }

mkdir -p "$OUT"
rm -f "$DB" "$DB-wal" "$DB-shm"   # the demo starts a fresh notebook each time
start=$(date +%s)

cat <<'NOTE'
TunnelLab demo. The tunnel, the dynamometer and the DAQ board are SIMULATED (the mock tunnel):
its "true" loads are TunnelLab's own BIEM prediction plus a viscous cross-flow term at
incidence, seen through a simulated balance with noise, drift, hum, 12-bit quantization,
shaft-pressure and window-deflection errors. No number below was measured in a tunnel.
NOTE

say "1. calibrate the dynamometer: Table 5.2, nine sequences x three weights = 27 cases"
"$TUNNELLAB" record examples/sessions/calibration.toml --db "$DB" --quiet

say "2. tare: window deflection against tunnel speed, shaft flush with the wall, no model"
"$TUNNELLAB" record examples/sessions/tare.toml --db "$DB" --quiet

say "3. measurement run: CSDL model, gap sweep at pitch 0 and ±10 deg, 20 ft/s"
"$TUNNELLAB" record examples/sessions/gap-sweep.toml --db "$DB"

run=$(sqlite3 "$DB" "SELECT max(id) FROM runs")

say "4. export the coefficient table and plot it beside the prediction"
"$TUNNELLAB" export --db "$DB" --run "$run" --csv "$OUT/coefficients.csv"
# Qt wants a runtime directory even offscreen; give it a private one rather than a warning.
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
"$TUNNELLAB" plot --db "$DB" --run "$run" --out "$OUT/plots"

say "summary: run $run (simulated), measured ± standard uncertainty beside the BIEM prediction"
# Columns by their header names, so a column added to the export never shifts this table.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  function pm(v, e) { return e == "" ? sprintf("%8.4f          ", v) : sprintf("%8.4f ± %6.4f", v, e) }
  { printf "%+6.1f  %6.3f  %8.4f ± %6.4f  %s   %9.5f ± %7.5f  %9.5f\n", $col["pitch_deg"],
      $col["gap_over_d"], $col["Cs"], $col["u_Cs"], pm($col["Cs_pred"], $col["Cs_pred_error"]),
      $col["Cm"], $col["u_Cm"], $col["Cm_pred"] }' \
  "$OUT/coefficients.csv" |
  (printf "%6s  %6s  %19s  %17s   %21s  %9s\n" "pitch" "gap/D" "Cs measured" "Cs pred ± e(BIEM)" "Cm measured" "Cm pred"; cat)

say "done in $(( $(date +%s) - start )) s: $DB, $OUT/coefficients.csv, $OUT/plots/"
echo "Inspect the notebook with: sqlite3 $DB '.tables'   or   $TUNNELLAB db runs --db $DB"
