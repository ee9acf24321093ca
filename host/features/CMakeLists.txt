# shclip_host_features: a scene's feature set (the effects it calls for: scene_features.h), the
# conservative shadowing test behind `shadows` (occluder_shadowing.h) and the render plan built
# from the features: the lighting shader's #defines and the pass list (render_plan.h; README.md).
if(NOT TARGET shclip_host_scene)
  message(STATUS "host/features skipped: needs host/scene")
  return()
endif()
shclip_add_host_library(shclip_host_features scene_features.cpp occluder_shadowing.cpp render_plan.cpp)
target_link_libraries(shclip_host_features PUBLIC shclip_host_scene)
shclip_add_host_unit_tests(shclip_host_features scene_features_test occluder_shadowing_test render_plan_test)
