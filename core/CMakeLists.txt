add_library(lam_core
  src/action.cpp
  src/category.cpp
  src/did_you_mean.cpp
  src/engine.cpp
  src/fsm.cpp
  src/motion/cartesian_dmp.cpp
  src/motion/dmp.cpp
  src/motion/force_control.cpp
  src/motion/periodic.cpp
  src/object_class.cpp
  src/ontology.cpp
  src/planning.cpp
  src/primitive.cpp
  src/rel.cpp
  src/robot.cpp
  src/role.cpp
  src/role_inference.cpp
  src/rules.cpp
  src/scene.cpp
  src/sec.cpp
  src/sec_extraction.cpp
  src/units.cpp
  src/validation.cpp
  src/value.cpp
)
add_library(lam::core ALIAS lam_core)
target_include_directories(lam_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_core PUBLIC Eigen3::Eigen PRIVATE fmt::fmt lam_warnings)
set_target_properties(lam_core PROPERTIES OUTPUT_NAME lam_core)
