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

add_executable(bench_volume bench_volume.cpp)
target_compile_options(bench_volume PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(bench_volume PRIVATE decimo_test_meshes)
if(CGAL_FOUND)
  target_compile_definitions(bench_volume PRIVATE DECIMO_HAVE_CGAL)
  target_link_libraries(bench_volume PRIVATE CGAL::CGAL)
endif()
add_test(NAME bench.volume_smoke COMMAND bench_volume --quick)
set_tests_properties(bench.volume_smoke PROPERTIES LABELS bench)

# decimo-view's runs against the CLI's (needs Xvfb); a one-pair smoke run in the suite.
add_test(NAME bench.viewer_smoke
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench_viewer.sh $<TARGET_FILE:decimo>
                 $<TARGET_FILE:decimo-view> $<TARGET_FILE:bench_decimation> 1 --quick)
set_tests_properties(bench.viewer_smoke PROPERTIES LABELS bench)

add_executable(bench_high_degree bench_high_degree.cpp)
target_compile_options(bench_high_degree PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(bench_high_degree PRIVATE decimo_core)
add_test(NAME bench.high_degree_smoke COMMAND bench_high_degree --quick)
set_tests_properties(bench.high_degree_smoke PROPERTIES LABELS bench)

# meshoptimizer as a surface peer (surface_peers.sh), only where Debian's
# libmeshoptimizer-dev is installed; never needed to build or test.
find_package(meshoptimizer CONFIG QUIET)
if(meshoptimizer_FOUND)
  add_executable(meshopt_peer meshopt_peer.cpp)
  target_compile_options(meshopt_peer PRIVATE ${DECIMO_WARNINGS})
  target_link_libraries(meshopt_peer PRIVATE decimo_core meshoptimizer::meshoptimizer)
  message(STATUS "bench: meshoptimizer found, surface_peers.sh compares with meshopt_simplify")
endif()
