# Fails when a source crosses the build boundaries that CMakeLists.txt draws:
#  - only the parser (src/parser/) and the grammar's own tests (tests/parser/) include the grammar
#    (grammar/*.hpp) or PEGTL;
#  - no source includes a .cpp file (the REPL and LSP code are libraries that tests, benchmarks
#    and fuzzers link).
# Run as `cmake -DSOURCE_DIR=. -P check_boundaries.cmake`.
file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR}
  ${SOURCE_DIR}/src/*.cpp ${SOURCE_DIR}/src/*.hpp ${SOURCE_DIR}/cli/*.cpp ${SOURCE_DIR}/cli/*.hpp
  ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.hpp ${SOURCE_DIR}/bench/*.cpp ${SOURCE_DIR}/bench/*.hpp
  ${SOURCE_DIR}/fuzz/*.cpp ${SOURCE_DIR}/fuzz/*.hpp ${SOURCE_DIR}/python/*.cpp ${SOURCE_DIR}/python/*.hpp)
set(failed "")
foreach(source IN LISTS sources)
  file(STRINGS ${SOURCE_DIR}/${source} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS includes)
    if(line MATCHES "\\.cpp[\">]")
      list(APPEND failed "${source} includes a .cpp file: ${line}")
    endif()
    if(line MATCHES "(hatp_grammar|hatp_errors)\\.hpp|tao/pegtl" AND NOT source MATCHES "^(src|tests)/parser/")
      list(APPEND failed "${source} includes the grammar or PEGTL outside the parser: ${line}")
    endif()
  endforeach()
endforeach()
if(failed)
  string(REPLACE ";" "\n  " failed "${failed}")
  message(FATAL_ERROR "build boundaries crossed:\n  ${failed}")
endif()
