# The generic UDP thruster driver (udp_driver.c): plain C11 against dualeye/controller_plugin.h alone.
enable_language(C)
add_library(dualeye_udp_driver MODULE udp_driver.c)
target_include_directories(dualeye_udp_driver PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(dualeye_udp_driver PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${DUALEYE_PLUGIN_OUTPUT_DIR}
                                                    C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# `dualeye hil --setup` names this library in the config it writes, beside the binary: build them together.
add_dependencies(dualeye dualeye_udp_driver)
