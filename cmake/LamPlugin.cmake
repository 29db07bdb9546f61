# lam_add_plugin(NAME SOURCES… PLUGIN_SOURCE file.cpp)
#   Builds lam_NAME, a static library of SOURCES (for in-process use and tests), and
#   liblam_NAME.so, the plugin made of PLUGIN_SOURCE and that library, into the build tree's plugin
#   folder, installed to lib/lam/plugins.
function(lam_add_plugin name)
  cmake_parse_arguments(ARG "" "PLUGIN_SOURCE" "SOURCES" ${ARGN})
  add_library(lam_${name} STATIC ${ARG_SOURCES})
  target_include_directories(lam_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lam_${name} PUBLIC lam::core PRIVATE fmt::fmt $<BUILD_INTERFACE:lam_warnings>)

  add_library(lam_${name}_plugin MODULE ${ARG_PLUGIN_SOURCE})
  target_link_libraries(lam_${name}_plugin PRIVATE lam_${name})
  set_target_properties(lam_${name}_plugin PROPERTIES OUTPUT_NAME lam_${name} PREFIX "lib"
                        LIBRARY_OUTPUT_DIRECTORY ${LAM_BUILD_PLUGIN_DIR})
  install(TARGETS lam_${name}_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lam/plugins)
endfunction()
