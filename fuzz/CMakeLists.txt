# One libFuzzer target per reader of user files (docs/ARCHITECTURE.md, Fuzzing). Built with
# -DGRAINLAB_FUZZ=ON by clang; tools/fuzz.sh builds and runs them.
foreach(reader scenario_toml particle_csv stl state)
  add_executable(${reader}_fuzzer ${reader}_fuzzer.cpp)
  target_link_libraries(${reader}_fuzzer PRIVATE grainlab_core)
  target_link_options(${reader}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${reader}_fuzzer PRIVATE
    GRAINLAB_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
