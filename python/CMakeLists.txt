# The Python package `ancat` (issue #8): the pybind11 extension ancat._ancat, built against Debian's
# /usr/bin/python3, and the pure-Python modules (API, plots, report), assembled in
# ${PROJECT_BINARY_DIR}/python/ancat so that PYTHONPATH=<build>/python makes `import ancat` work.
set(Python3_EXECUTABLE /usr/bin/python3)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(ANCAT_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/ancat)
pybind11_add_module(ancat_python_extension MODULE src/ancat_module.cpp src/run_binding.cpp src/static_binding.cpp)
set_target_properties(ancat_python_extension PROPERTIES OUTPUT_NAME _ancat LIBRARY_OUTPUT_DIRECTORY ${ANCAT_PYTHON_PACKAGE})
target_link_libraries(ancat_python_extension PRIVATE ancat_cli ancat::io ancat::campaign ancat::damping)

file(GLOB ANCAT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ancat/*.py)
foreach(source ${ANCAT_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${ANCAT_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# pytest suite (API, errors, plots, the report rendered by headless Chromium).
add_test(NAME python.pytest
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python ANCAT=$<TARGET_FILE:ancat>
                 ANCAT_SOURCE_DIR=${PROJECT_SOURCE_DIR} MPLBACKEND=Agg
                 /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python.pytest PROPERTIES LABELS integration TIMEOUT 900 COST 40)
