# Benchmarks: built with the project, run by hand (or `ctest -L bench`), never timed in tests.
add_executable(bench_decimation bench_decimation.cpp)
target_compile_options(bench_decimation PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(bench_decimation PRIVATE decimo_test_meshes)
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_compile_definitions(bench_decimation PRIVATE DECIMO_HAVE_CGAL)
  target_link_libraries(bench_decimation PRIVATE CGAL::CGAL)
  message(STATUS "bench: CGAL found, comparing with Delaunay_triangulation_2::remove")
endif()
# A smoke run so the benchmark cannot rot; it checks nothing about speed.
add_test(NAME bench.smoke COMMAND bench_decimation --quick)
set_tests_properties(bench.smoke PROPERTIES LABELS bench)

add_executable(bench_render bench_render.cpp)
target_compile_options(bench_render PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(bench_render PRIVATE decimo_render decimo_test_meshes)
