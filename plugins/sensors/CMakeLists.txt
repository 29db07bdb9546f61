# The standard sensor flags: a static library for in-process use and tests, and the plugin.
add_library(lam_sensors STATIC standard_sensors.cpp)
target_include_directories(lam_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lam_sensors PUBLIC lam::core PRIVATE $<BUILD_INTERFACE:lam_warnings>)

add_library(lam_sensors_plugin MODULE plugin.cpp)
target_link_libraries(lam_sensors_plugin PRIVATE lam_sensors)
set_target_properties(lam_sensors_plugin PROPERTIES OUTPUT_NAME lam_sensors PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${LAM_BUILD_PLUGIN_DIR})
install(TARGETS lam_sensors_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lam/plugins)
