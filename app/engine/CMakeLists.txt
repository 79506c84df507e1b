# The headless core (no Qt, no VTK). One static library per concept folder so that
# heavy dependencies stay where they are used (assimp in io, OpenVDB in volume,
# zlib in raster) and so modules build independently. zm_engine is the umbrella.
#
# Each module globs its own folder (CONFIGURE_DEPENDS re-globs on every build).
function(zm_engine_module name)
  cmake_parse_arguments(M "" "" "DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h)
  add_library(zm_${name} STATIC ${_srcs})
  target_include_directories(zm_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(zm_${name} PUBLIC ${M_DEPENDS} PRIVATE ${M_PRIVATE_DEPENDS})
  target_compile_definitions(zm_${name} PUBLIC ZM_VERSION="${PROJECT_VERSION}")
  zm_project_target(zm_${name})
endfunction()

zm_engine_module(geometry DEPENDS Eigen3::Eigen zm_sdk)   # core/ is header-only, included via geometry
zm_engine_module(io       DEPENDS zm_geometry PRIVATE_DEPENDS assimp::assimp)
zm_engine_module(shape    DEPENDS zm_geometry zm_io PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
zm_engine_module(raster   DEPENDS zm_geometry zm_shape PRIVATE_DEPENDS ZLIB::ZLIB)
zm_engine_module(volume   DEPENDS zm_geometry PRIVATE_DEPENDS OpenVDB::openvdb TBB::tbb)
zm_engine_module(library  DEPENDS zm_shape zm_volume zm_io)
zm_engine_module(deform   DEPENDS zm_shape zm_sdk)
zm_engine_module(vdr      DEPENDS zm_shape PRIVATE_DEPENDS embree TBB::tbb)
zm_engine_module(proxy    DEPENDS zm_vdr PRIVATE_DEPENDS CGAL::CGAL)
zm_engine_module(pluginhost DEPENDS zm_geometry zm_io zm_sdk PRIVATE_DEPENDS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
zm_engine_module(optimize DEPENDS zm_energy)
zm_engine_module(merge    DEPENDS zm_vdr zm_deform PRIVATE_DEPENDS OpenVDB::openvdb TBB::tbb zm::OpenSubdiv)
zm_engine_module(energy   DEPENDS zm_deform zm_vdr zm_proxy zm_raster zm_pluginhost PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
# Design-quality figures of a finished design (issue 14): the merge's inputs vs its result.
zm_engine_module(quality  DEPENDS zm_merge zm_vdr)
# One design end to end (run/DesignRun.h): what `zoomorph design` and the studio's Run design share.
zm_engine_module(run      DEPENDS zm_optimize zm_merge zm_quality nlohmann_json::nlohmann_json)

add_library(zm_engine INTERFACE)
target_link_libraries(zm_engine INTERFACE zm_geometry zm_io zm_shape zm_raster zm_volume zm_library zm_deform zm_vdr zm_proxy zm_pluginhost zm_energy zm_optimize zm_merge zm_quality zm_run)

# Shape library and suggestion (issue 3): shape graphs + walk kernel, the indexed library
# (SQLite), automatic annotation (CGAL SDF segmentation, MCF skeleton, bone heat).
find_package(SQLite3 REQUIRED)  # target SQLite::SQLite3 (libsqlite3-dev)
zm_engine_module(graph    DEPENDS zm_shape zm_deform PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
zm_engine_module(annotate DEPENDS zm_shape zm_graph zm_deform zm_proxy zm_library PRIVATE_DEPENDS CGAL::CGAL)
target_compile_definitions(zm_annotate PRIVATE CGAL_EIGEN3_ENABLED)  # MCF skeleton uses Eigen
zm_engine_module(catalog  DEPENDS zm_graph zm_annotate zm_shape zm_raster PRIVATE_DEPENDS SQLite::SQLite3 nlohmann_json::nlohmann_json)
target_link_libraries(zm_engine INTERFACE zm_graph zm_annotate zm_catalog)

# Batch design (issue 17, docs/batch.md): pairs from the ranking or a list, each through a
# `zoomorph design` child process; manifest, resume, gallery, contact sheet.
zm_engine_module(batch    DEPENDS zm_run zm_catalog zm_raster zm_io PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
target_link_libraries(zm_engine INTERFACE zm_batch)
# The same batch across the ranks of an MPI job, when MPI is there (OpenMPI from Debian:
# libopenmpi-dev, openmpi-bin). MPI is included by batchmpi/MpiBatch.cpp only.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  zm_engine_module(batchmpi DEPENDS zm_batch PRIVATE_DEPENDS MPI::MPI_C nlohmann_json::nlohmann_json)
  target_compile_definitions(zm_batchmpi PUBLIC ZM_HAVE_MPI=1)
  target_link_libraries(zm_engine INTERFACE zm_batchmpi)
  set(ZM_HAVE_MPI ON CACHE INTERNAL "zoomorph batch --mpi is built")
else()
  message(STATUS "Zoomorph: MPI not found, `zoomorph batch --mpi` is not built (apt-get install libopenmpi-dev openmpi-bin)")
  set(ZM_HAVE_MPI OFF CACHE INTERNAL "zoomorph batch --mpi is built")
endif()
