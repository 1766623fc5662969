# libFuzzer targets (clang only; preset "fuzz"): two input parsers, and `radiosity solve` end to
# end (fuzz_solve, below). The library is instrumented through rad_options
# (-fsanitize=fuzzer-no-link,address,undefined).
foreach(name fuzz_scene_loader fuzz_options)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rad_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# `radiosity solve` end to end: the command's sources (every tools/*.cpp but its main,
# radiosity.cpp) in the fuzzer, the hemicube drawn in the offscreen shell's headless context.
file(GLOB RAD_FUZZ_COMMANDS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.cpp)
list(REMOVE_ITEM RAD_FUZZ_COMMANDS ${CMAKE_SOURCE_DIR}/tools/radiosity.cpp)
add_executable(fuzz_solve fuzz_solve.cpp ${RAD_FUZZ_COMMANDS})
target_include_directories(fuzz_solve PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(fuzz_solve PRIVATE rad_shell_offscreen CLI11::CLI11
                                         nlohmann_json::nlohmann_json)
target_link_options(fuzz_solve PRIVATE -fsanitize=fuzzer)
