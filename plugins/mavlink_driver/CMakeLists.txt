# MAVLink MANUAL_CONTROL driver for ArduSub: a C-ABI plug-in (dualeye/controller_plugin.h) with the MAVLink encoder
# and the UDP socket linked in statically, so the one .so is all a vehicle needs beside dualeye.
add_library(dualeye_mavlink_driver MODULE mavlink_driver.cpp)
target_link_libraries(dualeye_mavlink_driver PRIVATE dualeye_mavlink dualeye_net)
# Only the ABI's extern "C" functions are exported: the static libraries' symbols stay inside (--exclude-libs), so
# the plug-in cannot interpose on, or be interposed by, the copies of dualeye_net and dualeye_mavlink in dualeye.
target_link_options(dualeye_mavlink_driver PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(dualeye_mavlink_driver PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${DUALEYE_PLUGIN_OUTPUT_DIR}
                                                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
