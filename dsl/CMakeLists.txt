add_library(lam_dsl
  src/diagnostic.cpp
  src/error_handler.cpp
  src/grammar.cpp
  src/load.cpp
  src/lower.cpp
  src/lower_action.cpp
  src/lower_campaign.cpp
  src/lower_scene.cpp
  src/lower_task.cpp
  src/declaration_checks.cpp
  src/parser.cpp
  src/program.cpp
  src/source_file.cpp
)
add_library(lam::dsl ALIAS lam_dsl)
target_include_directories(lam_dsl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_dsl PUBLIC lam::core PRIVATE Boost::headers fmt::fmt $<BUILD_INTERFACE:lam_warnings>)
set_target_properties(lam_dsl PROPERTIES EXPORT_NAME dsl)
# Where the library's .act files are found before installation, and after.
target_compile_definitions(lam_dsl PRIVATE
  LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LAM_SHARE_DIR="${LAM_SHARE_DIR}")
