# libFuzzer targets (clang only; preset "fuzz"). Each fuzzes one input parser; the library is
# instrumented through rad_options (-fsanitize=fuzzer-no-link,address,undefined).
foreach(name fuzz_scene_loader fuzz_options)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rad_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
