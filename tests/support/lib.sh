# What the shell tests share (tests/e2e, tests/app). Source it with SRC set to the source tree:
# it moves into a scratch folder that is removed on exit.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# vehicle.toml, a 6:1 spheroid with a coarse mesh (the chain, not the panel code, is under test),
# and three session scripts: calibration.toml (Table 5.2, 27 cases), tare.toml (6 speeds) and
# run.toml, a run of the vehicle whose [run] lines after the vehicle are the arguments.
write_sessions() {
  cat > vehicle.toml <<'TOML'
[vehicle]
name = "spheroid 6:1"
units = "m"
shape = "spheroid"
length = 0.6
diameter = 0.1
pivot = [0.3, 0.0, 0.0]
[panels]
around = 8
along = 16
TOML
  local header
  header=$(printf '[session]\nrig = "%s/examples/rig.toml"' "$SRC")
  printf '%s\nkind = "calibration"\n[calibration]\nschedule = "%s/examples/calibration/table-5.2.toml"\n' \
    "$header" "$SRC" > calibration.toml
  printf '%s\nkind = "tare"\n[tare]\nspeeds = [4, 8, 12, 16, 20, 24]\n' "$header" > tare.toml
  { printf '%s\nkind = "run"\n[run]\nvehicle = "vehicle.toml"\n' "$header"; printf '%s\n' "$@"; } > run.toml
}
