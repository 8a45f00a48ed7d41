cmake_minimum_required(VERSION 3.25)
project(neuroloop VERSION 0.1.0 LANGUAGES C CXX)  # C: the ROS 2 message types idlc generates

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(NEUROLOOP_TESTS "Build the GoogleTest suite" ON)
option(NEUROLOOP_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(NEUROLOOP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(NEUROLOOP_TSAN "Build with ThreadSanitizer" OFF)
option(NEUROLOOP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)
option(NEUROLOOP_WERROR "Treat warnings as errors" OFF)
option(NEUROLOOP_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
option(NEUROLOOP_BENCH_SLOWDOWN "Test build: the brain step takes half again its time, which neuroloop bench must flag" OFF)
# the module loads into an interpreter built without the sanitizers' runtimes
if(NEUROLOOP_SANITIZE OR NEUROLOOP_TSAN OR NEUROLOOP_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(NEUROLOOP_PYTHON "Build the Python module (python/)" ${python_default})
if(NEUROLOOP_PYTHON)
  # the engine is linked into the module, a shared object
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# dependencies, found once and used as targets
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Threads REQUIRED)
find_package(muparser REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# tinyxml, urdfdom's own XML parser, gives the line of a URDF that is not well-formed XML
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# the filmed frames' own llvmpipe screen (render/frame_buffers.hpp)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# SDF robot models beside URDF
find_package(sdformat12 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# the live page's server (run --serve); Debian builds it as a library, whose flags the .pc gives
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# run.nwb and spikes.h5 (run --export): the HDF5 C library, NWB's and SONATA's container
# (FindHDF5 compiles a C test program to learn its flags, so C is enabled for it)
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
# the brain on several ranks (mpirun); a build without MPI runs on one
find_package(MPI COMPONENTS CXX)
option(NEUROLOOP_MPI "Run the brain on MPI ranks under mpirun (on when MPI is found)" ${MPI_CXX_FOUND})
if(NEUROLOOP_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "NEUROLOOP_MPI is on, but no MPI was found (Debian: openmpi-bin libopenmpi-dev)")
endif()

# the revision summary.json records, taken at every build (src/loop/revision.cmake)
set(revision_cpp ${PROJECT_BINARY_DIR}/generated/revision.cpp)
set(write_revision ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${revision_cpp} -P ${PROJECT_SOURCE_DIR}/src/loop/revision.cmake)
execute_process(COMMAND ${write_revision})
add_custom_target(neuroloop_revision COMMAND ${write_revision} BYPRODUCTS ${revision_cpp} VERBATIM)
# the ROS 2 bridge's DDS side: a plugin the trial loads only for a scene with ros2:, built where
# Cyclone DDS is (the DDS of ROS 2 Humble); its message types are compiled from ros2/idl by idlc
find_package(CycloneDDS QUIET)
option(NEUROLOOP_ROS2 "Build the ROS 2 bridge plugin (on when Cyclone DDS is found)" ${CycloneDDS_FOUND})
if(NEUROLOOP_ROS2)
  find_package(CycloneDDS REQUIRED)
  file(GLOB ros2_idl CONFIGURE_DEPENDS ros2/idl/*.idl)
  idlc_generate(TARGET neuroloop_ros2_types FILES ${ros2_idl} INCLUDES ${PROJECT_SOURCE_DIR}/ros2/idl NO_TYPE_INFO)
  add_library(neuroloop_ros2 MODULE ros2/plugin/ros2_plugin.cpp)
  target_include_directories(neuroloop_ros2 PRIVATE include)
  target_link_libraries(neuroloop_ros2 PRIVATE neuroloop_ros2_types CycloneDDS::ddsc)
  set_target_properties(neuroloop_ros2 PROPERTIES CXX_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
  set(ros2_plugin_path "$<TARGET_FILE:neuroloop_ros2>")
else()
  set(ros2_plugin_path "")
endif()
# a browser's camera frames are decoded by libjpeg-turbo itself, strictly: corrupt data is an error, not a warning on stderr
find_package(JPEG REQUIRED)
# the trial video is written with FFmpeg's own libraries: OpenCV's writer takes no muxer options
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

add_library(neuroloop_warnings INTERFACE)
target_compile_options(neuroloop_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${NEUROLOOP_WERROR}>:-Werror>)

if(NEUROLOOP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  # the loaders are fuzzed, not Python: a PyNN brain is refused instead of run per input
  add_compile_definitions(NEUROLOOP_FUZZING)
  set(NEUROLOOP_SANITIZE ON)
endif()
if(NEUROLOOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(NEUROLOOP_ASSERTIONS=1 NEUROLOOP_SANITIZE_BUILD=1)
elseif(NEUROLOOP_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  add_compile_definitions(NEUROLOOP_ASSERTIONS=1 NEUROLOOP_SANITIZE_BUILD=1)
elseif(NEUROLOOP_NATIVE)
  add_compile_options(-march=native)
endif()
# fused multiply-add contraction would make results depend on the instruction set chosen
add_compile_options(-ffp-contract=off)

# the engine is everything but the command line and its benchmark harness (src/app)
file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS src/*.cpp)
list(FILTER engine_sources EXCLUDE REGEX "/src/app/")
# the live page's files, built into the binary: the server reads nothing from disk
file(GLOB live_page_files CONFIGURE_DEPENDS src/loop/live/page/*)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/generated/live_page.cpp
  COMMAND ${CMAKE_COMMAND} "-DFILES=${live_page_files}" -DOUT=${PROJECT_BINARY_DIR}/generated/live_page.cpp
          -P ${PROJECT_SOURCE_DIR}/src/loop/live/embed_page.cmake
  DEPENDS ${live_page_files} src/loop/live/embed_page.cmake VERBATIM)
add_library(neuroloop_engine STATIC ${engine_sources} ${revision_cpp} ${PROJECT_BINARY_DIR}/generated/live_page.cpp)
add_dependencies(neuroloop_engine neuroloop_revision)
# the Hodgkin–Huxley membranes spend their time in exp: fast math lets the compiler call the
# vector exp of glibc's libmvec (contraction stays off, as everywhere)
set_source_files_properties(src/brain/neurons/hh.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math;-ffp-contract=off")
if(NEUROLOOP_BENCH_SLOWDOWN)
  set_property(SOURCE src/brain/advance.cpp APPEND PROPERTY COMPILE_DEFINITIONS NEUROLOOP_BENCH_SLOWDOWN=1)
endif()
# a scene's figure is drawn by the project's own script, wherever the build is
set_source_files_properties(src/app/run_check_info.cpp PROPERTIES COMPILE_DEFINITIONS NEUROLOOP_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
set_source_files_properties(src/loop/ros2_bridge.cpp PROPERTIES COMPILE_DEFINITIONS NEUROLOOP_ROS2_PLUGIN="${ros2_plugin_path}")
set_source_files_properties(src/scenario/pynn_brain.cpp PROPERTIES COMPILE_DEFINITIONS NEUROLOOP_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
target_include_directories(neuroloop_engine PUBLIC include PRIVATE src)
target_compile_definitions(neuroloop_engine PUBLIC NEUROLOOP_VERSION="${PROJECT_VERSION}")
target_link_libraries(neuroloop_engine
  PUBLIC fmt::fmt Threads::Threads Eigen3::Eigen PkgConfig::ODE ${OpenCV_LIBS}
  PRIVATE neuroloop_warnings yaml-cpp nlohmann_json::nlohmann_json muparser::muparser PkgConfig::URDFDOM sdformat12::sdformat12 PkgConfig::OSMESA PkgConfig::EGL PkgConfig::LIBAV assimp::assimp OpenSSL::Crypto PkgConfig::HTTPLIB HDF5::HDF5 JPEG::JPEG)
target_include_directories(neuroloop_engine SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
if(NEUROLOOP_MPI)
  target_link_libraries(neuroloop_engine PRIVATE MPI::MPI_CXX)
  set_property(SOURCE src/core/ranks.cpp APPEND PROPERTY COMPILE_DEFINITIONS NEUROLOOP_HAVE_MPI=1)
endif()

file(GLOB app_sources CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(neuroloop ${app_sources})
target_include_directories(neuroloop PRIVATE src)
target_link_libraries(neuroloop PRIVATE neuroloop_engine neuroloop_warnings nlohmann_json::nlohmann_json CLI11::CLI11)

if(NEUROLOOP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NEUROLOOP_BENCH)
  add_subdirectory(bench)
endif()
if(NEUROLOOP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(NEUROLOOP_PYTHON)
  add_subdirectory(python)
endif()
