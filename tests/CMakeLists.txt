find_package(GTest REQUIRED)
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS *.cpp)
list(FILTER test_sources EXCLUDE REGEX "/fuzz/")  # libFuzzer targets, built by NEUROLOOP_FUZZ
add_executable(neuroloop_tests ${test_sources})
target_include_directories(neuroloop_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(neuroloop_tests PRIVATE neuroloop_engine GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json)
# the end-to-end tests drive the real executable and read the real scenes
target_compile_definitions(neuroloop_tests PRIVATE
  NEUROLOOP_BINARY="$<TARGET_FILE:neuroloop>"
  NEUROLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(neuroloop_tests neuroloop)
include(GoogleTest)
gtest_discover_tests(neuroloop_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
