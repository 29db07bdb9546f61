# The kinematic backend (--backend kinematic): mock hardware for fast tests and dry runs.
add_library(lam_kinematic STATIC kinematic_backend.cpp)
target_include_directories(lam_kinematic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lam_kinematic PUBLIC lam::core PRIVATE fmt::fmt $<BUILD_INTERFACE:lam_warnings>)

add_library(lam_kinematic_plugin MODULE plugin.cpp)
target_link_libraries(lam_kinematic_plugin PRIVATE lam_kinematic)
set_target_properties(lam_kinematic_plugin PROPERTIES OUTPUT_NAME lam_kinematic PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${LAM_BUILD_PLUGIN_DIR})
install(TARGETS lam_kinematic_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lam/plugins)
