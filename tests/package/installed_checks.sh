# What an installed TunnelLab must be, wherever it was installed (cmake --install into a prefix,
# or the Debian package unpacked under a root). The tests in this folder source it with their
# arguments: the build tree, the source tree and the project's version. It sources
# tests/support/lib.sh, so they run in a scratch folder.
TL_BUILD=$1
SRC=$2
VERSION=$3
source "$SRC/tests/support/lib.sh"

# check_runs PREFIX: the programs run from PREFIX with their own library, found through their
# RUNPATH inside PREFIX (not in the build tree, whose path is nowhere in them), and the
# installed tunnellab records the calibration of Table 5.2 from the installed examples (so the
# session scripts' relative paths to the rig and schedule hold where they are installed).
check_runs() {
  local prefix=$1 program
  for program in tunnellab tunnellab-gui tunnellab-plot; do
    local bin="$prefix/bin/$program"
    [ -x "$bin" ] || fail "$bin is not installed"
    ldd "$bin" > ldd.txt
    if grep -q "not found" ldd.txt; then cat ldd.txt; fail "$program: a library is not found"; fi
    grep -q "libtl_passive_openmp_wait.so => $prefix/" ldd.txt ||
      { cat ldd.txt; fail "$program loads libtl_passive_openmp_wait.so from outside $prefix"; }
    readelf -d "$bin" | grep -E 'RPATH|RUNPATH' > runpath.txt || fail "$program has no RUNPATH"
    grep -qF '$ORIGIN/../lib' runpath.txt || { cat runpath.txt; fail "$program: RUNPATH not relative"; }
    if grep -qF "$TL_BUILD" runpath.txt; then cat runpath.txt; fail "$program points into the build tree"; fi
  done
  [ "$("$prefix/bin/tunnellab" --version)" = "tunnellab $VERSION" ] ||
    fail "installed tunnellab --version: $("$prefix/bin/tunnellab" --version)"
  # Offscreen by itself: --version needs no display.
  [ "$(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$prefix/bin/tunnellab-gui" --version 2>&1)" \
    = "tunnellab-gui $VERSION" ] || fail "installed tunnellab-gui --version"
  local examples="$prefix/share/tunnellab/examples"
  rm -f lab.db
  "$prefix/bin/tunnellab" record "$examples/sessions/calibration.toml" --db lab.db --quiet > cal.txt ||
    { cat cal.txt; fail "the installed calibration session did not run"; }
  grep -q "calibration 1 stored: 27 cases" cal.txt || { cat cal.txt; fail "calibration summary"; }
  # tunnellab plot draws with the installed tunnellab-plot beside it (app/plot_exec.cpp): a
  # calibration session has no coefficients, so the drawer itself must say so (exit 2).
  local plot_status=0
  "$prefix/bin/tunnellab" plot --db lab.db --run 1 --out plots > plot.txt 2>&1 || plot_status=$?
  [ $plot_status -eq 2 ] && ! grep -q "could not be started" plot.txt ||
    { cat plot.txt; fail "installed tunnellab plot (exit $plot_status)"; }
}

