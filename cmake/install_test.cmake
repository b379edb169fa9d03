# Proves the installed package works: installs the build tree into a scratch prefix, configures
# and builds tests/install_consumer against it with find_package(hatp), and runs the result.
# Run as `cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… [-DSANITIZE=ON] -P install_test.cmake`.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake needs -D${var}=…")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

set(consumer_args -S "${SOURCE_DIR}/tests/install_consumer" -B "${WORK_DIR}/consumer" -G Ninja
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=RelWithDebInfo)
if(SANITIZE)
  # The library was built with sanitizers; its consumer must link their runtimes too.
  list(APPEND consumer_args "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run_step("configuring the consumer" ${CMAKE_COMMAND} ${consumer_args})
run_step("building the consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
run_step("running the consumer" "${WORK_DIR}/consumer/consumer")
if(NOT step_output MATCHES ": solved\n" OR NOT step_output MATCHES "R:move\\(there\\)")
  message(FATAL_ERROR "unexpected consumer output:\n${step_output}")
endif()
message(STATUS "consumer output:\n${step_output}")
if(NOT EXISTS "${prefix}/bin/hatp")
  message(FATAL_ERROR "the hatp program was not installed")
endif()
