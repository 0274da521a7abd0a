# core: backend-neutral scene model, CPU reference of every pass, atlas + file formats, diff,
# CPU renderer. No Vulkan or D3D12 headers here. Every .cpp below core/ is part of bl_core,
# except core/vdb/: the OpenVDB export, in bl_vdb (vdb_export.cpp where OpenVDB is found,
# vdb_export_none.cpp, which says it is missing, elsewhere).
file(GLOB_RECURSE BL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER BL_CORE_SOURCES EXCLUDE REGEX "/core/vdb/")
add_library(bl_core STATIC ${BL_CORE_SOURCES})
target_include_directories(bl_core PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(bl_core PUBLIC nlohmann_json::nlohmann_json glm::glm Threads::Threads)
bl_target_defaults(bl_core)
# oneTBB runs parallelFor (core/parallel.cpp); without it (BL_WITH_TBB=OFF: the MinGW cross
# build, Debian has no MinGW TBB) std::threads do.
if(CMAKE_CROSSCOMPILING)
  set(bl_tbb_default OFF)
else()
  set(bl_tbb_default ON)
endif()
option(BL_WITH_TBB "oneTBB for the CPU reference's parallel loops (libtbb-dev; vcpkg tbb)" ${bl_tbb_default})
if(BL_WITH_TBB)
  find_package(TBB CONFIG REQUIRED)
  target_link_libraries(bl_core PRIVATE TBB::tbb)
  bl_export_dependency(TBB CONFIG)  # a static bl_core needs it at the consumer's link
  target_compile_definitions(bl_core PRIVATE BL_HAVE_TBB=1)
endif()

# Debian's libopenvdb-dev ships FindOpenVDB.cmake in its own folder.
# BL_WITH_OPENVDB=OFF builds without it (e.g. a binary for a machine without libopenvdb).
option(BL_WITH_OPENVDB "link OpenVDB where found (bricklayer vdb)" ON)
if(BL_WITH_OPENVDB AND NOT CMAKE_CROSSCOMPILING)
  list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
  find_package(OpenVDB QUIET)
endif()
option(BL_REQUIRE_OPENVDB "fail the configure if OpenVDB is missing (ci/build.sh sets it)" OFF)
if(BL_REQUIRE_OPENVDB AND NOT OpenVDB_FOUND)
  message(FATAL_ERROR "OpenVDB not found (Debian: apt-get install libopenvdb-dev; ci/install.sh does)")
endif()
set(BL_HAVE_OPENVDB ${OpenVDB_FOUND} CACHE INTERNAL "bl_vdb writes .vdb files")
if(OpenVDB_FOUND)
  add_library(bl_vdb STATIC vdb/vdb_export.cpp)
  target_link_libraries(bl_vdb PUBLIC bl_core PRIVATE OpenVDB::openvdb)
  message(STATUS "OpenVDB ${OpenVDB_VERSION}: bricklayer vdb writes .vdb files")
else()
  add_library(bl_vdb STATIC vdb/vdb_export_none.cpp)
  target_link_libraries(bl_vdb PUBLIC bl_core)
  message(STATUS "OpenVDB not found: bricklayer vdb says so (install libopenvdb-dev)")
endif()
bl_target_defaults(bl_vdb)
