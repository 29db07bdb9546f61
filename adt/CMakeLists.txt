# Action data tables (thesis 3.3.1; docs/adt.md): one XML file per executed action, written from
# what the engine recorded and read back strictly, with tinyxml2.
find_package(tinyxml2 REQUIRED)
add_library(lam_adt
  src/adt_from_run.cpp
  src/adt_xml.cpp
)
add_library(lam::adt ALIAS lam_adt)
target_include_directories(lam_adt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_adt PUBLIC lam::core Eigen3::Eigen PRIVATE fmt::fmt tinyxml2::tinyxml2 $<BUILD_INTERFACE:lam_warnings>)
