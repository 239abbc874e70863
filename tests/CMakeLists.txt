find_package(GTest REQUIRED)
include(GoogleTest)

add_library(decimo_test_meshes STATIC test_meshes.cpp)
target_link_libraries(decimo_test_meshes PUBLIC decimo_core)
target_include_directories(decimo_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(decimo_tests
  test_curve_keys.cpp
  test_predicates.cpp
  test_predicate_scales.cpp
  test_classify.cpp
  test_star_delaunay.cpp
  test_lowest_triangle.cpp
  test_polygon_fallback.cpp
  test_planar_decimation.cpp
  test_surface_decimation.cpp
  test_quadric_error.cpp
  test_guided_distance.cpp
  test_huge_pages.cpp
  test_io.cpp
  test_input_defects.cpp
  test_volume.cpp
  test_volume_attributes.cpp
  test_link_flips.cpp
  test_volume_overlap.cpp
  test_planar_embedding.cpp
  test_surface_distance.cpp
  test_parallel_rounds.cpp
  test_vertex_heap.cpp
)
target_compile_options(decimo_tests PRIVATE ${DECIMO_WARNINGS})
target_compile_definitions(decimo_tests PRIVATE DECIMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(decimo_tests PRIVATE decimo_test_meshes PkgConfig::GMP TBB::tbb GTest::gtest_main)
gtest_discover_tests(decimo_tests DISCOVERY_TIMEOUT 60)

# End-to-end: the CLI contract, bad input, exit codes, atomic writes.
add_test(NAME cli.end_to_end COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_end_to_end.sh $<TARGET_FILE:decimo>
                                       ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.refusals COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_refusals.sh $<TARGET_FILE:decimo>
                                  ${PROJECT_SOURCE_DIR}/assets)
add_test(NAME cli.defects COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_defects.sh $<TARGET_FILE:decimo>
                                 ${PROJECT_SOURCE_DIR}/assets)
add_test(NAME cli.bad_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:decimo>
                                    ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)

if(DECIMO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Golden snapshots: `decimo snapshot` headless, compared per pixel with a tolerance.
pkg_check_modules(STB_TESTS REQUIRED IMPORTED_TARGET stb)
add_executable(image_diff image_diff.cpp)
add_executable(image_extent image_extent.cpp)
target_link_libraries(image_extent PRIVATE PkgConfig::STB_TESTS)
target_link_libraries(image_diff PRIVATE PkgConfig::STB_TESTS)
add_test(NAME cli.figures COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_figures.sh $<TARGET_FILE:decimo>
                                   $<TARGET_FILE:image_extent>)

file(STRINGS golden_cases.txt GOLDEN_LINES REGEX "^[a-z]")
foreach(line ${GOLDEN_LINES})
  string(REGEX REPLACE " *\\|.*" "" name "${line}")
  add_test(NAME golden.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.sh $<TARGET_FILE:decimo> $<TARGET_FILE:image_diff>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/golden-out ${name})
endforeach()

# Its own binary: it replaces operator new to count allocations.
add_executable(allocation_tests test_no_allocation.cpp)
target_compile_options(allocation_tests PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(allocation_tests PRIVATE decimo_test_meshes GTest::gtest_main)
gtest_discover_tests(allocation_tests DISCOVERY_TIMEOUT 60)

add_executable(render_tests test_render.cpp)
target_compile_options(render_tests PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(render_tests PRIVATE decimo_render decimo_test_meshes GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE DECIMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# decimo-view under Xvfb (xvfb, xauth and xdotool come from scripts/setup-deps.sh).
foreach(case open_step_undo_save run_then_undo volume_preview region_freeze phase_step_screenshot xdotool_step_button script_error bad_file_keeps_mesh
             volume_run box_region volume_freeze front_only idle_sleeps xdotool_target_count stats_plots framing dark_theme before_after large_file
             parallel_run)
  add_test(NAME gui.${case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gui_test.sh $<TARGET_FILE:decimo-view> $<TARGET_FILE:decimo>
                   $<TARGET_FILE:image_diff> ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(gui.${case} PROPERTIES TIMEOUT 120 LABELS gui)
endforeach()

# Quality meshes need Debian's tetgen; the test exists only where it is installed.
find_program(TETGEN_EXECUTABLE tetgen)
if(TETGEN_EXECUTABLE)
  add_test(NAME volume.quality_meshes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/quality_meshes.sh $<TARGET_FILE:decimo>
                                              ${TETGEN_EXECUTABLE} ${PROJECT_SOURCE_DIR})
endif()

# The same with Debian's gmsh, where it is installed.
find_program(GMSH_EXECUTABLE gmsh)
if(GMSH_EXECUTABLE)
  add_test(NAME volume.gmsh_meshes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_meshes.sh $<TARGET_FILE:decimo>
                                           ${GMSH_EXECUTABLE} ${PROJECT_SOURCE_DIR})
endif()

# The viewer's thread placement during runs (Linux affinity; no window needed).
add_executable(view_tests test_run_affinity.cpp ${PROJECT_SOURCE_DIR}/app/view/run_affinity.cpp)
target_compile_options(view_tests PRIVATE ${DECIMO_WARNINGS})
target_include_directories(view_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/view)
target_link_libraries(view_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60)
