find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
# The SVG plots of a run, a library of their own so that tests can check them.
# The plots, and their PNGs rendered with librsvg (Debian's librsvg2-dev: the SVG renderer GNOME
# uses, so the PNG shows what a browser shows).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
add_library(lamrun_plots STATIC plots.cpp)
target_include_directories(lamrun_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lamrun_plots PUBLIC lam::core PRIVATE fmt::fmt PkgConfig::RSVG lam_warnings)

# The replay page (docs/output.md): its HTML, CSS and JavaScript and three.js from Debian's
# libjs-three, built into lamrun so that every page it writes stands alone.
find_file(LAM_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED
          DOC "three.js, from Debian's libjs-three")
get_filename_component(LAM_THREE_DIR ${LAM_THREE_JS} DIRECTORY)
set(LAM_ORBIT_JS ${LAM_THREE_DIR}/examples/js/controls/OrbitControls.js)
set(replay_names page_html page_css page_js three_js orbit_controls_js)
set(replay_files ${CMAKE_CURRENT_SOURCE_DIR}/replay/page.html ${CMAKE_CURRENT_SOURCE_DIR}/replay/page.css
                 ${CMAKE_CURRENT_SOURCE_DIR}/replay/page.js ${LAM_THREE_JS} ${LAM_ORBIT_JS})
# Lists travel to the script with '|' between items (a ';' would split the command).
string(REPLACE ";" "|" replay_names_arg "${replay_names}")
string(REPLACE ";" "|" replay_files_arg "${replay_files}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp "-DNAMES=${replay_names_arg}"
          "-DFILES=${replay_files_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${replay_files} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the replay page and three.js" VERBATIM)
# The generated source holds string literals far longer than ISO C++ asks compilers to take;
# GCC and Clang take them. It gets no warning flags.
add_library(lamrun_replay_assets STATIC ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
target_include_directories(lamrun_replay_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(lamrun_replay STATIC replay.cpp)
target_include_directories(lamrun_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lamrun_replay PUBLIC lam::core nlohmann_json::nlohmann_json
                      PRIVATE lamrun_replay_assets ZLIB::ZLIB fmt::fmt lam_warnings)

# lamrun view's HTTP server: cpp-httplib, from Debian (libcpp-httplib-dev).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
add_executable(lamrun main.cpp adt.cpp affordances.cpp commands.cpp compile.cpp plan.cpp plan_run.cpp put_back.cpp replace.cpp run.cpp run_outputs.cpp view.cpp bench.cpp learn.cpp demonstrate.cpp bag_recording.cpp)
target_link_libraries(lamrun PRIVATE lamrun_plots lamrun_replay lam::adt lam::compile lam::demonstrator lam::learning lam::dsl lam::core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                      PkgConfig::HTTPLIB Threads::Threads lam_warnings)
target_compile_definitions(lamrun PRIVATE LAM_VERSION="${PROJECT_VERSION}" LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LAM_SHARE_DIR="${LAM_SHARE_DIR}")
install(TARGETS lamrun RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/ros/lam_bag_to_recording.py DESTINATION ${CMAKE_INSTALL_DATADIR}/lam)
