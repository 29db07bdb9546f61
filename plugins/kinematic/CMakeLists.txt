# The kinematic backend (--backend kinematic): mock hardware for fast tests and dry runs.
add_library(lam_kinematic STATIC kinematic_backend.cpp)
target_include_directories(lam_kinematic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lam_kinematic PUBLIC lam::core PRIVATE fmt::fmt $<BUILD_INTERFACE:lam_warnings>)
