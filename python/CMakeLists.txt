# The Python module: neuroloop/_neuroloop*.so is built into the package folder itself, so that
# the package works from the repository (tools/setup.sh puts python/ on Python's path) and
# `pip install .` copies it as it is.
# Debian's interpreter, for which tools/setup.sh installs NumPy and pytest, unless one is named
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

pybind11_add_module(_neuroloop MODULE src/module.cpp src/python_transfer_function.cpp src/frames.cpp)
target_include_directories(_neuroloop PRIVATE src)
target_link_libraries(_neuroloop PRIVATE neuroloop_engine neuroloop_warnings)
set_target_properties(_neuroloop PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/neuroloop)

if(NEUROLOOP_TESTS)
  add_test(NAME python_api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_api PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};NEUROLOOP_BINARY=$<TARGET_FILE:neuroloop>"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 900)
endif()
