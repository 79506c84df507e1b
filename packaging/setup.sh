#!/usr/bin/env bash
# Installs the Debian packages Zoomorph needs to build and test, when they are missing.
# Idempotent: does nothing (and needs no root, no network) when everything is present.
# Debian 12 "bookworm"; see shared/notes/platform.md for why each package is here.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config
  # fuzzing (packaging/fuzz.sh): clang, and libFuzzer + the sanitizer runtimes, which
  # Debian 12 ships in libclang-rt-14-dev (only a Recommends of clang, so listed here)
  clang libclang-rt-14-dev
  # Qt 6 (GUI, tests, translations)
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-charts-dev qt6-svg-dev
  libqt6opengl6-dev libqt6sql6-sqlite libgl-dev
  # geometry and rendering
  libvtk9-dev libcgal-dev libopenvdb-dev libboost-iostreams-dev libeigen3-dev libosd-dev
  libtbb-dev libembree-dev libassimp-dev libsuitesparse-dev nlohmann-json3-dev
  zlib1g-dev libsqlite3-dev
  # GUI tests without a display
  xvfb xauth libgl1-mesa-dri mesa-utils
  # batch design across machines: `mpirun ... zoomorph batch --mpi` (OpenMPI; optional in
  # CMake, but the project builds and tests it: tests/batch/test_batch_mpi)
  openmpi-bin libopenmpi-dev
  # the batch gallery (OUT/index.html) tested in a real headless browser (tests/batch/test_batch_gallery)
  chromium chromium-driver
  # packages (packaging/package-test.sh): dpkg-shlibdeps for the .deb's Depends, and
  # `file`, which CPack's DEB generator uses to find the ELF files
  dpkg-dev file
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} required packages are installed"
  exit 0
fi

echo "setup: missing packages: ${missing[*]}"
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: this is not a Debian/Ubuntu system (no apt-get); install the equivalents of the packages above by hand" >&2
  exit 1
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO="sudo -n"
  else
    echo "setup: installing packages needs root. Run as root, or:" >&2
    echo "  sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update -qq; then
  echo "setup: 'apt-get update' failed: is the Debian archive reachable (network, proxy)?" >&2
  exit 1
fi
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "setup: 'apt-get install' failed for: ${missing[*]}" >&2
  echo "setup: check the network and the package names for this release (Debian 12 expected)" >&2
  exit 1
fi
echo "setup: installed ${#missing[@]} packages"
