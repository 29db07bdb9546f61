# The seven standard primitives of thesis 2.1.2.3.
lam_add_plugin(primitives SOURCES standard_primitives.cpp PLUGIN_SOURCE plugin.cpp)
