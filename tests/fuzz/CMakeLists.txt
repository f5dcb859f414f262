# libFuzzer targets for the four file readers and for the World built from every scenario
# that validates (fuzz_world: 50 decisions under Box2D's assertions), built in the sanitizer tree when SFGM_FUZZ is
# on (scripts/fuzz configures it: clang, ASan + UBSan, every object with fuzzer coverage).
foreach(target scenario world policy params recording)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE sfgm_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
