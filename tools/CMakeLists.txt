# Command-line tools: the shclip CLI, the table generators and the benchmarks.
add_subdirectory(generate_tables)

add_subdirectory(shclip_cli)
add_subdirectory(sample_table)
add_subdirectory(accuracy_table)
add_subdirectory(stability_table)
add_subdirectory(generate_glsl_tables)
add_subdirectory(fit_ltc)
add_subdirectory(generate_brdf_sh_table)
add_subdirectory(make_scenes)
add_subdirectory(make_environments)
add_subdirectory(gpu_compile_probe)

if(SHCLIP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
