add_subdirectory(kinematic)
add_subdirectory(primitives)
