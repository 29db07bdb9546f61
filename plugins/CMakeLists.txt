add_subdirectory(kinematic)
add_subdirectory(primitives)
add_subdirectory(sensors)
