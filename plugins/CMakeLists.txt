# Plug-ins dualeye ships: shared libraries built against include/dualeye/controller_plugin.h alone (plus what they
# link statically), loaded at run time by `dualeye dock` and `dualeye servo` (control.driver.path).
# Each writes its library into the build folder's root, beside the dualeye binary.
set(DUALEYE_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR})
add_subdirectory(mavlink_driver)
add_subdirectory(udp_driver)