# check_installed PREFIX: check_runs, and the examples, the documentation, the desktop entry,
# the manual pages and the completion under PREFIX (…/usr for a package).
check_installed() {
  local prefix=$1
  check_runs "$prefix"
  # The examples keep the repository's layout: every vehicle, rig, schedule, case table and
  # session script of examples/ (not the scripts that run from a source tree).
  local examples="$prefix/share/tunnellab/examples"
  (cd "$SRC/examples" && find . -type f \( -name '*.toml' -o -name '*.csv' -o -name '*.inp' \) \
      -not -path './sweeps/*' | sort) > expected.txt
  [ -s expected.txt ] || fail "no examples found in $SRC/examples"
  (cd "$examples" && find . -type f | sort) > installed.txt
  diff expected.txt installed.txt || fail "the installed examples differ from examples/"
  (cd "$SRC/examples" && xargs cat < "$OLDPWD/expected.txt") > expected-bytes
  (cd "$examples" && xargs cat < "$OLDPWD/expected.txt") | cmp -s - expected-bytes ||
    fail "an example file changed on its way to $examples"

  local doc="$prefix/share/doc/tunnellab"
  [ -f "$doc/README.md" ] && [ -f "$doc/copyright" ] || fail "README.md or copyright not in $doc"
  diff -r "$SRC/docs" "$doc/docs" || fail "$doc/docs is not the repository's docs/"

  # The desktop entry is valid, starts the installed window and names the installed icon.
  local desktop="$prefix/share/applications/tunnellab.desktop"
  desktop-file-validate "$desktop" || fail "desktop-file-validate $desktop"
  local exec icon
  exec=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")
  icon=$(sed -n 's/^Icon=//p' "$desktop")
  [ -x "$prefix/bin/$exec" ] || fail "the desktop entry starts $exec, which is not installed"
  [ -f "$prefix/share/icons/hicolor/scalable/apps/$icon.svg" ] || fail "no icon $icon.svg"

  # shellcheck disable=SC1091
  source "$prefix/share/bash-completion/completions/tunnellab"
  check_manual_pages "$prefix"
  check_completion "$prefix"
}

# A manual page for tunnellab, tunnellab-gui and each command the installed tunnellab lists,
# named after it, with the command's own description as its NAME line.
check_manual_pages() {
  local prefix=$1 man="$1/share/man/man1" name description
  for name in tunnellab tunnellab-gui; do
    zgrep -q "^\.TH ${name^^} \"1\"" "$man/$name.1.gz" || fail "no manual page $name(1)"
  done
  # Every installed program has its page (tunnellab-mpi's is written by hand: packaging/).
  for name in "$prefix"/bin/*; do
    name=$(basename "$name")
    zgrep -q "^\.TH ${name^^} " "$man/$name.1.gz" || fail "no manual page $name(1)"
  done
  # The list of commands, read as the installed completion (sourced above) reads it.
  "$prefix/bin/tunnellab" --help | _tunnellab_subcommands > commands.txt
  [ "$(wc -l < commands.txt)" -ge 10 ] || fail "tunnellab --help lists fewer than 10 commands"
  while IFS=$'\t' read -r name description; do
    [ -f "$man/tunnellab-$name.1.gz" ] || fail "no manual page tunnellab-$name(1)"
    zcat "$man/tunnellab-$name.1.gz" > page.1
    # help2man escapes '-' as '\-' and the page starts the description in lower case.
    sed -n '/^\.SH NAME/{n;s/\\-/-/g;p}' page.1 | grep -qiF -- "${description%.}" ||
      fail "tunnellab-$name(1): its NAME is not \"$description\""
    grep -qF '.BR tunnellab (1)' page.1 || fail "tunnellab-$name(1) does not point back to tunnellab(1)"
  done < commands.txt
}

# The bash completion, run against the installed program: commands, nested commands, an
# option's name and the choices of its value, as the commands' --help lists them. Each case runs
# in this shell (not in $(...)), so that the completion's cache of help texts is kept.
check_completion() {
  local prefix=$1 expected
  completes() {  # completes "EXPECTED" WORD...: the last word completes to EXPECTED
    local want=$1
    shift
    COMP_WORDS=("$prefix/bin/tunnellab" "$@")
    COMP_CWORD=$#
    _tunnellab
    [ "${COMPREPLY[*]}" = "$want" ] || fail "completion of 'tunnellab $*': '${COMPREPLY[*]}', not '$want'"
  }
  completes export ex
  completes --inp-units mesh --inp-u
  completes --run db points --ru
  expected=$("$prefix/bin/tunnellab" db --help | _tunnellab_subcommands | cut -f1 | tr '\n' ' ')
  completes "${expected% }" db ""
  expected=$("$prefix/bin/tunnellab" mesh --help | grep -- '--inp-units' | grep -o '{[^}]*}' | tr -d '{}' | tr ',' ' ')
  completes "$expected" mesh --inp-units ""
}
