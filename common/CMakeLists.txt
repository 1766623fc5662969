# The shared library of the suite, in layers (see docs/DESIGN.md §2):
#   rad_core            pure C++ + GLM, no GL header anywhere
#   rad_gl              needs a current GL context, never creates one, links no GL provider
#   rad_shell_window    freeglut window  (provider: libGL)
#   rad_shell_offscreen the headless context: OSMesa (libOSMesa) or EGL (libOpenGL + libEGL)
# Files are collected by folder so that a new noun is a new file, not a CMake edit.

file(GLOB_RECURSE RAD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
# RayCaster's backend (RAD_RAY_BACKEND): ray_caster.cpp (Embree) or ray_caster_bvh.cpp, not both.
if(RAD_RAY_BACKEND STREQUAL "bvh")
  list(REMOVE_ITEM RAD_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/geometry/ray_caster.cpp)
else()
  list(REMOVE_ITEM RAD_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/geometry/ray_caster_bvh.cpp)
endif()
add_library(rad_core STATIC ${RAD_CORE_SOURCES})
target_include_directories(rad_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rad_core PUBLIC rad_options glm::glm Threads::Threads
                               PRIVATE PkgConfig::STB $<$<STREQUAL:${RAD_RAY_BACKEND},embree>:embree>)
target_compile_definitions(rad_core PUBLIC GLM_FORCE_CXX17)

file(GLOB RAD_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
add_library(rad_gl STATIC ${RAD_GL_SOURCES})
# Only the headers of OpenGL: the symbols are resolved by the provider each program links.
target_include_directories(rad_gl PUBLIC ${OPENGL_INCLUDE_DIR})
target_link_libraries(rad_gl PUBLIC rad_core PRIVATE PkgConfig::STB)
target_compile_definitions(rad_gl PUBLIC GL_GLEXT_PROTOTYPES
                                  PRIVATE RAD_FONT_FILE="${RAD_FONT_FILE}"
                                          RAD_FONT_FILE_BOLD="${RAD_FONT_FILE_BOLD}")

file(GLOB RAD_SHELL_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shell/common/*.cpp)
# The web shell (web/web.cmake): the browser page's loop, keys, mouse and touch over WebGL2.
if(EMSCRIPTEN)
  file(GLOB RAD_SHELL_WEB CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shell/web/*.cpp)
  add_library(rad_shell_web STATIC ${RAD_SHELL_COMMON} ${RAD_SHELL_WEB})
  target_link_libraries(rad_shell_web PUBLIC rad_gl PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(rad_shell_web PUBLIC RAD_SHELL_WEB=1)
  return()
endif()
file(GLOB RAD_SHELL_WINDOW CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shell/window/*.cpp)
file(GLOB RAD_SHELL_OFFSCREEN CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shell/offscreen/*.cpp)
file(GLOB RAD_SHELL_EGL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shell/egl/*.cpp)

add_library(rad_shell_window STATIC ${RAD_SHELL_COMMON} ${RAD_SHELL_WINDOW})
find_package(X11 REQUIRED) # the window's UTF-8 title and WM_CLASS (shell/window/window_context.cpp)
target_link_libraries(rad_shell_window PUBLIC rad_gl GLUT::GLUT OpenGL::GL X11::X11)
target_compile_definitions(rad_shell_window PUBLIC RAD_SHELL_WINDOW=1)

# The headless provider defines makeHeadlessContext (shell/common/headless.h) once; the offscreen
# runner (run_offscreen.cpp) only asks for it. One provider per build (RAD_HEADLESS): OSMesa's
# context file, or EGL's in place of it, never both in one program.
if(RAD_HEADLESS_PROVIDER STREQUAL "osmesa")
  add_library(rad_shell_offscreen STATIC ${RAD_SHELL_COMMON} ${RAD_SHELL_OFFSCREEN})
  target_link_libraries(rad_shell_offscreen PUBLIC rad_gl PkgConfig::OSMESA)
  # The command line's: the same provider, libOSMesa (and LLVM under it) opened with dlopen when
  # the first context is made, so that a command drawing nothing never loads it (its gl* calls
  # bind lazily, through the PLT, once it is open: -z lazy, and LD_BIND_NOW must not be set).
  # tools/CMakeLists.txt.
  add_library(rad_shell_offscreen_lazy STATIC ${RAD_SHELL_COMMON} ${RAD_SHELL_OFFSCREEN})
  target_include_directories(rad_shell_offscreen_lazy PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(rad_shell_offscreen_lazy PUBLIC rad_gl ${CMAKE_DL_LIBS})
  target_link_options(rad_shell_offscreen_lazy INTERFACE
                      LINKER:--unresolved-symbols=ignore-in-object-files LINKER:-z,lazy
                      LINKER:--dynamic-list=${CMAKE_CURRENT_SOURCE_DIR}/shell/offscreen/osmesa_symbols.list)
  set(RAD_OSMESA_SONAME ${pkgcfg_lib_OSMESA_OSMesa})
  if(IS_SYMLINK ${RAD_OSMESA_SONAME}) # libOSMesa.so -> libOSMesa.so.8, the name to open
    file(READ_SYMLINK ${RAD_OSMESA_SONAME} RAD_OSMESA_SONAME)
  endif()
  get_filename_component(RAD_OSMESA_SONAME ${RAD_OSMESA_SONAME} NAME)
  target_compile_definitions(rad_shell_offscreen_lazy PUBLIC RAD_SHELL_OFFSCREEN=1
                             PRIVATE RAD_OSMESA_DLOPEN="${RAD_OSMESA_SONAME}")
else()
  add_library(rad_shell_offscreen STATIC ${RAD_SHELL_COMMON}
                                         ${CMAKE_CURRENT_SOURCE_DIR}/shell/offscreen/run_offscreen.cpp
                                         ${RAD_SHELL_EGL})
  target_link_libraries(rad_shell_offscreen PUBLIC rad_gl OpenGL::OpenGL OpenGL::EGL)
endif()
target_compile_definitions(rad_shell_offscreen PUBLIC RAD_SHELL_OFFSCREEN=1)

# rad_add_program(NAME SOURCES...): the window program NAME and its offscreen twin NAME-offscreen,
# built from the same sources, each linked with exactly one GL provider.
function(rad_add_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rad_shell_window)
  add_executable(${name}-offscreen ${ARGN})
  target_link_libraries(${name}-offscreen PRIVATE rad_shell_offscreen)
endfunction()
