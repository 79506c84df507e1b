#!/usr/bin/env bash
# Package test (issue 9): from a configured and built tree, builds the .deb and the
# portable .tar.gz with CPack, unpacks the .deb into a scratch root (dpkg -x: no root, the
# machine is not touched) and checks, against the *installed* files only:
#   1. the package's Depends cover every library the installed ELF files need (NEEDED),
#      and nothing is "not found";
#   2. the installed `zoomorph plugins` finds the built-in plugins in the relocated tree
#      (<exe>/../lib/zoomorph/plugins — no LD_LIBRARY_PATH, no ZOOMORPH_PLUGIN_PATH);
#   3. the installed `zoomorph design --base chair --animal horse --generations 3` works;
#   4. plugins/example-stability configures and builds OUT OF TREE against the installed
#      SDK (find_package(Zoomorph COMPONENTS SDK) with CMAKE_PREFIX_PATH=<scratch>/usr),
#      and the installed `zoomorph plugins --path <its build dir>` loads it; the installed
#      `zoomorph energy` evaluates its term;
#   4b. plugins/example-bend (an animal deformer, SDK 1.3) builds the same way; the installed
#      `zoomorph design` designs with the example animal whose .shape.json asks for "bend",
#      to a closed mesh, and without the plugin refuses that animal (exit 1, the type named);
#   5. the tarball runs from wherever it is unpacked.
# Usage: bash packaging/package-test.sh [BUILD_DIR]   (default $ZM_BUILD_DIR or ./build)
# Environment: ZM_PACKAGE_TEST_DIR (scratch folder, default a new temporary one, removed
# on success), ZM_JOBS. Exit status 0 when every check passes.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$(cd "${1:-${ZM_BUILD_DIR:-$ROOT/build}}" && pwd)"
JOBS="${ZM_JOBS:-$(nproc)}"
if [ -n "${ZM_PACKAGE_TEST_DIR:-}" ]; then
  WORK="$ZM_PACKAGE_TEST_DIR"; rm -rf "$WORK"; mkdir -p "$WORK"; KEEP=1
else
  WORK="$(mktemp -d "${TMPDIR:-/tmp}/zoomorph-package-test.XXXXXX")"; KEEP=0
fi
STAGE="$WORK/root"            # the .deb unpacked
PKGS="$WORK/packages"
t0=$(date +%s)
say() { echo "package-test: $*"; }
fail() { echo "package-test: FAILED: $*" >&2; echo "package-test: scratch folder kept: $WORK" >&2; exit 1; }

[ -f "$BUILD/CPackConfig.cmake" ] || fail "$BUILD is not a configured Zoomorph build (no CPackConfig.cmake)"
for tool in cpack dpkg-deb readelf; do
  command -v "$tool" >/dev/null || fail "'$tool' is missing (packages: cmake, dpkg, binutils)"
done

# An isolated environment: no per-user plugins, no plugin path, nothing preloaded.
export HOME="$WORK/home" XDG_DATA_HOME="$WORK/home/.local/share"
mkdir -p "$HOME"
unset ZOOMORPH_PLUGIN_PATH LD_LIBRARY_PATH

# ---- build the packages (cpack runs the install rules of the built tree)
say "building the .deb and the .tar.gz from $BUILD"
mkdir -p "$PKGS"
(cd "$PKGS" && cpack --config "$BUILD/CPackConfig.cmake" -G "DEB;TGZ" -B "$PKGS" >"$WORK/cpack.log" 2>&1) ||
  { tail -30 "$WORK/cpack.log" >&2; fail "cpack"; }
DEB="$(ls "$PKGS"/zoomorph_*.deb 2>/dev/null | head -1)"
TGZ="$(ls "$PKGS"/zoomorph-*.tar.gz 2>/dev/null | head -1)"
[ -f "$DEB" ] || fail "no .deb in $PKGS"
[ -f "$TGZ" ] || fail "no .tar.gz in $PKGS"
say "$(basename "$DEB"): $(du -h "$DEB" | cut -f1); $(basename "$TGZ"): $(du -h "$TGZ" | cut -f1)"

