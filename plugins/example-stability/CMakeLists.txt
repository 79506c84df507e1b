# An energy-term plugin built OUTSIDE the Zoomorph tree, against the installed SDK — the
# way a third party writes one. The Zoomorph build does not build it (plugins/CMakeLists.txt
# skips example-*); packaging/package-test.sh builds it against the installed .deb.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr   # or wherever Zoomorph is installed
#   cmake --build build
#   zoomorph plugins --path build                  # lists and loads it
#   zoomorph energy --base chair --animal horse --terms stability --plugin-path build
#   cmake --install build --prefix ~/.local        # ~/.local/share/zoomorph/plugins
cmake_minimum_required(VERSION 3.22)
project(ZoomorphExampleStability VERSION 1.0.0 LANGUAGES CXX)

find_package(Zoomorph 0.1 REQUIRED COMPONENTS SDK)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

zoomorph_add_plugin(example_stability
  SOURCES StabilityTerm.cpp Plugin.cpp
  MANIFEST example-stability.zmplugin.json.in)
