add_executable(decimo
  decimo_main.cpp
  cli_common.cpp
  cmd_decimate.cpp
  cmd_check.cpp
  cmd_generate.cpp
  cmd_info.cpp
  cmd_snapshot.cpp
)
target_compile_options(decimo PRIVATE ${DECIMO_WARNINGS})
target_link_libraries(decimo PRIVATE decimo_core decimo_render CLI11::CLI11 nlohmann_json::nlohmann_json)
