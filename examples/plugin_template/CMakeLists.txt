# An out-of-tree primitive plugin, built against an installed lam:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/lam/is/installed && cmake --build build
#   lamrun plugins --plugin-path build
cmake_minimum_required(VERSION 3.25)
project(lam_nod_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)

find_package(lam 0.1 REQUIRED)

# The library must be called liblam_<something>.so; lamrun loads every .so in its plugin folders.
add_library(lam_nod MODULE nod_primitive.cpp)
target_link_libraries(lam_nod PRIVATE lam::core)
install(TARGETS lam_nod LIBRARY DESTINATION ${LAM_PLUGIN_INSTALL_DIR})
