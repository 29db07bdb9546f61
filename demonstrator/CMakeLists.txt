# A simulated human operator (docs/learning.md, "lamrun demonstrate"; thesis 3.1): performs an
# action's primitives the way a person would, for recordings to learn from.
add_library(lam_demonstrator
  src/human_operator.cpp
  src/human_reach.cpp
  src/operator_model.cpp
  src/tremor.cpp
)
add_library(lam::demonstrator ALIAS lam_demonstrator)
target_include_directories(lam_demonstrator PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_demonstrator PUBLIC lam::core Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:lam_warnings>)
