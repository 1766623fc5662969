# The batch command line: radiosity info | formfactors | solve. It renders hemicubes offscreen,
# so it links the OSMesa shell.
file(GLOB RAD_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(radiosity ${RAD_TOOL_SOURCES})
# With OSMesa, the variant that opens it only when a context is made (common/CMakeLists.txt).
if(TARGET rad_shell_offscreen_lazy)
  target_link_libraries(radiosity PRIVATE rad_shell_offscreen_lazy)
else()
  target_link_libraries(radiosity PRIVATE rad_shell_offscreen)
endif()
target_link_libraries(radiosity PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
