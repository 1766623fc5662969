# Tests, by the provider they need:
#   core/  GL-free claims about the physics and the scene model   -> core_tests
#   gl/    GL layer in the headless context (OSMesa or EGL)       -> gl_tests
#   cli/   the radiosity program and the offscreen demos, run as a user would -> cli_tests
#   window/ a freeglut window under xvfb-run                      -> window_check
find_package(GTest REQUIRED)
include(GoogleTest)

set(RAD_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(RAD_TEST_OUT ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${RAD_TEST_OUT})

add_library(rad_test_support INTERFACE)
target_include_directories(rad_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rad_test_support INTERFACE
  RAD_TEST_DATA="${RAD_TEST_DATA}" RAD_TEST_OUT="${RAD_TEST_OUT}"
  RAD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  RAD_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  RAD_HEADLESS_PROVIDER="${RAD_HEADLESS_PROVIDER}")
target_link_libraries(rad_test_support INTERFACE GTest::gtest GTest::gtest_main)

function(rad_test_suite name dir link)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ${link} rad_test_support)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 300 ENVIRONMENT "RAD_GL_DEBUG=1")
  endif()
endfunction()

rad_test_suite(core_tests core rad_core)
rad_test_suite(gl_tests gl rad_shell_offscreen)
rad_test_suite(cli_tests cli rad_core)
if(TARGET cli_tests)
  add_dependencies(cli_tests radiosity)
endif()

# The window test: a real freeglut window under a virtual X server.
add_executable(window_check window/window_check.cpp)
target_link_libraries(window_check PRIVATE rad_shell_window)
find_program(XVFB_RUN xvfb-run)
add_test(NAME window.opens_and_draws
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/run_under_xvfb.sh $<TARGET_FILE:window_check>
                 ${RAD_TEST_OUT}/window_check.png)
set_tests_properties(window.opens_and_draws PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                     ENVIRONMENT "RAD_GL_DEBUG=1")
add_test(NAME window.no_display_names_the_twin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/no_display.sh $<TARGET_FILE:window_check>)

# Every demo's window: opens under Xvfb, draws a few frames, quits on the scripted `q`
# (--quit-after-frames); skipped with a notice when xvfb-run is missing.
file(GLOB RAD_DEMO_WINDOWS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/demos/[0-9][0-9]_*.cpp)
foreach(src ${RAD_DEMO_WINDOWS})
  get_filename_component(demo ${src} NAME_WE)
  add_test(NAME window.${demo}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/run_under_xvfb.sh $<TARGET_FILE:${demo}>
                   --quit-after-frames 3 --keys h)
  set_tests_properties(window.${demo} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  if(TARGET cli_tests)
    add_dependencies(cli_tests ${demo}-offscreen)
  endif()
endforeach()
# The window manager's view of a demo: UTF-8 title, WM_CLASS, full screen at the screen's size.
add_test(NAME window.names_and_full_screen
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/window_names.sh $<TARGET_FILE:03_hemicube_cells>)
set_tests_properties(window.names_and_full_screen PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# n / p: the next step's program is started and signals its first frame; the window stays till then
add_test(NAME window.handover_keeps_a_frame
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/handover.sh $<TARGET_FILE_DIR:01_form_factor>)
set_tests_properties(window.handover_keeps_a_frame PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
add_test(NAME window.demo_without_display_names_its_twin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window/no_display.sh $<TARGET_FILE:01_form_factor>)
# The reference states are read when the tests are listed: a new line in states.txt rebuilds
# cli_tests so that CTest discovers its test.
set_source_files_properties(cli/demo_reference_test.cpp cli/demo_layout_test.cpp PROPERTIES
  OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/states.txt)

# The native half of the browser tests: run by scripts/web --check after tests/web/check.mjs has
# driven the pages of the web build, not by CTest (it needs that build and chromium).
add_executable(web_compare web/web_compare.cpp)
target_link_libraries(web_compare PRIVATE rad_core rad_test_support nlohmann_json::nlohmann_json)
