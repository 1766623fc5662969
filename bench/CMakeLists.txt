# Benchmarks (Google Benchmark): one program per bench_*.cpp, linked with the headless shell
# (OSMesa or EGL, RAD_HEADLESS) so that GL work runs headless. Results and their reading go to
# docs/BENCHMARKS.md.
file(GLOB RAD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${RAD_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rad_shell_offscreen benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
endforeach()
