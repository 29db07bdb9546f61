add_library(lam_core
  src/action.cpp
  src/body_view.cpp
  src/campaign.cpp
  src/category.cpp
  src/did_you_mean.cpp
  src/engine.cpp
  src/frames.cpp
  src/fsm.cpp
  src/goal_resolver.cpp
  src/grip.cpp
  src/motion/cartesian_dmp.cpp
  src/motion/dmp.cpp
  src/motion/force_control.cpp
  src/motion/periodic.cpp
  src/object_class.cpp
  src/object_model.cpp
  src/object_shape.cpp
  src/object_repository.cpp
  src/ontology.cpp
  src/pddl.cpp
  src/plan_execution.cpp
  src/plan_search.cpp
  src/planner.cpp
  src/precondition_learning.cpp
  src/planning.cpp
  src/plugin.cpp
  src/plugin_registry.cpp
  src/primitive.cpp
  src/rel.cpp
  src/robot.cpp
  src/role.cpp
  src/role_binding.cpp
  src/role_inference.cpp
  src/rules.cpp
  src/scene.cpp
  src/scene_checks.cpp
  src/sec.cpp
  src/sec_extraction.cpp
  src/task_runner.cpp
  src/run/action_context.cpp
  src/run/action_world.cpp
  src/run/fault_scheduler.cpp
  src/run/recovery_motion.cpp
  src/run/relation_monitor.cpp
  src/run/trace_recorder.cpp
  src/trace.cpp
  src/units.cpp
  src/validation.cpp
  src/value.cpp
)
add_library(lam::core ALIAS lam_core)
target_include_directories(lam_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lam_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE fmt::fmt ${CMAKE_DL_LIBS}
                      $<BUILD_INTERFACE:lam_warnings>)
# Where plugins are looked for after --plugin-path and LAM_PLUGIN_PATH (docs/plugins.md).
set(LAM_BUILD_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins PARENT_SCOPE)
set(LAM_BUILD_PLUGIN_DIR ${PROJECT_BINARY_DIR}/plugins)
set(LAM_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/lam/plugins)
set_source_files_properties(src/plugin_registry.cpp PROPERTIES COMPILE_DEFINITIONS
  "LAM_BUILD_PLUGIN_DIR=\"${LAM_BUILD_PLUGIN_DIR}\";LAM_INSTALL_PLUGIN_DIR=\"${LAM_INSTALL_PLUGIN_DIR}\"")
set_target_properties(lam_core PROPERTIES OUTPUT_NAME lam_core EXPORT_NAME core)
