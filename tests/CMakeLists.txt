find_package(Catch2 2 REQUIRED)
include(Catch)

# One test program per stage (tests/<stage>/*.cpp), linked against the whole library.
function(hatp_test_program name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_compile_options(test_${name} PRIVATE ${HATP_WARNINGS})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE hatp::hatp ${HATP_FMT} nlohmann_json::nlohmann_json Catch2::Catch2WithMain Threads::Threads)
  target_compile_definitions(test_${name} PRIVATE
    HATP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HATP_BINARY="$<TARGET_FILE:hatp_cli>")
  add_dependencies(test_${name} hatp_cli)
  catch_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TEST_PREFIX "${name}: ")
  set_property(GLOBAL APPEND PROPERTY hatp_test_programs "$<TARGET_FILE:test_${name}>")
endfunction()
foreach(group parser semantics planner sweep cli repl lsp differential)
  hatp_test_program(${group})
endforeach()
# The server's protocol logic is tested in-process as well as through the program.
target_link_libraries(test_lsp PRIVATE hatp_lsp)
# The REPL's session is tested in-process as well as through the program.
target_link_libraries(test_repl PRIVATE hatp_repl)
# The program loads libedit only when the REPL starts on a terminal (cli/repl_terminal.cpp); a
# library by its name that is not libedit makes it fall back to plain lines.
if(LIBEDIT_FOUND)
  add_library(test_not_libedit SHARED ${CMAKE_CURRENT_SOURCE_DIR}/repl/not_libedit/not_libedit.cpp)
  set_target_properties(test_not_libedit PROPERTIES OUTPUT_NAME edit SOVERSION 2
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/not_libedit)
  target_compile_definitions(test_repl PRIVATE HATP_NOT_LIBEDIT_DIR="$<TARGET_FILE_DIR:test_not_libedit>")
  add_dependencies(test_repl test_not_libedit)
endif()
# The grammar's own tests (grammar_test.cpp, the error-table coverage) read grammar/ with PEGTL;
# every other test goes through the parser's API.
target_include_directories(test_parser PRIVATE ${PROJECT_SOURCE_DIR}/grammar)
target_link_libraries(test_parser PRIVATE taocpp::pegtl)

# The JSON outputs of `plan` and `sweep` on the examples validate against docs/schema/.
if(NOT Python_EXECUTABLE)
  find_program(Python_EXECUTABLE NAMES python3)
endif()
add_test(NAME "schema: plan and sweep JSON outputs validate against docs/schema"
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/schema/validate_outputs.py $<TARGET_FILE:hatp_cli>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every test name must reach ctest intact (see the script for how it can fail silently).
get_property(test_programs GLOBAL PROPERTY hatp_test_programs)
string(REPLACE ";" "|" test_programs "${test_programs}")
add_test(NAME "tests: every test name survives ctest"
  COMMAND ${CMAKE_COMMAND} -DPROGRAMS=${test_programs} -P ${PROJECT_SOURCE_DIR}/cmake/check_test_names.cmake)

# Only the parser sees the grammar and PEGTL, and no source includes a .cpp file.
add_test(NAME "build: only the parser includes the grammar and PEGTL, no source includes a .cpp"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_boundaries.cmake)

# The installed package: `cmake --install` and a separate project using find_package(hatp).
add_test(NAME "install: find_package(hatp) consumer"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test -DSANITIZE=${HATP_SANITIZE}
    -P ${PROJECT_SOURCE_DIR}/cmake/install_test.cmake)

# The shared-library build (-DBUILD_SHARED_LIBS=ON), built from scratch beside this one and
# installed. Not under the sanitizers (the plain run covers it), nor when this build is shared.
if(NOT HATP_SANITIZE AND NOT BUILD_SHARED_LIBS)
  add_test(NAME "install: shared library (BUILD_SHARED_LIBS=ON)"
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/shared-library-test
      -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DWERROR=${HATP_WERROR}
      -P ${PROJECT_SOURCE_DIR}/cmake/shared_library_test.cmake)
endif()

# The files in .clang-format-scope obey .clang-format (where clang-format is installed).
find_program(HATP_CLANG_FORMAT NAMES clang-format clang-format-14)
if(HATP_CLANG_FORMAT)
  add_test(NAME "format: files in .clang-format-scope obey .clang-format"
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${HATP_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
endif()
