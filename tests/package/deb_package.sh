#!/usr/bin/env bash
# The Debian package, as `./run package` builds it (CPack), unpacked into a scratch root: its
# control fields, its Depends from dpkg-shlibdeps, and a TunnelLab that runs from that root
# (installed_checks.sh). apt must be able to install it from the archive's packages.
set -euo pipefail
# Arguments: the build tree, the source tree, the project's version.
source "$2/tests/package/installed_checks.sh"

# In the scratch folder, not the build tree: the package (packages/, relative to the working
# folder) and CPack's staging tree (-B).
cpack --config "$TL_BUILD/CPackConfig.cmake" -G DEB -B "$work/cpack" > cpack.txt 2>&1 ||
  { cat cpack.txt; fail "cpack"; }
debs=("$work"/packages/tunnellab_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || { cat cpack.txt; fail "no single tunnellab_*.deb"; }
deb=${debs[0]}
arch=$(dpkg --print-architecture)
[ "$(basename "$deb")" = "tunnellab_${VERSION}-1_${arch}.deb" ] || fail "package file name $(basename "$deb")"

field() { dpkg-deb --field "$deb" "$1"; }
[ "$(field Package)" = tunnellab ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$VERSION-1" ] || fail "Version: $(field Version), not the project's $VERSION-1"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ "$(field Section)" = science ] || fail "Section: $(field Section)"
# A short description and a long one of several lines.
[ "$(dpkg-deb --field "$deb" Description | wc -l)" -ge 5 ] || fail "the long description is missing"
# dpkg-shlibdeps found the shared libraries the programs load: Qt, Qwt, libgomp (not OpenBLAS,
# which no program opens: model/biem/lapack.hpp); libcomedi0 is named for its udev rule and
# group. SQLite, Nettle and toml++ are linked in: no package of theirs is needed.
depends=$(field Depends)
for package in libqt5widgets5 libqt5svg5 libqwt-qt5-6 libcomedi0 libgomp1; do
  grep -qE "(^|, )$package( |,|$)" <<<"$depends" || fail "Depends lacks $package: $depends"
done
for package in libsqlite3-0 libnettle8 libtomlplusplus3 libopenblas0; do
  if grep -qE "(^|, )$package( |,|$)" <<<"$depends"; then fail "Depends has $package: $depends"; fi
done
# No maintainer scripts: the iocard group and the udev rule for /dev/comedi* are libcomedi0's.
if dpkg-deb --ctrl-tarfile "$deb" | tar -t | grep -qE 'postinst|postrm|preinst|prerm'; then
  fail "the package has maintainer scripts"
fi
# apt can resolve every dependency from the archive (a simulation: nothing is installed).
apt-get install --simulate --no-install-recommends -q "$deb" > apt.txt 2>&1 ||
  { cat apt.txt; fail "apt-get cannot install $deb"; }

dpkg-deb -x "$deb" root
[ -f root/usr/share/doc/tunnellab/changelog.Debian.gz ] || fail "no changelog.Debian.gz"
check_installed "$work/root/usr"
echo "package $(basename "$deb"): all checks passed"
