# Compute shaders: *.comp to SPIR-V at build time, embedded as uint32_t arrays in generated headers
# (<build>/generated/shaders/<name>.spv.h, array <name>_spv), so the binary carries its kernels. Linking
# dualeye_shaders gives a target that include path and builds the headers first; only dualeye_vulkan does.
file(GLOB DUALEYE_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
file(GLOB DUALEYE_SHADER_INCLUDES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(generated ${PROJECT_BINARY_DIR}/generated)
set(DUALEYE_SHADER_HEADERS)
# One kernel: <name>.spv.h from `source`, with the preprocessor definitions that follow it.
function(dualeye_shader name source)
  set(header ${generated}/shaders/${name}.spv.h)
  list(TRANSFORM ARGN PREPEND -D OUTPUT_VARIABLE defines)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}/shaders
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.1 -I${CMAKE_CURRENT_SOURCE_DIR} ${defines}
            --vn ${name}_spv -o ${header} ${source}
    DEPENDS ${source} ${DUALEYE_SHADER_INCLUDES}
    COMMENT "glslang: ${name}"
    VERBATIM)
  set(DUALEYE_SHADER_HEADERS ${DUALEYE_SHADER_HEADERS} ${header} PARENT_SCOPE)
endfunction()
foreach(shader IN LISTS DUALEYE_SHADERS)
  get_filename_component(shader_name ${shader} NAME_WE)
  dualeye_shader(${shader_name} ${shader})
endforeach()
# The fitness kernel reading its tables by texelFetch, for devices without r16ui storage texel buffers; and built
# for markers of 2, 3 and 4 spheres, its circles unrolled.
dualeye_shader(fitness_sampled ${CMAKE_CURRENT_SOURCE_DIR}/fitness.comp DUALEYE_SAMPLED_TABLES)
foreach(spheres 2 3 4)
  dualeye_shader(fitness_${spheres}_spheres ${CMAKE_CURRENT_SOURCE_DIR}/fitness.comp DUALEYE_SPHERES=${spheres})
endforeach()
add_custom_target(dualeye_shader_headers DEPENDS ${DUALEYE_SHADER_HEADERS})
add_library(dualeye_shaders INTERFACE)
target_include_directories(dualeye_shaders INTERFACE ${generated})
add_dependencies(dualeye_shaders dualeye_shader_headers)
