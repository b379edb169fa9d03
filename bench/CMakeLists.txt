# Each bench/*.cpp is one benchmark program printing its figures (bench_scale: the generated
# families of docs/performance.md). bench/reference/ is a Python program, neither built nor run by
# ctest: the reference implementation on the same families (it needs the reference installed).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_compile_options(bench_${name} PRIVATE ${HATP_WARNINGS})
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(bench_${name} PRIVATE hatp::hatp ${HATP_FMT} Threads::Threads)
  target_compile_definitions(bench_${name} PRIVATE HATP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The re-check benchmark measures the language server's own document code.
target_link_libraries(bench_lsp_recheck PRIVATE hatp_lsp)
