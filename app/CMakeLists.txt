add_executable(decimo
  decimo_main.cpp
  cli_common.cpp
  cmd_decimate.cpp
  cmd_distance.cpp
  cmd_check.cpp
  cmd_generate.cpp
  cmd_info.cpp
  cmd_snapshot.cpp
  cmd_figures.cpp
  figure_runs.cpp
)
target_compile_options(decimo PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(decimo PRIVATE decimo_core decimo_render CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)

# decimo-view: GLFW + Dear ImGui (Debian's libimgui.a holds the GLFW and OpenGL3 backends).
find_package(glfw3 3.3 CONFIG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_executable(decimo-view
  view/main.cpp
  view/viewer.cpp
  view/panels.cpp
  view/script.cpp
  view/settings.cpp
  view/orbit_camera.cpp
  view/run_affinity.cpp
)
target_compile_options(decimo-view PRIVATE ${DECIMO_WARNINGS})
target_compile_definitions(decimo-view PRIVATE DECIMO_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/assets/robust-disk-2000.off")
target_link_libraries(decimo-view PRIVATE decimo_render decimo_core glfw PkgConfig::IMGUI CLI11::CLI11 ${CMAKE_DL_LIBS})
