# The Python package `hatp`: the extension module hatp._hatp (pybind11, linked with the static
# hatp::hatp, so it needs no libhatp.so at run time) and the package's Python files, laid out in
# ${PROJECT_BINARY_DIR}/python/hatp so that PYTHONPATH=build/python imports the freshly built
# package. `cmake --install … --component python` copies that package into Python's site
# directory (scripts/setup.sh does it), so that `python3 -c "import hatp"` works anywhere.
set(package_dir ${PROJECT_BINARY_DIR}/python/hatp)

pybind11_add_module(hatp_python MODULE NO_EXTRAS
  hatp_module.cpp bind_policy.cpp bind_domain.cpp bind_stepper.cpp convert.cpp)
set_target_properties(hatp_python PROPERTIES OUTPUT_NAME _hatp LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_compile_options(hatp_python PRIVATE ${HATP_WARNINGS})
target_include_directories(hatp_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hatp_python PRIVATE hatp::hatp)
if(BUILD_SHARED_LIBS)
  set_target_properties(hatp_python PROPERTIES INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
endif()

set(python_files __init__.py __init__.pyi py.typed _distributed.py)
set(copied)
foreach(file ${python_files})
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hatp/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hatp/${file})
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(hatp_python_files ALL DEPENDS ${copied})
add_dependencies(hatp_python hatp_python_files)

# Where `import hatp` finds it after installation: the interpreter's own platform site directory
# (on Debian /usr/local/lib/python3.X/dist-packages), unless HATP_PYTHON_INSTALL_DIR says otherwise.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HATP_PYTHON_INSTALL_DIR "${python_site}" CACHE PATH "Where the Python package hatp is installed")
install(TARGETS hatp_python LIBRARY DESTINATION ${HATP_PYTHON_INSTALL_DIR}/hatp COMPONENT python EXCLUDE_FROM_ALL)
foreach(file ${python_files})
  install(FILES hatp/${file} DESTINATION ${HATP_PYTHON_INSTALL_DIR}/hatp COMPONENT python EXCLUDE_FROM_ALL)
endforeach()
