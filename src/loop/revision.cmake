# Writes the build's revision.cpp (cmake -DSOURCE_DIR=… -DOUTPUT=… -P revision.cmake). Run at every
# build, so that summary.json names the commit the binary was built from, not the one its build
# was configured at; configure_file rewrites the file only when the revision changed, so an
# unchanged tree recompiles nothing.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE NEUROLOOP_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
if(NOT git_status EQUAL 0 OR NEUROLOOP_GIT_REVISION STREQUAL "")
  set(NEUROLOOP_GIT_REVISION unknown)
endif()
configure_file(${SOURCE_DIR}/src/loop/revision.cpp.in ${OUTPUT} @ONLY)
