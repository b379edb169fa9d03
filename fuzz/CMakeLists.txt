# libFuzzer harnesses (docs/fuzzing.md). Configured only with -DHATP_FUZZ=ON and clang: the whole
# library is then compiled with coverage instrumentation and ASan + UBSan (top-level CMakeLists).
set(harnesses fuzz_check fuzz_plan fuzz_lsp fuzz_document)
foreach(name ${harnesses})
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${HATP_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE hatp::hatp)
endforeach()
target_link_libraries(fuzz_lsp PRIVATE hatp_lsp)
target_link_libraries(fuzz_document PRIVATE hatp_lsp)
add_custom_target(fuzzers DEPENDS ${harnesses})
