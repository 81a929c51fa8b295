# libFuzzer targets, one per parser (only with -DREGRASP_FUZZ=ON and clang; see scripts/fuzz.sh).
# The libraries are built with -fsanitize=fuzzer-no-link plus ASan and UBSan (top-level CMakeLists).
foreach(target fuzz_scene fuzz_plan fuzz_urdf fuzz_mesh fuzz_rai_g fuzz_rai_includes)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE regrasp::map regrasp::core regrasp::warnings)
  target_compile_definitions(${target} PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
