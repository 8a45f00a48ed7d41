# libFuzzer targets, one per loader (clang only): fuzz_scenario, fuzz_brain, fuzz_motion, fuzz_urdf, fuzz_sdf.
# Seeded and run by tools/fuzz.sh; the inputs that once crashed live in regressions/<loader>/.
set(loaders scenario brain motion urdf sdf)  # in the order of fuzz::loaders
foreach(name IN LISTS loaders)
  list(FIND loaders ${name} index)
  add_executable(fuzz_${name} fuzz_target.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE NEUROLOOP_FUZZ_LOADER=${index} NEUROLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${name} PRIVATE neuroloop_engine)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
