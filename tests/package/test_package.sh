#!/usr/bin/env bash
# The install as a user gets it: `cmake --install` into a fresh prefix, then the examples/ projects configure
# against that prefix alone (find_package(dualeye 0.3), pkg-config dualeye), build, and run:
#   - examples/track_sequence tracks a rendered sequence; every frame after the first 5 within 3 mm of the truth;
#   - examples/controller_plugin, loaded by the installed `dualeye dock`, docks the vehicle in pool-docking;
#   - the installed Python package (when the build has one) imports from the prefix and reports the version;
#   - a one-file program built with nothing but `pkg-config --cflags --libs dualeye` reports the version.
# A broken install rule, export, version file, pkg-config file or missing header fails here.
#
#   test_package.sh BUILD_DIR SOURCE_DIR [PYTHON]   (PYTHON: the interpreter the Python package was built for)
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
python=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
version=$("$prefix/bin/dualeye" --version)
echo "installed: $version"

# Only the prefix: the build tree must not be what the examples find.
configure() {  # configure SOURCE BINARY
  cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$2.log" 2>&1 || { cat "$2.log"; exit 1; }
  cmake --build "$2" >>"$2.log" 2>&1 || { cat "$2.log"; exit 1; }
}

# ---- a stereo sequence tracked through the installed library
configure "$source/examples/track_sequence" "$work/track_sequence"
"$prefix/bin/dualeye" render --scenario pool --frames 30 --out "$work/seq" >/dev/null
"$work/track_sequence/track_sequence" "$work/seq" 30 >"$work/poses.csv"
awk -F, -v tolerance=3 '
  FNR == 1 { next }
  FNR == NR { truth[$1] = $3 "," $4 "," $5; next }
  $1 >= 5 {
    split(truth[$1], t, ",")
    error = sqrt(($2 - t[1])^2 + ($3 - t[2])^2 + ($4 - t[3])^2)
    if (error > worst) worst = error
    ++frames
  }
  END {
    printf "track_sequence: %d frames compared, worst position error %.2f mm\n", frames, worst
    if (frames < 25 || worst > tolerance) exit 1
  }' "$work/seq/truth.csv" "$work/poses.csv"

# ---- a controller plug-in built against the installed header, docking the vehicle through the installed binary
configure "$source/examples/controller_plugin" "$work/controller_plugin"
plugin=$(find "$work/controller_plugin" -name 'p_controller.so' | head -1)
printf "control:\n  law: plugin\n  plugin: {path: \"%s\"}\n" "$plugin" >"$work/plugin.yml"
"$prefix/bin/dualeye" dock --scenario pool-docking --seed 1 --config "$work/plugin.yml" --out "$work/dock" \
  >"$work/dock.log" 2>&1 || { cat "$work/dock.log"; exit 1; }
summary="$work/dock/summary.json"
grep -q '"controller": "plugin' "$summary" || { echo "the loop did not run the plug-in:"; cat "$summary"; exit 1; }
grep -q '"docked": true' "$summary" || { echo "the plug-in did not dock:"; cat "$summary"; exit 1; }
echo "controller_plugin: docked, $(grep -o '"time_to_dock_s": [0-9.]*' "$summary")"

# ---- the Python package from the prefix, where the build tree is not on the path
if [ -n "$python" ]; then
  got=$(cd "$work" && PYTHONPATH="$prefix/lib/python3/dist-packages" "$python" -m dualeye --version)
  echo "python: $got"
  [ "$got" = "$version" ] || { echo "expected '$version' from the installed Python package"; exit 1; }
fi

# ---- pkg-config alone
cat >"$work/version.cpp" <<'CPP'
#include <cstdio>
#include <dualeye/files.hpp>
#include <dualeye/version.hpp>
int main() {
  const dualeye::Marker marker = dualeye::default_marker();
  std::printf("dualeye %s, %zu spheres\n", dualeye::version(), marker.spheres.size());
}
CPP
export PKG_CONFIG_PATH="$(dirname "$(find "$prefix" -name dualeye.pc | head -1)")"
c++ -std=c++20 "$work/version.cpp" -o "$work/version" $(pkg-config --cflags --libs dualeye) \
  -Wl,-rpath,"$(pkg-config --variable=libdir dualeye)"
got=$("$work/version")
echo "pkg-config: $got"
[ "$got" = "$version, 3 spheres" ] || { echo "expected '$version, 3 spheres'"; exit 1; }
