# Compiling new instructions from the ontology and a database of action data tables (thesis
# 3.3.2; docs/compilation.md): the instruction grammar, the candidates and their ranking, the
# compiled action written as .act.
add_library(lam_compile
  src/adt_database.cpp
  src/adt_index.cpp
  src/compiled_action.cpp
  src/instruction.cpp
  src/ranking.cpp
  src/scene_analysis.cpp
)
add_library(lam::compile ALIAS lam_compile)
target_include_directories(lam_compile PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_compile PUBLIC lam::adt lam::core PRIVATE fmt::fmt $<BUILD_INTERFACE:lam_warnings>)
