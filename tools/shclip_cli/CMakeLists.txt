# The shclip command-line tool: `shclip integrate` answers JSON-lines queries on stdin.
find_package(nlohmann_json 3 REQUIRED)

add_executable(shclip-cli
  main.cpp
  help_text.cpp
  integrate_command.cpp
  line_reader.cpp
  output_writer.cpp
  json_event_reader.cpp
  query_parser.cpp
  query_backend.cpp
  cpu_query_backend.cpp
  result_formatter.cpp
)
set_target_properties(shclip-cli PROPERTIES OUTPUT_NAME shclip)
target_link_libraries(shclip-cli PRIVATE shclip nlohmann_json::nlohmann_json)
target_compile_options(shclip-cli PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(shclip-cli PRIVATE SHCLIP_VERSION="${PROJECT_VERSION}")
# The GPU backends (--backend gl|vulkan): with SHCLIP_BUILD_GPU_BACKENDS, when host/gpu_compute
# found EGL, Vulkan and glslang.
if(TARGET shclip_gpu_compute AND SHCLIP_BUILD_GPU_BACKENDS)
  target_sources(shclip-cli PRIVATE gpu_query_backend.cpp gl_query_backend.cpp vulkan_query_backend.cpp)
  target_link_libraries(shclip-cli PRIVATE shclip_gpu_compute)
  target_compile_definitions(shclip-cli PRIVATE SHCLIP_HAVE_GPU_BACKENDS)
endif()

install(TARGETS shclip-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