DEPENDS="$(dpkg-deb -f "$DEB" Depends)"
[ -n "$DEPENDS" ] || fail "the .deb has no Depends (is dpkg-shlibdeps from dpkg-dev installed?)"
say "Depends: $DEPENDS"
# The package names in Depends, one a line (alternatives included, versions dropped).
DEPEND_NAMES="$(tr ',|' '\n\n' <<<"$DEPENDS" | sed 's/(.*//; s/:any//; s/[[:space:]]//g' | sed '/^$/d')"

# ---- unpack into the scratch root
dpkg-deb -x "$DEB" "$STAGE"
PREFIX="$STAGE/usr"
ZOOMORPH="$PREFIX/bin/zoomorph"
[ -x "$ZOOMORPH" ] || fail "the .deb does not install usr/bin/zoomorph"
for f in include/zoomorph/sdk/Plugin.h lib/cmake/Zoomorph/ZoomorphConfig.cmake \
         lib/cmake/Zoomorph/ZoomorphConfigVersion.cmake lib/cmake/Zoomorph/ZoomorphTargets.cmake \
         lib/cmake/Zoomorph/ZoomorphPluginHelpers.cmake share/doc/zoomorph/README.md; do
  [ -f "$PREFIX/$f" ] || fail "the .deb does not install usr/$f"
done
if [ -x "$PREFIX/bin/zoomorph-studio" ]; then
  for f in share/applications/org.zoomorph.Studio.desktop share/metainfo/org.zoomorph.Studio.metainfo.xml \
           share/icons/hicolor/scalable/apps/org.zoomorph.Studio.svg; do
    [ -f "$PREFIX/$f" ] || fail "the .deb installs zoomorph-studio but not usr/$f"
  done
