# An animal-deformer plugin built OUTSIDE the Zoomorph tree, against the installed SDK (1.3)
# — the way a third party writes one. The Zoomorph build does not install it
# (plugins/CMakeLists.txt skips example-*; the tests compile it into a folder of their own);
# packaging/package-test.sh builds it against the installed package and designs with it.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr   # or wherever Zoomorph is installed
#   cmake --build build
#   zoomorph plugins --path build                  # lists and loads it ("bend")
#   zoomorph design --base mug --animal dolphin-bend.ply --plugin-path build -o mug.ply
#   cmake --install build --prefix ~/.local        # ~/.local/share/zoomorph/plugins
cmake_minimum_required(VERSION 3.22)
project(ZoomorphExampleBend VERSION 1.0.0 LANGUAGES CXX)

find_package(Zoomorph 0.1 REQUIRED COMPONENTS SDK)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

zoomorph_add_plugin(example_bend
  SOURCES BendDeformer.cpp Plugin.cpp
  MANIFEST example-bend.zmplugin.json.in)
