#!/usr/bin/env bash
# The thesis's full-scale 27 ft CSDL (examples/csdl666.inp) in the 24-in rig on the mock: its
# loads are far beyond the balance, so the load cells clip at every point. Every point is stored
# flagged clipped with its clipped samples per channel and no uncertainty, the export says
# "clipped", and the run stops after three points saying why (the balance's range, the model's
# size) instead of taking the whole sweep.
set -euo pipefail
TL=$1
SRC=$2
source "$SRC/tests/support/lib.sh"

write_sessions 'deflection_fit = "none"'
cat > run.toml <<TOML
[session]
kind = "run"
rig = "$SRC/examples/rig.toml"
samples = 100
[run]
vehicle = "$SRC/examples/csdl666.inp"
panels = "8x20"
deflection_fit = "none"
speed = 20
gap_over_d = [0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5]
TOML
"$TL" record calibration.toml --db t.db --quiet > /dev/null
status=0
"$TL" record run.toml --db t.db --quiet > out.txt 2>&1 || status=$?
[ "$status" -eq 3 ] || { cat out.txt; fail "a clipping run exited $status, expected 3 (stopped)"; }
grep -q "3 of the first 3 points clipped" out.txt || fail "no reason for the stop: $(cat out.txt)"
grep -q "calibrated up to" out.txt || fail "the stop does not name the balance's range: $(cat out.txt)"
# The rig's length unit is the inch: 27 ft is 324 in.
grep -q "csdl666.inp, 324 in long" out.txt || fail "the stop does not name the model's size: $(cat out.txt)"
run=$(sqlite3 t.db "SELECT max(id) FROM runs WHERE kind = 'measurement'")
[ "$(sqlite3 t.db "SELECT status FROM runs WHERE id = $run")" = aborted ] || fail "the run is not marked aborted"
[ "$(sqlite3 t.db "SELECT count(*) FROM points WHERE run_id = $run AND kind = 'measurement'")" -eq 3 ] \
  || fail "the run did not stop after three points"
# Stored flagged, with the clipped samples per channel, and no uncertainty (NULL, never tiny).
[ "$(sqlite3 t.db "SELECT count(*) FROM points WHERE run_id = $run AND kind = 'measurement' AND quality = 'clipped'")" -eq 3 ] \
  || fail "the clipped points are not flagged in the store"
[ "$(sqlite3 t.db "SELECT count(*) FROM point_channels c JOIN points p ON p.id = c.point_id
                   WHERE p.run_id = $run AND p.kind = 'measurement' AND c.clipped > 0")" -gt 0 ] \
  || fail "no clipped samples counted per channel"
[ "$(sqlite3 t.db "SELECT count(*) FROM reductions r JOIN points p ON p.id = r.point_id
                   WHERE p.run_id = $run AND (r.u_cs IS NOT NULL OR r.u_cm IS NOT NULL)")" -eq 0 ] \
  || fail "a clipped point has an uncertainty"
# Exported with its quality, the uncertainty cell empty.
"$TL" export --db t.db --run "$run" --csv run.csv 2> /dev/null
head -1 run.csv | grep -q ',quality$' || fail "export has no quality column: $(head -1 run.csv)"
[ "$(tail -n +2 run.csv | grep -c ',clipped$')" -eq 3 ] || fail "export does not say clipped: $(cat run.csv)"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "u_Cs") c = i; if (!c) exit 1; next }
         $c != "" { exit 1 }' run.csv || fail "export gives a clipped point a u_Cs: $(cat run.csv)"
# Reprocessing keeps the flag and gives no uncertainty either.
"$TL" reprocess --db t.db --run "$run" --calibration 1 > /dev/null
[ "$(sqlite3 t.db "SELECT count(*) FROM reductions r JOIN points p ON p.id = r.point_id
                   WHERE p.run_id = $run AND r.is_current = 1 AND r.u_cs IS NULL AND r.notes LIKE 'clipped%'")" -eq 3 ] \
  || fail "reprocessing gave clipped points a normal reduction"
echo "ok"
