# The C++ reference library: the same math as glsl/, in float and double, plus the ground truth.
add_library(shclip STATIC
  spherical_harmonics.cpp
  spherical_polygon.cpp
  solid_angle.cpp
  horizon_clipping.cpp
  lobe_directions.cpp
  zonal_integrals_legendre.cpp
  zonal_integrals_axial_moments.cpp
  small_polygon_cubature.cpp
  polygon_integrator.cpp
  zonal_lobes.cpp
  ground_truth.cpp
  arvo_phong.cpp
  ggx_brdf.cpp
  ltc.cpp
  spherical_harmonic_product.cpp
)
add_library(shclip::shclip ALIAS shclip)
target_include_directories(shclip PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(shclip PUBLIC cxx_std_20)
target_compile_options(shclip PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(shclip PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Test support (random polygon sets, the accuracy study): used by tests and tools, not installed.
add_library(shclip_testing STATIC testing/accuracy_study.cpp testing/stability_cases.cpp testing/baseline_references.cpp
            testing/baseline_stability.cpp)
target_include_directories(shclip_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shclip_testing PUBLIC shclip)
target_link_libraries(shclip_testing PUBLIC Threads::Threads)

if(SHCLIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Unit tests live beside the code they test (name_test.cpp next to name.cpp).
  set(SHCLIP_UNIT_TESTS
    spherical_harmonics_test
    spherical_polygon_test
    solid_angle_test
    horizon_clipping_test
    lobe_directions_test
    polygon_integrator_test
    zonal_lobes_test
    ground_truth_test
    arvo_phong_test
    ggx_brdf_test
    ltc_test
    spherical_harmonic_product_test
    compensated_arithmetic_test
  )
  foreach(test_name IN LISTS SHCLIP_UNIT_TESTS)
    add_executable(${test_name} ${test_name}.cpp)
    target_link_libraries(${test_name} PRIVATE shclip GTest::gtest_main)
    gtest_discover_tests(${test_name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endforeach()
  # The Arvo tests take their ground truth from testing/baseline_references.h.
  target_link_libraries(arvo_phong_test PRIVATE shclip_testing)
  # The small-polygon switch's float study draws random_polygons.h's polygons.
  add_executable(small_polygon_cubature_test small_polygon_cubature_test.cpp)
  target_link_libraries(small_polygon_cubature_test PRIVATE shclip_testing GTest::gtest_main)
  gtest_discover_tests(small_polygon_cubature_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  # The SH evaluation's accuracy near the poles draws random_polygons.h's directions.
  target_link_libraries(spherical_harmonics_test PRIVATE shclip_testing)
  # LTC: the unit tests read the committed table; the accuracy half (label accuracy) compares LTC
  # with the ground truth on polygon lights.
  set(SHCLIP_LTC_TABLE_DEFINITION SHCLIP_LTC_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/ltc/ggx_ltc_64x64.csv")
  target_compile_definitions(ltc_test PRIVATE ${SHCLIP_LTC_TABLE_DEFINITION})
  target_compile_definitions(ggx_brdf_test PRIVATE ${SHCLIP_LTC_TABLE_DEFINITION})
  add_executable(ltc_accuracy_test ltc_test.cpp)
  target_compile_definitions(ltc_accuracy_test PRIVATE ${SHCLIP_LTC_TABLE_DEFINITION} SHCLIP_LTC_ACCURACY_SUITE)
  target_link_libraries(ltc_accuracy_test PRIVATE shclip GTest::gtest_main)
  gtest_discover_tests(ltc_accuracy_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)
  # The accuracy suite: both integrators against the ground truth on random polygons. One process
  # for all its cases: they share one study (minutes on every core), which a process per case
  # would compute three times over.
  add_executable(accuracy_test accuracy_test.cpp)
  target_link_libraries(accuracy_test PRIVATE shclip_testing GTest::gtest_main)
  add_test(NAME accuracy_study COMMAND accuracy_test)
  set_tests_properties(accuracy_study PROPERTIES LABELS accuracy TIMEOUT 1200 PROCESSORS 2 COST 400)
  add_executable(zhf_papers_code_test zhf_papers_code_test.cpp)
  target_link_libraries(zhf_papers_code_test PRIVATE shclip GTest::gtest_main)
  gtest_discover_tests(zhf_papers_code_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)
endif()
