# bl_install.cmake — `cmake --install build --prefix P` (docs/LIBRARY.md): the bricklayer CLI
# in P/bin, the libraries in P/lib, their headers under P/include/bricklayer/ and the CMake
# package bricklayer (P/lib/cmake/bricklayer: find_package(bricklayer) gives bricklayer::core
# and the backends this build has). Included last by the top-level CMakeLists.txt, so every
# target exists; the dependencies the package looks for are recorded while the tree is
# configured (cmake/bl_package.cmake: bl_export_dependency).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/bricklayer)
# Headers keep the source tree's layout under include/bricklayer/ (core/, shaders/shared/,
# shaders/lib/, backends/<api>/), and both include/ and include/bricklayer/ are on the exported
# targets' include path: a program writes <bricklayer/core/scene.h>, and the headers' own
# "core/grid.h", "../shaders/lib/hierarchy.h" and "device.h" resolve as they do in the tree.
set(BL_INSTALL_HEADERDIR ${CMAKE_INSTALL_INCLUDEDIR}/bricklayer)

# bl_export_library(target name): `target` becomes bricklayer::<name> in the package (and as an
# alias in the tree), its archive libbricklayer_<name>.a. The targets say PUBLIC
# ${PROJECT_SOURCE_DIR} (the tree's include style); for the package every include directory
# they give becomes $<BUILD_INTERFACE:...> and the installed header folders are added, so no
# installed file names a path of this checkout or its build.
set(BL_EXPORTED_TARGETS)
function(bl_export_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME bricklayer_${name})
  add_library(bricklayer::${name} ALIAS ${target})
  foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs ${target} ${prop})
    if(NOT dirs)
      set(dirs)
    endif()
    set(wrapped)
    foreach(dir IN LISTS dirs)
      if(dir MATCHES "^\\$<")
        list(APPEND wrapped "${dir}")
      else()
        list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
      endif()
    endforeach()
    if(prop STREQUAL "INTERFACE_INCLUDE_DIRECTORIES")
      list(APPEND wrapped "$<INSTALL_INTERFACE:${BL_INSTALL_HEADERDIR}>"
                          "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
    endif()
    if(wrapped)
      set_property(TARGET ${target} PROPERTY ${prop} "${wrapped}")
    endif()
  endforeach()
  set(BL_EXPORTED_TARGETS ${BL_EXPORTED_TARGETS} ${target} PARENT_SCOPE)
endfunction()

bl_export_library(bl_core core)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${BL_INSTALL_HEADERDIR}/core
        FILES_MATCHING PATTERN "*.h" PATTERN "vdb" EXCLUDE)  # core/vdb: bl_vdb, the CLI's
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/shared ${PROJECT_SOURCE_DIR}/shaders/lib
        DESTINATION ${BL_INSTALL_HEADERDIR}/shaders FILES_MATCHING PATTERN "*.h")
# The backends, with the libraries they link: their archives are static, so a private link is
# on the program's link line too and must be in the package.
if(TARGET bl_vulkan)
  bl_export_library(bl_shaders shaders)  # the embedded SPIR-V (core/passes/spirv_blobs.h)
  bl_export_library(bl_volk volk)
  # volk.h and the Vulkan headers: from the tree's own paths while building it; for the package,
  # Vulkan::Headers (FindVulkan), whose folder holds volk.h too on Debian (libvulkan-volk-dev,
  # /usr/include) and in the LunarG SDK (Include/). volk.c is compiled into the archive.
  target_link_libraries(bl_volk INTERFACE $<INSTALL_INTERFACE:Vulkan::Headers>)
  bl_export_dependency(Vulkan)
  bl_export_library(bl_vulkan vulkan)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/backends/vulkan/ DESTINATION ${BL_INSTALL_HEADERDIR}/backends/vulkan
          FILES_MATCHING PATTERN "*.h")
endif()
if(TARGET bl_d3d12)
  bl_export_library(bl_hlsl hlsl)  # the embedded HLSL (core/passes/hlsl_sources.h)
  bl_export_library(bl_d3d12_layout d3d12_layout)
  bl_export_library(bl_d3d12 d3d12)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/backends/d3d12/ DESTINATION ${BL_INSTALL_HEADERDIR}/backends/d3d12
          FILES_MATCHING PATTERN "*.h")
endif()

install(TARGETS bricklayer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${BL_EXPORTED_TARGETS} EXPORT bricklayerTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT bricklayerTargets NAMESPACE bricklayer:: DESTINATION ${BL_INSTALL_CMAKEDIR})

# bricklayerConfig.cmake: the recorded find_dependency() lines, then the targets; each backend
# is a component (find_package(bricklayer REQUIRED COMPONENTS vulkan)).
get_property(bl_dependencies GLOBAL PROPERTY BL_EXPORT_DEPENDENCIES)
list(REMOVE_DUPLICATES bl_dependencies)
list(JOIN bl_dependencies "\n" BL_CONFIG_DEPENDENCIES)
set(BL_CONFIG_BACKENDS cpu)
foreach(api vulkan d3d12)
  if(TARGET bl_${api})
    list(APPEND BL_CONFIG_BACKENDS ${api})
  endif()
endforeach()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bricklayerConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/bricklayerConfig.cmake INSTALL_DESTINATION ${BL_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API (docs/LIBRARY.md: what is stable).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/bricklayerConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/bricklayerConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/bricklayerConfigVersion.cmake
        DESTINATION ${BL_INSTALL_CMAKEDIR})

if(BL_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/install ${PROJECT_BINARY_DIR}/tests/install)
endif()
