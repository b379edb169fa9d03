# Fails when a Catch2 test name would not survive ctest registration: catch_discover_tests
# passes the name through a CMake list, so a ';' splits one test into two that run nothing, and
# a name starting with '-' reaches Catch as an option. Either way the test silently "passes".
# Run as `cmake -DPROGRAMS=a|b|c -P check_test_names.cmake`.
string(REPLACE "|" ";" programs "${PROGRAMS}")
set(bad "")
foreach(program IN LISTS programs)
  execute_process(COMMAND "${program}" --list-test-names-only
    OUTPUT_VARIABLE names RESULT_VARIABLE status)
  # Catch2 2.x returns the number of tests listed, so only a crash (no output) is an error.
  if(names STREQUAL "")
    message(FATAL_ERROR "`${program} --list-test-names-only` printed nothing (${status}); is it built?")
  endif()
  # Protect the ';' from CMake's own list splitting before splitting the output into lines.
  string(REPLACE ";" "<semicolon>" names "${names}")
  string(REPLACE "\n" ";" lines "${names}")
  foreach(name IN LISTS lines)
    if(name MATCHES "<semicolon>" OR name MATCHES "^-")
      string(REPLACE "<semicolon>" ";" name "${name}")
      get_filename_component(program_name "${program}" NAME)
      string(APPEND bad "\n  ${program_name}: ${name}")
    endif()
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "rename these tests (no ';', no leading '-'):${bad}")
endif()
