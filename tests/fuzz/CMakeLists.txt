# libFuzzer targets (clang only; preset "fuzz"): two input parsers, and `radiosity solve` end to
# end (fuzz_solve, below). The library is instrumented through rad_options
# (-fsanitize=fuzzer-no-link,address,undefined).
foreach(name fuzz_scene_loader fuzz_options)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rad_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# `radiosity solve` end to end: the command's sources (tools/cmd_*.cpp, not its main) in the
# fuzzer, the hemicube drawn in the OSMesa context of the offscreen shell's headless factory.
file(GLOB RAD_FUZZ_COMMANDS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/cmd_*.cpp)
add_executable(fuzz_solve fuzz_solve.cpp ${RAD_FUZZ_COMMANDS})
target_include_directories(fuzz_solve PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(fuzz_solve PRIVATE rad_shell_offscreen CLI11::CLI11
                                         nlohmann_json::nlohmann_json)
target_link_options(fuzz_solve PRIVATE -fsanitize=fuzzer)
