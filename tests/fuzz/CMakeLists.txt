add_executable(fuzz_readers fuzz_readers.cpp)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address)
target_link_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address)
target_link_libraries(fuzz_readers PRIVATE decimo_core)
