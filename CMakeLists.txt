# Radiosity teaching suite: a GL-free core, a GL layer that links no GL provider, two app
# shells (freeglut window, OSMesa offscreen), one program per course step, a batch CLI, tests.
cmake_minimum_required(VERSION 3.25)
project(radiosity LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every executable lands in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RAD_BUILD_TESTS "Build the tests" ON)
option(RAD_BUILD_BENCH "Build the benchmarks" ON)
option(RAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RAD_STRICT "Warnings are errors, -Wshadow added (CI's strict build)" OFF)

# Warnings (and sanitizers) travel to every target through this INTERFACE target.
add_library(rad_options INTERFACE)
target_compile_options(rad_options INTERFACE -Wall -Wextra -Wpedantic)
if(RAD_STRICT)
  target_compile_options(rad_options INTERFACE -Wshadow -Werror)
endif()
if(RAD_FUZZ)
  # Instrument every library for libFuzzer; only the fuzz targets are built in this preset.
  target_compile_options(rad_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                               -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rad_options INTERFACE -fsanitize=address,undefined)
endif()
if(RAD_SANITIZE)
  target_compile_options(rad_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                               -fno-sanitize-recover=undefined)
  target_link_options(rad_options INTERFACE -fsanitize=address,undefined)
endif()

# The web build (preset `web`, emscripten): the library and every step as pages, nothing else.
if(EMSCRIPTEN)
  include(web/web.cmake)
  return()
endif()

# Dependencies: Debian packages only.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Ray casting (core/geometry/ray_caster.h): Embree 3 (Debian libembree-dev).
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(GLUT REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The headless provider (shell/common/headless.h), one per build: OSMesa (shell/offscreen/) or
# EGL (shell/egl/, GLVND's libOpenGL + libEGL, never libGL). auto: OSMesa where it is installed.
set(RAD_HEADLESS auto CACHE STRING "Headless GL provider: osmesa, egl or auto")
set_property(CACHE RAD_HEADLESS PROPERTY STRINGS auto osmesa egl)
if(RAD_HEADLESS STREQUAL "auto")
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    set(RAD_HEADLESS_PROVIDER osmesa)
  else()
    set(RAD_HEADLESS_PROVIDER egl)
  endif()
elseif(RAD_HEADLESS STREQUAL "osmesa" OR RAD_HEADLESS STREQUAL "egl")
  set(RAD_HEADLESS_PROVIDER ${RAD_HEADLESS})
else()
  message(FATAL_ERROR "RAD_HEADLESS=${RAD_HEADLESS}: choose osmesa, egl or auto")
endif()
if(RAD_HEADLESS_PROVIDER STREQUAL "osmesa")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
else()
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
endif()
message(STATUS "Headless GL provider: ${RAD_HEADLESS_PROVIDER} (RAD_HEADLESS=${RAD_HEADLESS})")

set(RAD_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "Overlay font")
set(RAD_FONT_FILE_BOLD "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf" CACHE FILEPATH "Overlay bold font")

add_subdirectory(common)
add_subdirectory(tools)
add_subdirectory(demos)
if(RAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RAD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(RAD_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
