# Writes every shaders/*.{vert,frag} into one C++ file as raw string literals, so the
# binaries never look for shader files at run time. Run by the build (see CMakeLists).
file(GLOB sources "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.frag")
list(SORT sources)
set(out "// Generated from shaders/ by embed_shaders.cmake. Do not edit.\n#include \"shader_sources.hpp\"\nnamespace decimo::render {\n")
foreach(src ${sources})
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" ident ${name})
  file(READ ${src} text)
  string(APPEND out "const char* const shader_${ident} = R\"glsl(${text})glsl\";\n")
endforeach()
string(APPEND out "}\n")
file(WRITE ${OUTPUT} "${out}")
