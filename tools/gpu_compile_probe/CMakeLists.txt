# shclip-gpu-compile-probe: the OpenGL driver's compile + first-dispatch time of a compute shader
# (built with the GPU backends only).
if(NOT TARGET shclip_gpu_compute OR NOT SHCLIP_BUILD_GPU_BACKENDS)
  return()
endif()
add_executable(shclip-gpu-compile-probe compile_probe.cpp)
target_link_libraries(shclip-gpu-compile-probe PRIVATE shclip_gpu_compute)
target_compile_options(shclip-gpu-compile-probe PRIVATE -Wall -Wextra -Wpedantic)
