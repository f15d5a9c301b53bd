#!/usr/bin/env bash
# One set of units: a rig file in m/s and N makes record, export, db points, acquire and
# calibrate read and speak m/s and N, the notebook keeps SI either way (20 ft/s is stored as
# 6.096 m/s exactly), an option overrides the rig file, and a unit that does not exist is refused
# naming its key or option and the accepted names.
set -u
TL=$1
SRC=$2
source "$SRC/tests/support/lib.sh"

write_sessions 'deflection_fit = "latest"' 'prediction_curve = 0' 'gap_over_d = [0.3, 0.5]'
# The thesis's rig (ft/s, lbf, lbf·in) and the same rig written in m/s and N: the tunnel line
# per_rpm is in the speed unit, so it is converted too (0.0286 ft/s = 0.00871728 m/s per rpm).
sed -e 's|^speed_unit = .*|speed_unit = "m/s"|' -e 's|^force_unit = .*|force_unit = "N"|' \
  -e 's|^moment_unit = .*|moment_unit = "N*m"|' -e 's|^per_rpm = .*|per_rpm = 0.00871728|' \
  "$SRC/examples/rig.toml" > rig_si.toml
grep -q '^speed_unit = "m/s"' rig_si.toml && grep -q '^force_unit = "N"' rig_si.toml ||
  fail "examples/rig.toml no longer has the speed_unit and force_unit lines this test rewrites"
for f in calibration.toml tare.toml run.toml; do
  sed -i '/^\[session\]/a samples = 20' "$f"
  sed "s|^rig = .*|rig = \"rig_si.toml\"|" "$f" > "si_$f"
done
# The same speeds in each rig's unit: 4 .. 24 ft/s and 1.2192 .. 7.3152 m/s; a run at 20 ft/s.
sed -i 's|^speeds = .*|speeds = [1.2192, 2.4384, 3.6576, 4.8768, 6.096, 7.3152]|' si_tare.toml
echo 'speed = 20' >> run.toml
echo 'speed = 6.096' >> si_run.toml

"$TL" record si_calibration.toml --db si.db --quiet > cal.txt 2>&1 || fail "SI calibration: $(tail -3 cal.txt)"
"$TL" record si_tare.toml --db si.db > tare.txt 2>&1 || fail "SI tare: $(tail -3 tare.txt)"
grep -qE "^\[6/6\] U 7.32 m/s  Z-force error -?[0-9.]+ N$" tare.txt || fail "the tare's lines are not in m/s and N: $(cat tare.txt)"
grep -qE " N \(U in m/s\), rms residual [0-9.]+ N(;|$)" tare.txt || fail "the tare's fit is not in N and m/s: $(tail -1 tare.txt)"
grep -q "ft/s" tare.txt && fail "the SI tare still speaks ft/s: $(grep ft/s tare.txt)"
# The notebook is SI whatever the rig: the ft/s sessions below continue from its calibration.
cp si.db ft.db
"$TL" record si_run.toml --db si.db > run.txt 2>&1 || fail "SI run: $(tail -3 run.txt)"
grep -q "U 6.10 m/s" run.txt || fail "the run's lines are not in m/s: $(cat run.txt)"
# The same run from the ft/s rig: its 20 ft/s and the SI rig's 6.096 m/s are one stored speed.
"$TL" record tare.toml --db ft.db > tare_ft.txt 2>&1 || fail "ft/s tare"
grep -qE "^\[6/6\] U 24.00 ft/s  Z-force error -?[0-9.]+ lbf$" tare_ft.txt || fail "the ft/s tare's lines: $(cat tare_ft.txt)"
grep -qE " lbf \(U in ft/s\), rms residual [0-9.]+ lbf(;|$)" tare_ft.txt || fail "the ft/s tare's fit: $(tail -1 tare_ft.txt)"
"$TL" record run.toml --db ft.db --speed-unit kn > knots.txt 2>&1 || fail "ft/s run: $(tail -3 knots.txt)"
# record's option changes what it says, not how the script is read: 20 ft/s is 11.85 kn.
grep -q "U 11.85 kn" knots.txt || fail "record --speed-unit kn: $(cat knots.txt)"
si_u=$(sqlite3 si.db "SELECT speed_mps FROM points WHERE kind = 'measurement' LIMIT 1")
ft_u=$(sqlite3 ft.db "SELECT speed_mps FROM points WHERE kind = 'measurement' LIMIT 1")
python3 -c "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); assert abs(a - 6.096) < 1e-12 and abs(b - 6.096) < 1e-12, (a, b)" "$si_u" "$ft_u" ||
  fail "stored speeds $si_u (m/s rig) and $ft_u (ft/s rig) are not both 6.096 m/s"

run=$(sqlite3 si.db "SELECT max(id) FROM runs WHERE kind = 'measurement'")
# db points and export: the rig file's units, the option over them, the defaults without both.
"$TL" db points --db si.db --run "$run" --rig rig_si.toml > points_si.txt || fail "db points --rig"
grep -q "U \[m/s\]" points_si.txt || fail "db points --rig: no 'U [m/s]' header: $(head -2 points_si.txt)"
grep -qE "measurement +6\.0960 " points_si.txt || fail "db points --rig: 6.096 m/s not shown: $(cat points_si.txt)"
"$TL" db points --db si.db --run "$run" > points_ft.txt || fail "db points"
grep -q "U \[ft/s\]" points_ft.txt || fail "db points: no 'U [ft/s]' header"
grep -qE "measurement +20\.0000 " points_ft.txt || fail "db points: 6.096 m/s is not 20 ft/s: $(cat points_ft.txt)"
grep -q "height \[in\]" points_ft.txt || fail "db points: the height's unit is not named"
"$TL" db points --db si.db --run "$run" --rig rig_si.toml --speed-unit kn | grep -q "U \[kn\]" ||
  fail "db points: --speed-unit does not win over the rig file"

