#!/usr/bin/env bash
# Reprocessing a run from its raw scans with the calibration and fit it was recorded with gives
# back the recorded coefficients and uncertainties; the old reduction is kept beside the new.
set -euo pipefail
TL=$1
SRC=$2
source "$SRC/tests/support/lib.sh"
write_sessions 'speed = 20' 'gap_over_d = [0.2, 0.5]' 'pitch_deg = [0, 10]'
for kind in calibration tare run; do
  "$TL" record $kind.toml --db t.db --quiet > /dev/null
done

# The calibration and tare sessions are runs too (schema 6): the measurement run is the last.
run=$(sqlite3 t.db "SELECT id FROM runs WHERE kind = 'measurement'")
cal=$(sqlite3 t.db "SELECT id FROM calibrations")
"$TL" reprocess --db t.db --run "$run" --calibration "$cal" > reprocess.txt
n=$(sqlite3 t.db "SELECT count(*) FROM reductions r JOIN points p ON p.id = r.point_id
                  WHERE p.run_id = $run AND p.kind = 'measurement'")
# Each point was reduced as it was taken and again once its position's closing zero reading
# corrected the drift (docs/sessions.md); reprocessing adds a third.
[ "$n" -eq 12 ] || fail "expected 8 recorded (as taken, drift-corrected) and 4 new reductions, found $n"
# Same raw scans, calibration, fit, settings and zero readings: the recorder's drift-corrected
# numbers, to rounding (1e-9 relative: the mean is recomputed from the stored counts instead of
# the volts, in another order).
bad=$(sqlite3 t.db "SELECT count(*) FROM reductions a JOIN reductions b
                     ON a.point_id = b.point_id AND a.is_current = 0 AND b.is_current = 1
                        AND a.notes LIKE '%zero drift corrected%'
                    WHERE abs(a.cs - b.cs) > 1e-9 * abs(a.cs) + 1e-12
                       OR abs(a.cm - b.cm) > 1e-9 * abs(a.cm) + 1e-12
                       OR abs(a.u_cs - b.u_cs) > 1e-6 * a.u_cs")
corrected=$(sqlite3 t.db "SELECT count(*) FROM reductions WHERE notes LIKE '%zero drift corrected%'")
[ "$corrected" -eq 4 ] || fail "expected the 4 recorded drift-corrected reductions, found $corrected"
[ "$bad" -eq 0 ] || { sqlite3 t.db "SELECT point_id, is_current, cs, u_cs, cm FROM reductions"; fail "$bad reductions differ"; }
"$TL" db check --db t.db > /dev/null || fail "db check after reprocess"
echo ok
