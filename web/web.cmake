# The web build: the course in a browser (preset `web`, emscripten's toolchain, WebGL2). It makes
# one static folder, <build>/site, that can be published as it is: an index page (the course's
# table), one page per step (NN_name.html), the course text (course.html, from docs/COURSE.md)
# and one module for all of them (course.js, course.wasm, course.data with the overlay fonts):
# every demos/NN_name.cpp, unchanged, registers its step in the module (shell/common/demo.h), so
# n / p switch steps inside the page and the folder holds one copy of the library, not thirteen.
# Included by the top-level CMakeLists.txt in place of the native build (no tools, tests or
# benchmarks here: the browser tests drive these pages from the native build, scripts/web).

# Ray casting: Embree does not build for WebAssembly; the suite's own BVH stands in
# (core/geometry/ray_caster.h).
set(RAD_RAY_BACKEND bvh)

# The header-only libraries come from Debian's packages as on the desktop, seen through a folder
# of links so that emscripten's compiler never sees the rest of /usr/include (glibc's headers).
set(RAD_DEBIAN_HEADERS ${CMAKE_BINARY_DIR}/debian-headers)
file(MAKE_DIRECTORY ${RAD_DEBIAN_HEADERS})
foreach(pair "glm:libglm-dev" "stb:libstb-dev" "nlohmann:nlohmann-json3-dev")
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 dir)
  list(GET pair 1 package)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} not found: install Debian's ${package}")
  endif()
  if(NOT EXISTS ${RAD_DEBIAN_HEADERS}/${dir})
    file(CREATE_LINK /usr/include/${dir} ${RAD_DEBIAN_HEADERS}/${dir} SYMBOLIC)
  endif()
endforeach()
add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${RAD_DEBIAN_HEADERS})
add_library(PkgConfig::STB INTERFACE IMPORTED)
target_include_directories(PkgConfig::STB SYSTEM INTERFACE ${RAD_DEBIAN_HEADERS}/stb)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${RAD_DEBIAN_HEADERS})
# One thread (docs/DESIGN.md, "The web shell"): parallelFor runs its loop in place.
add_library(Threads::Threads INTERFACE IMPORTED)

set(RAD_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "Overlay font")
set(RAD_FONT_FILE_BOLD "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf" CACHE FILEPATH "Overlay bold font")
foreach(font ${RAD_FONT_FILE} ${RAD_FONT_FILE_BOLD})
  if(NOT EXISTS ${font})
    message(FATAL_ERROR "${font} not found: install Debian's fonts-dejavu-core")
  endif()
endforeach()

# The library's errors are exceptions (InputError, GlContextError): catching them is on.
target_compile_options(rad_options INTERFACE -fexceptions)
target_link_options(rad_options INTERFACE -fexceptions)

add_subdirectory(common)

set(RAD_SITE ${CMAKE_BINARY_DIR}/site)
file(GLOB RAD_DEMO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/[0-9][0-9]_*.cpp)
add_executable(course ${RAD_DEMO_SOURCES} ${PROJECT_SOURCE_DIR}/web/stb_implementation.c)
target_link_libraries(course PRIVATE rad_shell_web PkgConfig::STB)
set_target_properties(course PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RAD_SITE} SUFFIX ".js")
target_link_options(course PRIVATE
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=67108864
  -sENVIRONMENT=web -sFORCE_FILESYSTEM=1
  "-sEXPORTED_FUNCTIONS=['_main','_rad_web_state','_rad_web_open','_rad_web_capture']"
  "-sEXPORTED_RUNTIME_METHODS=['ccall','FS','UTF8ToString']"
  "SHELL:--preload-file ${RAD_FONT_FILE}@${RAD_FONT_FILE}"
  "SHELL:--preload-file ${RAD_FONT_FILE_BOLD}@${RAD_FONT_FILE_BOLD}")

# The pages: one per step from one template, the index, the shared script and style.
foreach(src ${RAD_DEMO_SOURCES})
  get_filename_component(RAD_PROGRAM ${src} NAME_WE)
  string(SUBSTRING ${RAD_PROGRAM} 0 2 RAD_STEP)
  math(EXPR RAD_STEP "${RAD_STEP}") # "01" -> 1
  configure_file(${PROJECT_SOURCE_DIR}/web/step.html.in ${RAD_SITE}/${RAD_PROGRAM}.html @ONLY)
endforeach()
foreach(file index.html page.js page.css)
  configure_file(${PROJECT_SOURCE_DIR}/web/${file} ${RAD_SITE}/${file} COPYONLY)
endforeach()
# The course's text as a page, with an anchor per step (web/markdown.py, the suite's own).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_command(OUTPUT ${RAD_SITE}/course.html
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/web/markdown.py
          ${PROJECT_SOURCE_DIR}/docs/COURSE.md ${RAD_SITE}/course.html
  DEPENDS ${PROJECT_SOURCE_DIR}/web/markdown.py ${PROJECT_SOURCE_DIR}/docs/COURSE.md
  COMMENT "course.html from docs/COURSE.md")
add_custom_target(course_text ALL DEPENDS ${RAD_SITE}/course.html)
