# shclip_host_image: linear RGB float images, EXR and tone-mapped PNG files (OpenImageIO), and the
# error metrics the renderers' comparisons report.
find_package(OpenImageIO QUIET)
if(NOT TARGET OpenImageIO::OpenImageIO)
  message(STATUS "host/image skipped: needs OpenImageIO (libopenimageio-dev)")
  return()
endif()
# Debian's OpenImageIO target lists /usr/include/opencv4 (INTERFACE_INCLUDE_DIRECTORIES and
# INTERFACE_SYSTEM_INCLUDE_DIRECTORIES), which does not exist without libopencv-dev: drop it.
foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(directories OpenImageIO::OpenImageIO ${property})
  if(directories)
    list(FILTER directories EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${property} "${directories}")
  endif()
endforeach()

shclip_add_host_library(shclip_host_image tone_mapping.cpp image_files.cpp image_comparison.cpp)
add_library(shclip::host_image ALIAS shclip_host_image)
target_link_libraries(shclip_host_image PUBLIC shclip PRIVATE OpenImageIO::OpenImageIO)

shclip_add_host_unit_tests(shclip_host_image tone_mapping_test image_files_test image_comparison_test)
if(TARGET image_files_test)
  # The file test reads PNGs back through OpenImageIO to check the 8-bit values.
  target_link_libraries(image_files_test PRIVATE OpenImageIO::OpenImageIO)
endif()
