# The seven standard primitives: a static library for in-process use and tests, and the plugin.
add_library(lam_primitives STATIC standard_primitives.cpp)
target_include_directories(lam_primitives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lam_primitives PUBLIC lam::core PRIVATE fmt::fmt $<BUILD_INTERFACE:lam_warnings>)

add_library(lam_primitives_plugin MODULE plugin.cpp)
target_link_libraries(lam_primitives_plugin PRIVATE lam_primitives)
set_target_properties(lam_primitives_plugin PROPERTIES OUTPUT_NAME lam_primitives PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${LAM_BUILD_PLUGIN_DIR})
install(TARGETS lam_primitives_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lam/plugins)
