# bl_package.cmake — what the installed CMake package (cmake/bl_install.cmake) needs to know while
# the tree is configured: which packages an exported target links. Included before core/.
#
# bl_export_dependency(<find_package arguments>): records one find_dependency() line for
# bricklayerConfig.cmake. Call it next to the find_package() of every package whose imported
# target an exported library (bricklayer::core, ::vulkan, ::d3d12 and their helpers) links,
# PUBLIC or PRIVATE alike: a static library's PRIVATE links reach its consumers' link line too
# ($<LINK_ONLY:...> in the exported targets). An optional dependency is recorded only inside the
# branch that links it, so a build without it installs a config that does not look for it:
#   find_package(TBB CONFIG)
#   if(TBB_FOUND)
#     target_link_libraries(bl_core PRIVATE TBB::tbb)
#     bl_export_dependency(TBB CONFIG)
#   endif()
function(bl_export_dependency)
  list(JOIN ARGN " " args)
  set_property(GLOBAL APPEND PROPERTY BL_EXPORT_DEPENDENCIES "find_dependency(${args})")
endfunction()
