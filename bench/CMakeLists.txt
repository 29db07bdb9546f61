# Google Benchmark programs (not run as tests); see docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(dsl_bench dsl_bench.cpp)
target_link_libraries(dsl_bench PRIVATE lam::dsl lam::core benchmark::benchmark lam_warnings)
target_compile_definitions(dsl_bench PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE lam::core benchmark::benchmark lam_warnings)

# MuJoCo (Debian's libmujoco-dev) only to step the same scenes beside ODE (docs/performance.md).
# Found by its header and library: Debian's CMake package names an include folder of qhull's
# that the package does not install.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_executable(sim_bench sim_bench.cpp mjcf_scene.cpp)
target_include_directories(sim_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(sim_bench PRIVATE lam_ode lam::dsl lam::core benchmark::benchmark ${MUJOCO_LIBRARY} lam_warnings)
target_compile_definitions(sim_bench PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(compile_bench compile_bench.cpp)
target_link_libraries(compile_bench PRIVATE lam::compile lam::adt lam::dsl lam::core benchmark::benchmark fmt::fmt lam_warnings)
target_compile_definitions(compile_bench PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE lam::dsl lam::core benchmark::benchmark lam_warnings)
target_compile_definitions(planner_bench PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
