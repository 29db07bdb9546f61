find_package(nlohmann_json 3 REQUIRED)
# The SVG plots of a run, a library of their own so that tests can check them.
add_library(lamrun_plots STATIC plots.cpp)
target_include_directories(lamrun_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lamrun_plots PUBLIC lam::core PRIVATE fmt::fmt lam_warnings)

add_executable(lamrun main.cpp commands.cpp run.cpp)
target_link_libraries(lamrun PRIVATE lamrun_plots lam::dsl lam::core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json lam_warnings)
target_compile_definitions(lamrun PRIVATE LAM_VERSION="${PROJECT_VERSION}")
install(TARGETS lamrun RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
