file(GLOB RAD_DEMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cpp)
# One window program and one offscreen twin per course step, from the same file.
foreach(src ${RAD_DEMO_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  rad_add_program(${name} ${src})
endforeach()
