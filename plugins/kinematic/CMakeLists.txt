# The kinematic backend (--backend kinematic): mock hardware for fast tests and dry runs.
lam_add_plugin(kinematic SOURCES kinematic_backend.cpp kinematic_drivers.cpp PLUGIN_SOURCE plugin.cpp)