"$TL" export --db si.db --run "$run" --rig rig_si.toml --csv si.csv 2> /dev/null || fail "export --rig"
"$TL" export --db si.db --run "$run" --csv ft.csv 2> /dev/null || fail "export"
python3 - <<'PY' || fail "export's units"
import csv, json
si = list(csv.DictReader(open("si.csv")))
ft = list(csv.DictReader(open("ft.csv")))
assert all(abs(float(r["speed_m_s"]) - 6.096) < 1e-12 for r in si), si[0]
# 6.096 m/s / 0.3048 m/ft = 20 ft/s, to the last bits of a double.
assert all(abs(float(r["speed_ft_s"]) - 20.0) < 1e-12 for r in ft), ft[0]
assert [r["Cs"] for r in si] == [r["Cs"] for r in ft]  # coefficients are dimensionless
meta = json.load(open("si.meta.json"))
assert meta["units"] == {"speed": "m/s", "force": "N", "moment": "N·m", "length": "in"}, meta["units"]
assert json.load(open("ft.meta.json"))["units"]["speed"] == "ft/s"
PY

# acquire: --speed and --load in the command's units. The same true state written in ft/s and
# lbf (the defaults), in m/s and N (the rig file) or by options gives the same volts bit for bit
# (the same seed; 40 N and 2 N·m written in lbf and lbf·in to 17 digits, so that they differ
# from the SI values by a rounding, far below the converter's 12-bit step).
point() { "$TL" acquire --samples 50 --seed 7 --json "$@" | grep -v elapsed_s; }
lbf=$(python3 -c 'print(repr(-40 / 4.4482216152605) + ",0," + repr(2 / (4.4482216152605 * 0.0254)))')
point --speed 20 --load "0,0,$lbf,0" > a_ft.json || fail "acquire in ft/s, lbf"
point --rig rig_si.toml --speed 6.096 --load 0,0,-40,0,2,0 > a_rig.json || fail "acquire --rig"
point --speed 6.096 --load 0,0,-40,0,2,0 --speed-unit m/s --force-unit N > a_opt.json || fail "acquire --speed-unit"
cmp -s a_ft.json a_rig.json || fail "acquire: 20 ft/s and 8.99 lbf read other volts than 6.096 m/s and 40 N"
cmp -s a_rig.json a_opt.json || fail "acquire: the options read other volts than the rig file"
cmp -s a_ft.json <(point --speed 0) && fail "acquire: the speed and load had no effect"
"$TL" acquire --samples 20 --rig rig_si.toml --speed 6.096 --load 0,0,-40,0,2,0 > a.txt || fail "acquire table"
grep -q "mock tunnel: U 6.10 m/s; true load .*Fz -40.00 N .*My 2.00 N·m" a.txt || fail "acquire: $(head -3 a.txt)"

# calibrate: a cases file that states its units is read in them whatever the lab's; one that
# does not is read in the lab's (here N and N·m, from the rig file).
"$TL" calibrate --cases "$SRC/examples/calibration/table-5.2-cases.csv" --rig rig_si.toml --json > c1.json || fail "calibrate"
grep -v '^# units' "$SRC/examples/calibration/table-5.2-cases.csv" > bare.csv
"$TL" calibrate --cases bare.csv --rig rig_si.toml --json > c2.json || fail "calibrate --rig"
"$TL" calibrate --cases bare.csv --json > c3.json || fail "calibrate, the defaults"
python3 - <<'PY' || fail "calibrate's units"
import json
assert json.load(open("c1.json"))["units"]["force"] == "lb"
assert json.load(open("c2.json"))["units"]["moment"] == "N·m"
assert json.load(open("c3.json"))["units"]["moment"] == "lbf·in"
PY

# A unit that does not exist: exit 2, the key (or option) named, the accepted names listed.
sed 's|^speed_unit = .*|speed_unit = "mph"|' rig_si.toml > rig_bad.toml
sed 's|^rig = .*|rig = "rig_bad.toml"|' si_run.toml > bad_run.toml
"$TL" record bad_run.toml --db bad.db > out.txt 2> err.txt
[ $? -eq 2 ] || fail "speed_unit = mph: expected exit 2"
line=$(grep -n '^speed_unit' rig_bad.toml | cut -d: -f1)
grep -q "rig_bad.toml:$line: rig.speed_unit: unknown speed unit 'mph' (expected ft/s, m/s, kn or in/s)" err.txt ||
  fail "speed_unit = mph: $(cat err.txt)"
[ -e bad.db ] && fail "a refused rig left a notebook behind"
"$TL" export --db si.db --speed-unit furlong/s > out.txt 2> err.txt
[ $? -eq 2 ] || fail "--speed-unit furlong/s: expected exit 2"
grep -q -- "--speed-unit: unknown speed unit 'furlong/s'" err.txt || fail "--speed-unit furlong/s: $(cat err.txt)"
"$TL" acquire --force-unit kg > out.txt 2> err.txt
[ $? -eq 2 ] || fail "--force-unit kg: expected exit 2"
grep -q -- "--force-unit: unknown force unit 'kg' (expected N or lbf)" err.txt || fail "--force-unit kg: $(cat err.txt)"
echo "units ok"
