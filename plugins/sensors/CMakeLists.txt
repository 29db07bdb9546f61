# The standard sensor flags of thesis 2.1.2.2: grasped and contact_z.
lam_add_plugin(sensors SOURCES standard_sensors.cpp PLUGIN_SOURCE plugin.cpp)
