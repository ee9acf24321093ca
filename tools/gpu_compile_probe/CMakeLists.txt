# shclip-gpu-compile-probe: the OpenGL driver's compile + first-dispatch time of a compute shader
# (built with the GPU backends only).
if(NOT TARGET shclip_gpu_compute OR NOT SHCLIP_BUILD_GPU_BACKENDS)
  return()
endif()
add_executable(shclip-gpu-compile-probe compile_probe.cpp)
target_link_libraries(shclip-gpu-compile-probe PRIVATE shclip_gpu_compute)
target_compile_options(shclip-gpu-compile-probe PRIVATE -Wall -Wextra -Wpedantic)

# shclip-vulkan-compile-probe: the Vulkan driver's pipeline creation + first-dispatch time of a
# SPIR-V compute module with integrate_queries.comp's layout.
find_package(Vulkan REQUIRED)
add_executable(shclip-vulkan-compile-probe vulkan_compile_probe.cpp)
target_link_libraries(shclip-vulkan-compile-probe PRIVATE shclip_gpu_compute Vulkan::Vulkan)
target_compile_options(shclip-vulkan-compile-probe PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# A file that is not SPIR-V, or a missing one, is rejected before any Vulkan work, with a message
# naming the problem and exit code 2 (label cli).
if(SHCLIP_BUILD_TESTS)
  add_test(NAME vulkan_compile_probe_rejects_bad_input
    COMMAND sh -c "printf 'not spir-v' >not_spirv.txt; \"$0\" not_spirv.txt 2>bad_module.txt; test $? -eq 2 || exit 1; \
grep -q 'not_spirv.txt is not a SPIR-V module (10 bytes' bad_module.txt || exit 1; \
\"$0\" missing.spv 2>missing.txt; test $? -eq 2 || exit 1; grep -q 'cannot read missing.spv' missing.txt || exit 1; \
\"$0\" 2>usage.txt; test $? -eq 2 || exit 1; grep -q 'usage: shclip-vulkan-compile-probe SHADER.spv' usage.txt"
            $<TARGET_FILE:shclip-vulkan-compile-probe>
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(vulkan_compile_probe_rejects_bad_input PROPERTIES LABELS cli)
endif()
