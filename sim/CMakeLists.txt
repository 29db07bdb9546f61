# The ODE simulation backend (--backend ode, the default; docs/simulation.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(tinyxml2 REQUIRED)

lam_add_plugin(ode SOURCES robot_model.cpp arm_controller.cpp ode_util.cpp world.cpp divergence.cpp robot_builder.cpp objects.cpp liquids.cpp
               control.cpp contacts.cpp grasp.cpp bonds.cpp threads.cpp cutting.cpp pipettes.cpp drivers.cpp vision.cpp faults.cpp view.cpp ode_backend.cpp
               PLUGIN_SOURCE plugin.cpp)
target_include_directories(lam_ode SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(lam_ode PUBLIC PkgConfig::ODE ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES} tinyxml2::tinyxml2)
