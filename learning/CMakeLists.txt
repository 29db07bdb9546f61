# Learning actions from demonstrations (thesis 3.1–3.2; docs/learning.md): recordings read,
# segmented, their roles, SEC and primitives found, several combined, the action written.
find_package(nlohmann_json 3 REQUIRED)
add_library(lam_learning
  src/action_writer.cpp
  src/arm_primitives.cpp
  src/combination.cpp
  src/demonstration.cpp
  src/detection_rules.cpp
  src/evaluation.cpp
  src/hand_primitives.cpp
  src/learned_primitive.cpp
  src/library_match.cpp
  src/plots.cpp
  src/recording.cpp
  src/segmentation.cpp
  src/target_measures.cpp
)
add_library(lam::learning ALIAS lam_learning)
target_include_directories(lam_learning PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_learning PUBLIC lam::core Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json $<BUILD_INTERFACE:lam_warnings>)
