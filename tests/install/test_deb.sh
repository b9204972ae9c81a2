#!/usr/bin/env bash
# cpack -G DEB: the package's control file and contents. With no clean Debian 12 container at
# hand, "installs with apt-get install ./hcut_*.deb" is checked by inspection: every dependency is
# a Debian package apt knows, the files are under /usr where Debian's loader, CMake and python3
# look, and the unpacked programs and module run.
# usage: test_deb.sh BUILD_DIR VERSION PYTHON
set -euo pipefail
build=$1 version=$2 python=$3
tmp=$(mktemp -d /tmp/hcut-deb-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/out" > "$tmp/cpack.log" 2>&1) ||
  { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$(ls "$tmp"/out/hcut_"$version"_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || { cat "$tmp/cpack.log"; fail "no hcut_${version}_*.deb"; }
echo "package: $(basename "$deb")"
dpkg-deb -I "$deb" control
depends=$(dpkg-deb -f "$deb" Depends)
[ "$(dpkg-deb -f "$deb" Package)" = hcut ] || fail "package name"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "package version"
for needed in libc6 libstdc++6 libopenmesh1 libtinyobjloader2rc10 python3-numpy "python3 (>="; do
  case "$depends" in *"$needed"*) ;; *) fail "Depends lacks $needed: $depends" ;; esac
done
# Every dependency is a package apt knows (when apt's lists are there).
if apt-cache show libc6 > /dev/null 2>&1; then
  for pkg in $(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*)//; s/ //g' | sort -u); do
    apt-cache show "$pkg" > /dev/null 2>&1 || fail "dependency $pkg is not a package apt knows"
  done
  echo "every dependency is known to apt"
fi

dpkg-deb -c "$deb" | awk '{print $6}' > "$tmp/files"
for f in ./usr/bin/hcut ./usr/include/hcut/pipeline/pipeline.h ./usr/include/hcut/hcut_version.h; do
  grep -qx "$f" "$tmp/files" || fail "$f not in the package"
done
grep -q '^\./usr/lib/\(.*/\)\?libhcut\.so\.' "$tmp/files" || fail "libhcut.so not in the package"
grep -q '^\./usr/lib/\(.*/\)\?cmake/hcut/hcutConfig\.cmake$' "$tmp/files" || fail "hcutConfig.cmake not in the package"
module=$(grep '^\./usr/lib/python3[.0-9]*/dist-packages/hcut\..*\.so$' "$tmp/files" | head -1)
[ -n "$module" ] || fail "the Python module is not under /usr/lib/python3*/dist-packages"
grep -q '^\./usr/local' "$tmp/files" && fail "files under /usr/local"
if [ -e "$build/hcut-view" ]; then
  for f in ./usr/bin/hcut-view ./usr/share/applications/hcut-view.desktop \
           ./usr/share/icons/hicolor/scalable/apps/hcut-view.svg; do
    grep -qx "$f" "$tmp/files" || fail "$f not in the package"
  done
  case "$depends" in *libglfw3*) ;; *) fail "Depends lacks libglfw3: $depends" ;; esac
fi
# Debian's python3 looks in that folder.
"$python" -c "import sys; d = '${module#.}'.rsplit('/', 1)[0]; assert d in sys.path, (d, sys.path)" ||
  fail "python3 does not look in $(dirname "$module")"

# Unpacked, the programs and the module run.
dpkg-deb -x "$deb" "$tmp/root"
[ "$("$tmp/root/usr/bin/hcut" --version)" = "hcut $version" ] || fail "unpacked hcut --version"
(cd "$tmp" && PYTHONPATH="$tmp/root/$(dirname "$module")" "$python" -c "import hcut; assert hcut.__file__.startswith('$tmp/root'); print('import hcut:', hcut.__version__)") ||
  fail "unpacked module does not import"
echo "PASS"
