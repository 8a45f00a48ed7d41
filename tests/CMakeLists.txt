find_package(GTest REQUIRED)
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS *.cpp)
list(FILTER test_sources EXCLUDE REGEX "/fuzz/")  # libFuzzer targets, built by NEUROLOOP_FUZZ
list(FILTER test_sources EXCLUDE REGEX "/ros2/")  # a DDS peer process, built below
add_executable(neuroloop_tests ${test_sources})
target_include_directories(neuroloop_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(neuroloop_tests PRIVATE neuroloop_engine GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json PkgConfig::URDFDOM sdformat12::sdformat12)  # the references the robot-file tests compare with
# the end-to-end tests drive the real executable and read the real scenes
target_compile_definitions(neuroloop_tests PRIVATE
  NEUROLOOP_BINARY="$<TARGET_FILE:neuroloop>"
  NEUROLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(neuroloop_tests neuroloop)
include(GoogleTest)
gtest_discover_tests(neuroloop_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# the web page of `run --serve` and report.html, driven in headless Chromium, and the figures; not
# in the sanitizer builds, whose slower binary would only test the browser's patience
if(NOT NEUROLOOP_SANITIZE AND NOT NEUROLOOP_TSAN)
  add_test(NAME web_view COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/web)
  set_tests_properties(web_view PROPERTIES
    ENVIRONMENT "NEUROLOOP_BINARY=$<TARGET_FILE:neuroloop>" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 900)
  # the scenes' figures (tools/plot_run.py) drawn from short runs, each panel read back
  add_test(NAME figures COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/figures)
  set_tests_properties(figures PROPERTIES
    ENVIRONMENT "NEUROLOOP_BINARY=$<TARGET_FILE:neuroloop>" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600)
  # run --export's run.nwb and spikes.h5 read back with h5py and compared with the CSVs
  add_test(NAME interop COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/interop)
  set_tests_properties(interop PROPERTIES
    ENVIRONMENT "NEUROLOOP_BINARY=$<TARGET_FILE:neuroloop>" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 300)
  # the rules the learning tools write, at work through the Python module (tools/learn_*.py)
  add_test(NAME learning_tools COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(learning_tools PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600)
endif()

# the brain on MPI ranks: runs under mpirun -np 2 and 4 (loopback) give the one-rank run's files
if(NEUROLOOP_MPI AND NOT NEUROLOOP_SANITIZE AND NOT NEUROLOOP_TSAN)
  add_test(NAME mpi_ranks COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
  set_tests_properties(mpi_ranks PROPERTIES
    ENVIRONMENT "NEUROLOOP_BINARY=$<TARGET_FILE:neuroloop>;NEUROLOOP_MPIRUN=${MPIEXEC_EXECUTABLE}" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600)
endif()

# the ROS 2 bridge against a peer process written on Cyclone DDS alone, as a ROS 2 node would be
if(NEUROLOOP_ROS2 AND NOT NEUROLOOP_SANITIZE AND NOT NEUROLOOP_TSAN)
  add_executable(ros2_peer ros2/ros2_peer.cpp)
  target_include_directories(ros2_peer PRIVATE ${PROJECT_SOURCE_DIR}/ros2/plugin)
  target_link_libraries(ros2_peer PRIVATE neuroloop_ros2_types CycloneDDS::ddsc)
  add_test(NAME ros2_bridge COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros2)
  set_tests_properties(ros2_bridge PROPERTIES
    ENVIRONMENT "NEUROLOOP_BINARY=$<TARGET_FILE:neuroloop>;NEUROLOOP_ROS2_PEER=$<TARGET_FILE:ros2_peer>" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 300)
endif()
