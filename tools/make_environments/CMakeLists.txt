# shclip-make-environments writes the project's test environment maps (assets/environments/sky.exr,
# host/environment/sky_environment.h). environment_map_test (host/environment) checks that the
# committed file is exactly what it writes now.
if(NOT TARGET shclip_host_environment)
  message(STATUS "shclip-make-environments skipped: needs host/environment")
  return()
endif()
add_executable(shclip-make-environments make_environments.cpp)
target_compile_options(shclip-make-environments PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(shclip-make-environments PRIVATE shclip_host_environment)
# Rewrites the committed map: cmake --build BUILD --target shclip-regenerate-environments
add_custom_target(shclip-regenerate-environments
  COMMAND shclip-make-environments --output-dir ${PROJECT_SOURCE_DIR}/assets/environments
  COMMENT "Writing assets/environments/sky.exr"
  VERBATIM)
