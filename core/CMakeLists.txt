# The decimation library: no OpenGL, no windowing; links into any program.
add_library(decimo_core STATIC
  geometry/curve_keys.cpp
  geometry/delaunay_2d.cpp
  geometry/delaunay_3d.cpp
  geometry/lowest_triangle.cpp
  geometry/planar_embedding.cpp
  geometry/predicates.cpp
  geometry/simple_polygon.cpp
  geometry/star_delaunay_2d.cpp
  geometry/surface_distance.cpp
  geometry/triangle_bvh.cpp
  mesh/generate.cpp
  mesh/mesh_check.cpp
  mesh/soup_topology.cpp
  mesh/star.cpp
  mesh/tet_mesh.cpp
  mesh/tet_quality.cpp
  mesh/vertex_attribute.cpp
  io/load_progress.cpp
  io/path_checks.cpp
  io/raw_readers.cpp
  io/surface_io.cpp
  io/text_reader.cpp
  io/volume_io.cpp
  io/vtk_arrays.cpp
  decimate/classify.cpp
  decimate/criteria.cpp
  decimate/decimate_stats.cpp
  decimate/names.cpp
  decimate/feature_edges.cpp
  decimate/guided_distance.cpp
  decimate/loop_fills.cpp
  decimate/polygon_fallback.cpp
  decimate/quadric_error.cpp
  decimate/part_ownership.cpp
  decimate/parts.cpp
  decimate/regions.cpp
  decimate/surface_decimator.cpp
  decimate/surface_removal.cpp
  decimate/surface_rounds.cpp
  decimate/volume_decimator.cpp
  decimate/volume_removal.cpp
  decimate/volume_rounds.cpp
  decimate/volume_scalar_bound.cpp
  decimate/link_flips.cpp
  decimate/volume_flips.cpp
)
target_include_directories(decimo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(decimo_core PRIVATE ${DECIMO_WARNINGS})
target_compile_definitions(decimo_core PUBLIC _USE_MATH_DEFINES)
target_link_libraries(decimo_core PUBLIC OpenMeshCore PRIVATE PkgConfig::GMP nlohmann_json::nlohmann_json TBB::tbb)
