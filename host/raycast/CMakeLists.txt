# shclip_host_raycast: the CPU ray caster behind the `reference` method's G-buffer: a median-split
# BVH over the scene's triangles and primary rays from the camera's view and projection matrices.
if(NOT TARGET shclip_host_scene)
  message(STATUS "host/raycast skipped: needs host/scene (tinygltf and GLM)")
  return()
endif()
find_package(Threads REQUIRED)

shclip_add_host_library(shclip_host_raycast
  ray_triangle_intersection.cpp triangle_bvh.cpp triangle_bvh_gpu_layout.cpp scene_ray_caster.cpp camera_rays.cpp
  gbuffer.cpp)
add_library(shclip::host_raycast ALIAS shclip_host_raycast)
target_link_libraries(shclip_host_raycast PUBLIC shclip_host_scene Threads::Threads)

# Writes a scene's G-buffer as images and times the ray caster (needs host/image).
if(TARGET shclip_host_image)
  add_executable(shclip-render-gbuffer render_gbuffer_main.cpp)
  target_compile_options(shclip-render-gbuffer PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(shclip-render-gbuffer PRIVATE shclip_host_raycast shclip_host_image)
endif()

shclip_add_host_unit_tests(shclip_host_raycast
  ray_triangle_intersection_test triangle_bvh_test camera_rays_test gbuffer_test)
