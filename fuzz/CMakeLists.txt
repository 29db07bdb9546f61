# libFuzzer targets (clang only): cmake -DLAM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; see docs/dsl.md.
add_executable(act_fuzzer act_fuzzer.cpp)
target_link_libraries(act_fuzzer PRIVATE lam::dsl lam::core)
target_link_options(act_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(recording_fuzzer recording_fuzzer.cpp)
target_link_libraries(recording_fuzzer PRIVATE lam::learning lam::core)
target_link_options(recording_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(adt_fuzzer adt_fuzzer.cpp)
target_link_libraries(adt_fuzzer PRIVATE lam::adt lam::core)
target_link_options(adt_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(instruction_fuzzer instruction_fuzzer.cpp)
target_link_libraries(instruction_fuzzer PRIVATE lam::compile lam::dsl lam::core)
target_compile_definitions(instruction_fuzzer PRIVATE LAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(instruction_fuzzer PRIVATE -fsanitize=fuzzer)
