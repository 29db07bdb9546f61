find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per part of the tree; each file holds the tests of one unit.
function(lam_test_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lam::dsl lam::core GTest::gtest_main GTest::gmock fmt::fmt lam_warnings)
  target_compile_definitions(${name} PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

lam_test_program(core_tests
  core/category_test.cpp
  core/did_you_mean_test.cpp
  core/engine_test.cpp
  core/frames_test.cpp
  core/goal_resolver_test.cpp
  core/fsm_test.cpp
  core/motion/dmp_test.cpp
  core/motion/force_control_test.cpp
  core/motion/periodic_test.cpp
  core/pddl_test.cpp
  core/object_model_test.cpp
  core/object_repository_test.cpp
  core/plan_execution_test.cpp
  core/plan_search_test.cpp
  core/planner_test.cpp
  core/precondition_learning_test.cpp
  core/planning_test.cpp
  core/role_binding_test.cpp
  core/plugin_registry_test.cpp
  core/primitive_test.cpp
  core/role_inference_test.cpp
  core/rules_test.cpp
  core/sec_extraction_test.cpp
  core/sec_test.cpp
  core/validation_test.cpp
)

# Real plugins, good and broken, for the plugin registry's tests.
set(LAM_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
foreach(plugin good missing_symbol wrong_version throwing throwing_registration duplicate)
  add_library(lam_test_${plugin} MODULE plugins/${plugin}_plugin.cpp)
  target_link_libraries(lam_test_${plugin} PRIVATE lam::core)
  set_target_properties(lam_test_${plugin} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${LAM_TEST_PLUGIN_DIR})
  add_dependencies(core_tests lam_test_${plugin})
endforeach()
target_compile_definitions(core_tests PRIVATE LAM_TEST_PLUGIN_DIR="${LAM_TEST_PLUGIN_DIR}")

lam_test_program(dsl_tests
  dsl/campaign_test.cpp
  dsl/golden_test.cpp
  dsl/grammar_test.cpp
  dsl/import_test.cpp
  dsl/robustness_test.cpp
  dsl/scene_checks_test.cpp
  dsl/parameter_kinds_test.cpp
)

lam_test_program(adt_tests
  adt/adt_from_run_test.cpp
  adt/adt_xml_test.cpp
)
target_link_libraries(adt_tests PRIVATE lam::adt)

lam_test_program(compile_tests
  compile/adt_index_test.cpp
  compile/compiled_action_test.cpp
  compile/instruction_test.cpp
  compile/ranking_test.cpp
)
target_link_libraries(compile_tests PRIVATE lam::compile)

lam_test_program(learning_tests
  learning/arm_primitives_test.cpp
  learning/combination_test.cpp
  learning/evaluation_test.cpp
  learning/hand_primitives_test.cpp
  learning/library_match_test.cpp
  learning/plots_test.cpp
  learning/recording_test.cpp
  learning/segmentation_test.cpp
  learning/target_measures_test.cpp
)
target_link_libraries(learning_tests PRIVATE lam::learning)

lam_test_program(library_tests
  actions/library_test.cpp
  actions/objects_test.cpp
)

add_test(NAME lamrun_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_test.sh $<TARGET_FILE:lamrun> ${LAM_TEST_PLUGIN_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_plan COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_plan_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_replace COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_replace_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_learn COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_learn_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_compile COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_compile_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_demonstrate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_demonstrate_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_bag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_bag_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME lamrun_view COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lamrun_view_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(lamrun_view PROPERTIES TIMEOUT 300)

add_test(NAME bench_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/bench_slurm_test.sh $<TARGET_FILE:lamrun>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_slurm PROPERTIES TIMEOUT 300)

add_test(NAME plugin_template_builds_against_the_installed_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/plugin_template_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

lam_test_program(kinematic_tests plugins/kinematic/kinematic_backend_test.cpp)
target_link_libraries(kinematic_tests PRIVATE lam_kinematic)

lam_test_program(integration_tests integration/kinematic_run_test.cpp)
target_link_libraries(integration_tests PRIVATE lam_kinematic lam_primitives lam_sensors)

lam_test_program(sensor_tests plugins/sensors/standard_sensors_test.cpp)
target_link_libraries(sensor_tests PRIVATE lam_sensors)

lam_test_program(primitive_tests plugins/primitives/guards_test.cpp plugins/primitives/preshape_test.cpp
                 plugins/primitives/arm_move_goal_test.cpp plugins/primitives/arm_move_forms_test.cpp
                 plugins/primitives/arm_rotate_axes_test.cpp)
target_link_libraries(primitive_tests PRIVATE lam_primitives)

find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
lam_test_program(robot_tests robots/urdf_test.cpp)
target_include_directories(robot_tests PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(robot_tests PRIVATE ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES})

lam_test_program(sim_tests sim/ode_backend_test.cpp sim/ode_actions_test.cpp sim/ode_mechanisms_test.cpp sim/panda_test.cpp)
target_link_libraries(sim_tests PRIVATE lam_ode lam_primitives lam_sensors)
target_compile_definitions(sim_tests PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(tinyxml2 REQUIRED)
lam_test_program(plot_tests tools/plots_test.cpp)
target_link_libraries(plot_tests PRIVATE lamrun_plots tinyxml2::tinyxml2)

lam_test_program(replay_tests tools/replay_test.cpp)
target_link_libraries(replay_tests PRIVATE lamrun_replay)

# The replay page in headless Chromium (scripts/debian-packages.txt installs it).
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
lam_test_program(replay_browser_tests tools/replay_browser_test.cpp)
target_link_libraries(replay_browser_tests PRIVATE PNG::PNG nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(replay_browser_tests PRIVATE LAM_LAMRUN="$<TARGET_FILE:lamrun>")
add_dependencies(replay_browser_tests lamrun)

lam_test_program(demonstrator_tests demonstrator/human_reach_test.cpp demonstrator/tremor_test.cpp
                 demonstrator/human_operator_test.cpp)
target_link_libraries(demonstrator_tests PRIVATE lam::demonstrator lam_primitives)
