# shclip_host_environment: environment maps (lat-long EXR/HDR through OpenImageIO), their SH
# projection, SH product matrix and zonal lobe weights (portals, issue 7), and the project's test
# environment assets/environments/sky.exr (sky_environment.h; tools/make_environments writes it).
if(NOT TARGET shclip_host_image OR NOT TARGET shclip_host_scene)
  message(STATUS "host/environment skipped: needs host/image and host/scene")
  return()
endif()

shclip_add_host_library(shclip_host_environment environment_map.cpp environment_projection.cpp sky_environment.cpp
                        portal_environments.cpp)
add_library(shclip::host_environment ALIAS shclip_host_environment)
target_link_libraries(shclip_host_environment PUBLIC shclip shclip_host_image shclip_host_scene)

shclip_add_host_unit_tests(shclip_host_environment environment_map_test environment_projection_test)
if(TARGET environment_map_test)
  # Checks the committed sky.exr.
  target_compile_definitions(environment_map_test PRIVATE
    SHCLIP_ENVIRONMENTS_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/environments")
endif()
