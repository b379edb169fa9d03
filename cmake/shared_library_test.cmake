# Proves the shared-library build works for embedders: configures this source tree with
# -DBUILD_SHARED_LIBS=ON in a scratch directory, builds the library and the program, then runs
# install_test.cmake on it (install, find_package(hatp) consumer, run) and checks that what was
# installed is libhatp.so and that the installed program runs with it.
# Run as `cmake -DSOURCE_DIR=… -DWORK_DIR=… [-DLAUNCHER=ccache] [-DBUILD_TYPE=…] [-DWERROR=ON]
# -P shared_library_test.cmake`. With the same compiler flags as the main build (WERROR) and
# ccache ignoring the build directory (CCACHE_NOHASHDIR, as setup.sh sets it), the scratch build
# reuses the main build's objects instead of compiling the library again.
foreach(var SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "shared_library_test.cmake needs -D${var}=…")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE RelWithDebInfo)
endif()
if(NOT WERROR)
  set(WERROR OFF)
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(build "${WORK_DIR}/build")
set(configure_args -S "${SOURCE_DIR}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DBUILD_SHARED_LIBS=ON -DBUILD_TESTING=OFF -DHATP_PYTHON=OFF -DHATP_WERROR=${WERROR})
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_step("configuring the shared-library build" ${CMAKE_COMMAND} ${configure_args})
run_step("building the shared library and the program"
  ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1 ${CMAKE_COMMAND} --build "${build}" --target hatp_cli)
if(NOT EXISTS "${build}/libhatp.so")
  message(FATAL_ERROR "BUILD_SHARED_LIBS=ON did not build libhatp.so")
endif()

run_step("the install test on the shared build" ${CMAKE_COMMAND} -DBUILD_DIR=${build} -DSOURCE_DIR=${SOURCE_DIR}
  -DWORK_DIR=${WORK_DIR}/install -P ${SOURCE_DIR}/cmake/install_test.cmake)
file(GLOB installed_libraries "${WORK_DIR}/install/prefix/lib*/libhatp*")
if(NOT installed_libraries MATCHES "libhatp\\.so" OR installed_libraries MATCHES "libhatp\\.a")
  message(FATAL_ERROR "expected an installed libhatp.so only, found: ${installed_libraries}")
endif()
run_step("the installed program" "${WORK_DIR}/install/prefix/bin/hatp" plan "${SOURCE_DIR}/examples/cooking.hatp"
  --problem scenario_b --format plans)
if(NOT step_output MATCHES "R:COM\\(salt_in_pot=true\\)")
  message(FATAL_ERROR "unexpected output of the installed program:\n${step_output}")
endif()
