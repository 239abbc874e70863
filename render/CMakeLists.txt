# The OpenGL 3.3 renderer, shared by the window and the OSMesa snapshot. GL is reached only
# through a glad loader generated here from Debian's python3-glad; libGL is never linked.
enable_language(C)
find_package(glm CONFIG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${SYSTEM_PYTHON3} -m glad --quiet --reproducible --api gl:core=3.3 --extensions=
          --out-path ${GLAD_DIR} c
  COMMENT "Generating the glad GL 3.3 core loader")
add_library(decimo_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(decimo_glad SYSTEM PUBLIC ${GLAD_DIR}/include)

file(GLOB SHADER_FILES ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders")

# Captions and the viewer's panels use Debian's DejaVu Sans (fonts-dejavu-core).
find_file(DECIMO_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH
          REQUIRED)

add_library(decimo_render STATIC
  caption_font.cpp
  heat_map.cpp
  plot.cpp
  scene.cpp
  camera.cpp
  framing.cpp
  renderer.cpp
  offscreen.cpp
  volume_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
target_include_directories(decimo_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(decimo_render PRIVATE ${DECIMO_WARNINGS})
target_compile_definitions(decimo_render PRIVATE DECIMO_FONT_PATH="${DECIMO_FONT_FILE}")
# OSMesa's headers only: offscreen.cpp opens the library when a snapshot needs it.
find_library(DECIMO_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
target_include_directories(decimo_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
set_property(SOURCE offscreen.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             DECIMO_OSMESA_LIBRARY="${DECIMO_OSMESA_LIBRARY}")
target_link_libraries(decimo_render PUBLIC decimo_core decimo_glad glm::glm
                      PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