fi
n_plugins=$(ls "$PREFIX"/lib/zoomorph/plugins/*.zmplugin.json 2>/dev/null | wc -l)
[ "$n_plugins" -gt 0 ] || fail "no plugins in usr/lib/zoomorph/plugins"
say "unpacked into $STAGE: $(find "$STAGE" -type f | wc -l) files, $n_plugins plugins"

# ---- 1. runtime dependencies: every NEEDED library of every installed ELF file resolves,
# and the Debian package that provides it is in Depends.
mapfile -t elves < <(find "$PREFIX/bin" "$PREFIX/lib/zoomorph/plugins" -type f \( -perm -u+x -o -name '*.so' \))
declare -A owner_of=()
missing_deps=()
for elf in "${elves[@]}"; do
  ldd_out="$(ldd "$elf")"
  if grep -q "not found" <<<"$ldd_out"; then
    fail "$(basename "$elf"): $(grep 'not found' <<<"$ldd_out" | tr -s ' \t' ' ' | head -3)"
  fi
  for lib in $(readelf -d "$elf" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    path="$(awk -v l="$lib" '$1 == l && $2 == "=>" { print $3 }' <<<"$ldd_out")"
    [ -n "$path" ] || continue
    if [ -z "${owner_of[$path]+x}" ]; then
      pkg=""
      for candidate in "$path" "${path#/usr}" "/usr$path" "$(readlink -f "$path")"; do
        pkg="$(dpkg -S "$candidate" 2>/dev/null | head -1 | cut -d: -f1)" && [ -n "$pkg" ] && break
      done
      owner_of[$path]="$pkg"
    fi
    pkg="${owner_of[$path]}"
    [ -n "$pkg" ] || fail "$(basename "$elf") needs $path, which no Debian package owns"
    if ! grep -Fxq "$pkg" <<<"$DEPEND_NAMES"; then
      missing_deps+=("$pkg ($lib, for $(basename "$elf"))")
    fi
  done
done
[ ${#missing_deps[@]} -eq 0 ] || fail "Depends lacks: ${missing_deps[*]}"
say "runtime dependencies: ${#elves[@]} ELF files, ${#owner_of[@]} libraries, all provided by Depends"

# ---- 2. the installed CLI finds its plugins in the relocated tree
# (--json: "manifest" is followed by "status" in each entry)
loaded_from() {  # FOLDER < plugins --json: number of plugins loaded from FOLDER
  grep -A1 "\"manifest\": \"$1/" | grep -c '"status": "loaded"' || true
}
"$ZOOMORPH" plugins --json >"$WORK/plugins.json" 2>"$WORK/plugins.err" ||
  { cat "$WORK/plugins.err" >&2; fail "installed 'zoomorph plugins'"; }
n_loaded=$(loaded_from "$PREFIX/lib/zoomorph/plugins" <"$WORK/plugins.json")
[ "$n_loaded" -eq "$n_plugins" ] ||
  { "$ZOOMORPH" plugins >&2 || true; fail "$n_loaded of $n_plugins plugins loaded from $PREFIX/lib/zoomorph/plugins"; }
say "installed zoomorph plugins: all $n_loaded loaded from usr/lib/zoomorph/plugins"

# ---- 3. the main job with the installed CLI (3 generations: quick)
say "installed zoomorph design --base chair --animal horse --generations 3"
"$ZOOMORPH" design --base chair --animal horse -o "$WORK/x.ply" --generations 3 \
    >"$WORK/design.log" 2>&1 || { tail -20 "$WORK/design.log" >&2; fail "installed 'zoomorph design'"; }
[ -s "$WORK/x.ply" ] || fail "installed 'zoomorph design' wrote no mesh"
say "design: wrote $(du -h "$WORK/x.ply" | cut -f1) mesh"

# ---- 4. the example plugin, out of tree, against the installed SDK only
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
# build_example NAME LIBRARY: configures and builds plugins/NAME in $WORK/NAME against the
# installed package only, checks that find_package found the installed copy, that the build
# made libLIBRARY.so + LIBRARY.zmplugin.json, and that the installed zoomorph loads it.
build_example() {
  local name="$1" lib="$2" dir="$WORK/$1"
  say "building plugins/$name out of tree against $PREFIX"
  cmake -S "$ROOT/plugins/$name" -B "$dir" "${gen[@]}" \
        -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
        -DCMAKE_BUILD_TYPE=Release >"$WORK/$name-configure.log" 2>&1 ||
    { cat "$WORK/$name-configure.log" >&2; fail "configuring $name against the installed SDK"; }
  local found_dir
  found_dir="$(sed -n 's/^Zoomorph_DIR:[A-Z]*=//p' "$dir/CMakeCache.txt")"
  [ "$found_dir" = "$PREFIX/lib/cmake/Zoomorph" ] ||
    fail "find_package(Zoomorph) found '$found_dir', not the installed $PREFIX/lib/cmake/Zoomorph"
  cmake --build "$dir" -j "$JOBS" >"$WORK/$name-build.log" 2>&1 ||
    { cat "$WORK/$name-build.log" >&2; fail "building $name"; }
  [ -f "$dir/lib$lib.so" ] && [ -f "$dir/$lib.zmplugin.json" ] ||
    fail "the $name build made no lib$lib.so + $lib.zmplugin.json"
  "$ZOOMORPH" plugins --json --path "$dir" >"$WORK/plugins-$name.json" 2>"$WORK/plugins.err" ||
    { cat "$WORK/plugins.err" >&2; fail "installed 'zoomorph plugins --path' ($name)"; }
  [ "$(loaded_from "$dir" <"$WORK/plugins-$name.json")" -eq 1 ] ||
    { "$ZOOMORPH" plugins --path "$dir" >&2 || true; fail "the installed zoomorph does not load $name"; }
}
EX_BUILD="$WORK/example-stability"
build_example example-stability example_stability
"$ZOOMORPH" energy --base chair --animal horse --terms stability --plugin-path "$EX_BUILD" \
    >"$WORK/energy.txt" 2>&1 || { cat "$WORK/energy.txt" >&2; fail "installed 'zoomorph energy --terms stability'"; }
grep -qi "stability" "$WORK/energy.txt" || { cat "$WORK/energy.txt" >&2; fail "no stability term in 'zoomorph energy'"; }
say "example-stability: built against the installed SDK, loaded; $(grep -i stability "$WORK/energy.txt" | head -1 | tr -s ' ')"
# The third-party term takes part in the optimisation itself, not only in `energy`.
"$ZOOMORPH" search --base stool --animal dog --terms +stability --plugin-path "$EX_BUILD" --search-nodes 20 \
    -o "$WORK/phi-stability.json" --report "$WORK/search-stability.json" >"$WORK/search.txt" 2>&1 ||
  { cat "$WORK/search.txt" >&2; fail "installed 'zoomorph search --terms +stability'"; }
grep -q '"stability"' "$WORK/search-stability.json" ||
  fail "the search report has no stability energy per node (--terms +stability)"
say "example-stability: takes part in 'zoomorph search --terms +stability'"

# ---- 4b. the example deformer, out of tree, chosen by the example animal's .shape.json
BEND_BUILD="$WORK/example-bend"
# The example animal as the package installs it (beside the example's sources).
BEND_ANIMAL="$PREFIX/share/doc/zoomorph/examples/example-bend/shapes/dolphin-bend.ply"
[ -f "$BEND_ANIMAL" ] && [ -f "${BEND_ANIMAL%.ply}.shape.json" ] || fail "the .deb does not install the example animal $BEND_ANIMAL"
build_example example-bend example_bend
# Without the plugin: refused as an input error that names the type.
set +e
"$ZOOMORPH" design --base mug --animal "$BEND_ANIMAL" -o "$WORK/no-bend.ply" >"$WORK/no-bend.txt" 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] && grep -q '"bend"' "$WORK/no-bend.txt" ||
  { cat "$WORK/no-bend.txt" >&2; fail "an animal asking for an unloaded deformer: exit $rc, expected 1 naming \"bend\""; }
"$ZOOMORPH" design --base mug --animal "$BEND_ANIMAL" --plugin-path "$BEND_BUILD" --generations 3 \
    -o "$WORK/bend.ply" --report "$WORK/bend.json" >"$WORK/bend-design.log" 2>&1 ||
  { tail -20 "$WORK/bend-design.log" >&2; fail "installed 'zoomorph design' with the example deformer"; }
grep -q '"deformer": "bend"' "$WORK/bend.json" || fail "the design report's configuration is not the bend deformer's"
grep -q '"closed": true' "$WORK/bend.json" || fail "the design with the example deformer is not a closed mesh"
say "example-bend: built against the installed SDK, loaded, chosen by the animal's .shape.json; design closed"

# ---- 5. the portable tarball, unpacked somewhere else
mkdir -p "$WORK/portable"
tar -xzf "$TGZ" -C "$WORK/portable"
PORTABLE="$(ls -d "$WORK"/portable/zoomorph-*/ | head -1)"
"$PORTABLE/bin/zoomorph" plugins --json >"$WORK/plugins-portable.json" 2>"$WORK/plugins.err" ||
  { cat "$WORK/plugins.err" >&2; fail "tarball 'zoomorph plugins'"; }
[ "$(loaded_from "${PORTABLE%/}/lib/zoomorph/plugins" <"$WORK/plugins-portable.json")" -eq "$n_plugins" ] ||
  fail "the tarball's zoomorph does not load its $n_plugins plugins"
say "tarball: runs from $PORTABLE and finds its plugins"

say "all checks passed in $(( $(date +%s) - t0 )) s"
if [ "$KEEP" = 0 ]; then rm -rf "$WORK"; fi
