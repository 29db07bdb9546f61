cmake_minimum_required(VERSION 3.25)
project(lam VERSION 0.1.0 DESCRIPTION "A framework for robot manipulation actions" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(LAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LAM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(LAM_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(LamCompilerSettings)
include(LamPlugin)

# Boost 1.81 (Spirit X3, Boost.DLL) lives beside 1.74 on Debian 12; take 1.81 explicitly.
find_package(Boost 1.81.0 EXACT REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

if(LAM_FUZZ)
  # Instrument everything the fuzzers reach; the fuzzer targets add the libFuzzer driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the .act library lives: the source tree while developing, the share folder once installed.
set(LAM_SHARE_DIR ${CMAKE_INSTALL_FULL_DATADIR}/lam)

add_subdirectory(core)
add_subdirectory(adt)
add_subdirectory(compile)
add_subdirectory(demonstrator)
add_subdirectory(dsl)
add_subdirectory(learning)
add_subdirectory(plugins)
add_subdirectory(sim)
add_subdirectory(tools)

# Installation: lamrun, the libraries and headers with a CMake package (find_package(lam)), and
# the .act library.
include(CMakePackageConfigHelpers)
install(TARGETS lam_core lam_adt lam_compile lam_demonstrator lam_dsl lam_learning EXPORT lamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY core/include/ adt/include/ compile/include/ demonstrator/include/ dsl/include/ learning/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lamTargets NAMESPACE lam:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lam)
configure_package_config_file(cmake/lamConfig.cmake.in ${PROJECT_BINARY_DIR}/lamConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lam)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lamConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lamConfig.cmake ${PROJECT_BINARY_DIR}/lamConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lam)
install(DIRECTORY actions DESTINATION ${CMAKE_INSTALL_DATADIR}/lam FILES_MATCHING PATTERN "*.act" PATTERN "*.json")
install(DIRECTORY robots DESTINATION ${CMAKE_INSTALL_DATADIR}/lam FILES_MATCHING PATTERN "*.act" PATTERN "*.urdf")  # a robot is its .act and its models

if(LAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LAM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(LAM_FUZZ)
  add_subdirectory(fuzz)
endif()
