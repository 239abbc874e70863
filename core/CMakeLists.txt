# The decimation library: no OpenGL, no windowing; links into any program.
add_library(decimo_core STATIC
  predicates.cpp
  delaunay_2d.cpp
  classify.cpp
  polygon_fallback.cpp
  names.cpp
  star.cpp
  criteria.cpp
  surface_removal.cpp
  raw_readers.cpp
  surface_io.cpp
  planar_embedding.cpp
  regions.cpp
  decimate_stats.cpp
  surface_decimator.cpp
  generate.cpp
  mesh_check.cpp
  text_reader.cpp
  delaunay_3d.cpp
  tet_mesh.cpp
  volume_removal.cpp
  volume_decimator.cpp
  volume_io.cpp
)
target_include_directories(decimo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(decimo_core PRIVATE ${DECIMO_WARNINGS})
target_compile_definitions(decimo_core PUBLIC _USE_MATH_DEFINES)
target_link_libraries(decimo_core PUBLIC OpenMeshCore PRIVATE PkgConfig::GMP nlohmann_json::nlohmann_json)
