add_executable(bricklayer main.cpp)
target_link_libraries(bricklayer PRIVATE bl_core)
bl_target_defaults(bricklayer)
