#!/usr/bin/env bash
# cmake --install into a temporary prefix: the files are where they belong, the programs print
# their version, the Python module imports from there, and a tiny consumer project builds against
# find_package(hcut CONFIG) and computes what the CLI computes.
# usage: test_install.sh BUILD_DIR SOURCE_DIR VERSION PYTHON
set -euo pipefail
build=$1 src=$2 version=$3 python=$4
tmp=$(mktemp -d /tmp/hcut-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }

check() { [ -e "$prefix/$1" ] || fail "not installed: $1"; echo "installed: $1"; }
check bin/hcut
check include/hcut/pipeline/pipeline.h
check include/hcut/mesh/mesh_io.h
check include/hcut/geodesic/exact_geodesic.h
check include/hcut/hcut_version.h
found() { (cd "$prefix" && find . -path "./$1" | sed 's|^\./||' | sort | head -1); }
lib=$(found 'lib*/libhcut.so.*')
[ -n "$lib" ] || fail "libhcut.so not installed"; echo "installed: $lib"
config=$(found 'lib*/cmake/hcut/hcutConfig.cmake')
[ -n "$config" ] || fail "hcutConfig.cmake not installed"; echo "installed: $config"
module=$(found 'lib/python3*/dist-packages/hcut*.so')
[ -n "$module" ] || fail "the Python module is not installed"; echo "installed: $module"
[ "$("$prefix/bin/hcut" --version)" = "hcut $version" ] || fail "hcut --version: $("$prefix/bin/hcut" --version)"
if [ -e "$build/hcut-view" ]; then
  check bin/hcut-view
  check share/applications/hcut-view.desktop
  check share/icons/hicolor/scalable/apps/hcut-view.svg
  [ "$("$prefix/bin/hcut-view" --version)" = "hcut-view $version" ] || fail "hcut-view --version"
  grep -q '^Exec=hcut-view' "$prefix/share/applications/hcut-view.desktop" || fail "desktop file without Exec"
fi

# The installed module, with its own directory first on the path.
(cd "$tmp" && PYTHONPATH="$prefix/$(dirname "$module")" "$python" -c "
import hcut, sys
assert hcut.__file__.startswith('$prefix'), hcut.__file__
assert hcut.__version__ == '$version', hcut.__version__
V, F = hcut.load('$src/assets/double-torus.off')
r = hcut.cut(V, F, 5)
print('python:', r.disk_euler, r.boundary_loops, repr(r.l2))
") > "$tmp/python.txt" || fail "importing the installed module"
cat "$tmp/python.txt"

# The consumer project, configured against the prefix only.
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "consumer configure"; }
cmake --build "$tmp/consumer" -j2 >> "$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "consumer build"; }
out=$("$tmp/consumer/consumer" "$src/assets/double-torus.off" 5) || fail "consumer run"
echo "consumer: $out"
expected=$("$build/hcut" cut "$src/assets/double-torus.off" --source 5 --method crossing --param square --json)
"$python" - "$out" "$expected" "$version" "$(cat "$tmp/python.txt")" <<'PY'
import json, sys
got, cli, version, python = json.loads(sys.argv[1]), json.loads(sys.argv[2]), sys.argv[3], sys.argv[4]
assert got["version"] == version, got
assert (got["disk_euler"], got["boundary_loops"]) == (1, 1), got
assert got["l2"] == cli["stretch"]["l2"], (got["l2"], cli["stretch"]["l2"])
assert python.split()[1:] == ["1", "1", repr(cli["stretch"]["l2"])], python
assert got["max_distance"] > 0
print("consumer and installed module agree with the CLI: l2", got["l2"])
PY
echo "PASS"
