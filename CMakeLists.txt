cmake_minimum_required(VERSION 3.20)
project(hatp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HATP_WERROR "Treat warnings as errors" OFF)
option(HATP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer harnesses (fuzz/, docs/fuzzing.md): needs clang; everything is then built with the
# fuzzer's coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer.
option(HATP_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
# BUILD_SHARED_LIBS=ON builds hatp::hatp as a shared library (for embedders who want one); the
# default is a static library.
option(BUILD_SHARED_LIBS "Build hatp::hatp as a shared library" OFF)

include(CTest)
include(GNUInstallDirs)

find_package(pegtl 3.2 REQUIRED)
find_package(fmt 9 REQUIRED)
# fmt is used header-only, by the library and everything built with it: Debian ships no static
# libfmt, and a shared library fewer to load makes the program start faster (docs/performance.md);
# an installed static libhatp.a then needs no libfmt either. The sanitizer and fuzzing builds are
# only for testing: they link the compiled libfmt, which halves their compile time (each source
# would otherwise compile and instrument fmt's implementation again).
if(HATP_SANITIZE OR HATP_FUZZ)
  set(HATP_FMT fmt::fmt)
else()
  set(HATP_FMT fmt::fmt-header-only)
endif()
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# libedit gives the REPL line editing, history and completion on a terminal; without it (or with
# -DHATP_LIBEDIT=OFF) the REPL reads plain lines there too. The build needs its headers only: the
# REPL loads the library (libedit.so.2) when it starts on a terminal.
option(HATP_LIBEDIT "Line editing in the REPL with libedit, when it is installed" ON)
if(HATP_LIBEDIT)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(LIBEDIT QUIET libedit)
  endif()
  if(NOT LIBEDIT_FOUND)
    message(STATUS "libedit not found: the REPL reads plain lines (apt-get install libedit-dev for line editing)")
  endif()
endif()
find_package(Threads REQUIRED)

# The Python module `hatp` (python/), on by default when pybind11 is installed. It is built for
# the system's Python 3 (Debian's /usr/bin/python3 when present, not whatever python3 comes first
# on PATH); pass -DPython_EXECUTABLE=… to choose another. A sanitizer build leaves it out: an
# ASan-instrumented extension can only be loaded with the sanitizer runtime preloaded.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the hatp module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
set(hatp_python_default OFF)
if(pybind11_FOUND AND NOT HATP_SANITIZE)
  set(hatp_python_default ON)
endif()
option(HATP_PYTHON "Build the Python module hatp (needs pybind11)" ${hatp_python_default})

set(HATP_WARNINGS -Wall -Wextra -Wpedantic)
if(HATP_WERROR)
  list(APPEND HATP_WARNINGS -Werror)
endif()
if(HATP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HATP_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HATP_SANITIZE)
  # GCC 12's flow analysis misreads sanitizer-instrumented std::function/std::regex internals
  # (false -Wmaybe-uninitialized in libstdc++ headers); the plain build still checks for it.
  list(APPEND HATP_WARNINGS -Wno-maybe-uninitialized)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # -O1 and line tables only (-g1, enough for the sanitizers' stack traces): the instrumented
  # build compiles in half the time of -O2 -g, and its tests run about as fast.
  add_compile_options(-O1 -g1)
endif()

# One object library per pipeline stage, so a stage and its tests build without the others.
# Only the parser sees grammar/ and PEGTL (below the loop): the other stages work on the AST and
# the IR.
function(hatp_stage name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_library(hatp_${name} OBJECT ${sources})
  target_include_directories(hatp_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(hatp_${name} PRIVATE ${HATP_WARNINGS})
  target_compile_definitions(hatp_${name} PRIVATE HATP_VERSION="${PROJECT_VERSION}")
  set_target_properties(hatp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(hatp_${name} PRIVATE ${HATP_FMT})
endfunction()
add_library(hatp)
add_library(hatp::hatp ALIAS hatp)
foreach(stage common parser semantics planner api)
  hatp_stage(${stage})
  if(TARGET hatp_${stage})
    target_sources(hatp PRIVATE $<TARGET_OBJECTS:hatp_${stage}>)
  endif()
endforeach()
# What each stage uses beyond fmt: the parser alone reads grammar/ with PEGTL; JSON is written by
# the diagnostics renderer, the planner's JSON output and the sweeps; only the sweeps run threads.
target_include_directories(hatp_parser PRIVATE ${PROJECT_SOURCE_DIR}/grammar)
target_link_libraries(hatp_parser PRIVATE taocpp::pegtl)
target_link_libraries(hatp_common PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(hatp_planner PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(hatp_api PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(hatp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(hatp PRIVATE ${HATP_FMT} Threads::Threads)
target_compile_features(hatp PUBLIC cxx_std_20)

# The language server's protocol logic (cli/lsp_*.cpp): an internal library, so that the program,
# the benchmarks and the fuzzers link the same code instead of compiling its sources again. It
# uses the public header, and from src/ only the header-only lexical tables (common/keywords.hpp,
# common/lexical.hpp, common/utf8.hpp) that it shares with the parser.
file(GLOB lsp_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/lsp_*.cpp)
add_library(hatp_lsp STATIC ${lsp_sources})
target_compile_options(hatp_lsp PRIVATE ${HATP_WARNINGS})
target_include_directories(hatp_lsp PUBLIC ${PROJECT_SOURCE_DIR}/cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hatp_lsp PUBLIC hatp::hatp nlohmann_json::nlohmann_json PRIVATE ${HATP_FMT})

# What the subcommands share (cli.cpp) and the REPL's session logic (repl_session.cpp, without
# the libedit terminal): internal libraries, so that tests and benchmarks can drive a session
# in-process by linking them instead of compiling CLI sources again.
add_library(hatp_cli_support STATIC ${PROJECT_SOURCE_DIR}/cli/cli.cpp)
target_compile_options(hatp_cli_support PRIVATE ${HATP_WARNINGS})
target_include_directories(hatp_cli_support PUBLIC ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(hatp_cli_support PUBLIC hatp::hatp CLI11::CLI11 PRIVATE ${HATP_FMT})
add_library(hatp_repl STATIC ${PROJECT_SOURCE_DIR}/cli/repl_session.cpp)
target_compile_options(hatp_repl PRIVATE ${HATP_WARNINGS})
target_link_libraries(hatp_repl PUBLIC hatp_cli_support PRIVATE ${HATP_FMT})

file(GLOB cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/(lsp_[^/]*|cli|repl_session)\\.cpp$")
add_executable(hatp_cli ${cli_sources})
set_target_properties(hatp_cli PROPERTIES OUTPUT_NAME hatp)
target_compile_options(hatp_cli PRIVATE ${HATP_WARNINGS})
target_link_libraries(hatp_cli PRIVATE hatp_repl hatp_cli_support hatp_lsp hatp::hatp CLI11::CLI11 ${HATP_FMT} nlohmann_json::nlohmann_json)
if(LIBEDIT_FOUND)
  # libedit is not linked: the REPL loads it (dlopen) when it starts on a terminal, so that no
  # other command loads it and the libraries it needs (docs/performance.md). Only its headers
  # are used here, and only the terminal front end needs to know (so the other sources do not
  # rebuild).
  set_source_files_properties(${PROJECT_SOURCE_DIR}/cli/repl_terminal.cpp PROPERTIES
    COMPILE_DEFINITIONS HATP_HAVE_LIBEDIT=1 INCLUDE_DIRECTORIES "${LIBEDIT_INCLUDE_DIRS}")
  target_link_libraries(hatp_cli PRIVATE ${CMAKE_DL_LIBS})
endif()
if(NOT BUILD_SHARED_LIBS AND NOT HATP_SANITIZE AND NOT HATP_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # With fmt header-only and a static libhatp, the C++ runtime can be linked into the program:
  # two shared libraries and their relocations fewer at every start (docs/performance.md).
  target_link_options(hatp_cli PRIVATE -static-libstdc++ -static-libgcc)
endif()
if(BUILD_SHARED_LIBS)
  # The installed program finds the installed libhatp.so next to it.
  set_target_properties(hatp_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

if(HATP_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "HATP_PYTHON is ON but pybind11 was not found (apt-get install pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# The benchmarks print figures of the optimised build; the sanitizer build runs only tests.
if(NOT HATP_SANITIZE)
  add_subdirectory(bench)
endif()
if(HATP_FUZZ)
  add_subdirectory(fuzz)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS hatp EXPORT hatpTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS hatp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES src/include/hatp/hatp.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hatp)
install(EXPORT hatpTargets NAMESPACE hatp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hatp)
configure_package_config_file(cmake/hatpConfig.cmake.in ${PROJECT_BINARY_DIR}/hatpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hatp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hatpConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hatpConfig.cmake ${PROJECT_BINARY_DIR}/hatpConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hatp)
