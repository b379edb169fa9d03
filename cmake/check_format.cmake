# Fails when a file listed in .clang-format-scope does not obey .clang-format.
#   cmake -DCLANG_FORMAT=clang-format -DSOURCE_DIR=. -P cmake/check_format.cmake
file(STRINGS ${SOURCE_DIR}/.clang-format-scope lines)
set(failed "")
foreach(line IN LISTS lines)
  if(line STREQUAL "" OR line MATCHES "^#")
    continue()
  endif()
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${SOURCE_DIR}/${line}
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(APPEND failed ${line})
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "not formatted by .clang-format: ${failed} (run clang-format -i on them)")
endif()
