# The Python package `dualeye`: the compiled module _dualeye (pybind11) and the pure-Python files around it,
# laid out in <build>/python/dualeye so that PYTHONPATH=<build>/python finds it. docs/python.md.
#
# The interpreter the module is built for, and the tests run with: -DPython3_EXECUTABLE=... when given, else the
# first python3 on PATH that imports numpy. Debian's python3-numpy and python3-pytest go into the system's
# interpreter, and a pyenv shim or virtualenv ahead of it on PATH (as on the development machines) usually lacks them.
if(NOT Python3_EXECUTABLE)
  string(REPLACE ":" ";" path_folders "$ENV{PATH}")
  foreach(folder IN LISTS path_folders)
    if(EXISTS ${folder}/python3)
      execute_process(COMMAND ${folder}/python3 -c "import numpy" RESULT_VARIABLE import_failed
                      OUTPUT_QUIET ERROR_QUIET)
      if(import_failed EQUAL 0)
        set(Python3_EXECUTABLE ${folder}/python3 CACHE FILEPATH "the Python the module is built for")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

file(GLOB DUALEYE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation, which pybind11 adds by default: the engine's objects are built without
# it for the binary too, and re-optimising them all at link time took over two minutes on two cores.
pybind11_add_module(_dualeye NO_EXTRAS ${DUALEYE_PYTHON_SOURCES})
# The static layers go into the module itself: it needs no libdualeye.so beside it.
target_link_libraries(_dualeye PRIVATE dualeye_files dualeye_io dualeye_dock)
set(DUALEYE_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/dualeye)
set_target_properties(_dualeye PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DUALEYE_PYTHON_PACKAGE_DIR})

set(DUALEYE_PYTHON_FILES __init__.py __main__.py)
foreach(file IN LISTS DUALEYE_PYTHON_FILES)
  configure_file(dualeye/${file} ${DUALEYE_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

set(DUALEYE_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where `cmake --install` puts the Python package dualeye, relative to the prefix")
install(TARGETS _dualeye LIBRARY DESTINATION ${DUALEYE_PYTHON_INSTALL_DIR}/dualeye)
list(TRANSFORM DUALEYE_PYTHON_FILES PREPEND dualeye/)
install(FILES ${DUALEYE_PYTHON_FILES} DESTINATION ${DUALEYE_PYTHON_INSTALL_DIR}/dualeye)

# One ctest test per test file (python_test_tracker, ...), so a failing area is visible by name; they need the
# binary (its --version, render and dock are the truth the module is compared with). The rendered sequence
# several files track is rendered once, by a fixture test, rather than by each file's session.
if(DUALEYE_BUILD_TESTS)
  math(EXPR timeout "120 * ${DUALEYE_TEST_TIMEOUT_FACTOR}")
  set(sequence ${CMAKE_CURRENT_BINARY_DIR}/test-sequence)
  add_test(NAME python_render_sequence COMMAND dualeye render --scenario pool --frames 10 --out ${sequence})
  set_tests_properties(python_render_sequence PROPERTIES LABELS python FIXTURES_SETUP python_sequence)
  file(GLOB DUALEYE_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  set(python_test_environment PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} DUALEYE_BINARY=$<TARGET_FILE:dualeye>
                              DUALEYE_PYTHON_SEQUENCE=${sequence}
                              DUALEYE_PYTHON_EXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples)
  foreach(test_file IN LISTS DUALEYE_PYTHON_TESTS)
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT ${timeout} FIXTURES_REQUIRED python_sequence
      ENVIRONMENT "${python_test_environment}")
  endforeach()
endif()
