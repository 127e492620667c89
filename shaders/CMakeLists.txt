# Compute shaders: *.comp to SPIR-V at build time, embedded as uint32_t arrays in generated headers
# (<build>/generated/shaders/<name>.spv.h, array <name>_spv), so the binary carries its kernels. Linking
# dualeye_shaders gives a target that include path and builds the headers first; only dualeye_vulkan does.
file(GLOB DUALEYE_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
file(GLOB DUALEYE_SHADER_INCLUDES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(generated ${PROJECT_BINARY_DIR}/generated)
set(DUALEYE_SHADER_HEADERS)
foreach(shader IN LISTS DUALEYE_SHADERS)
  get_filename_component(shader_name ${shader} NAME_WE)
  set(header ${generated}/shaders/${shader_name}.spv.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}/shaders
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.1 -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn ${shader_name}_spv -o ${header} ${shader}
    DEPENDS ${shader} ${DUALEYE_SHADER_INCLUDES}
    COMMENT "glslang: ${shader_name}.comp"
    VERBATIM)
  list(APPEND DUALEYE_SHADER_HEADERS ${header})
endforeach()
add_custom_target(dualeye_shader_headers DEPENDS ${DUALEYE_SHADER_HEADERS})
add_library(dualeye_shaders INTERFACE)
target_include_directories(dualeye_shaders INTERFACE ${generated})
add_dependencies(dualeye_shaders dualeye_shader_headers)
