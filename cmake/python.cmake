# The Python module `lvdot` (python/): the C++ extension lvdot._lvdot (pybind11) and the
# pure-Python package around it, assembled in BUILD/python/lvdot so that
# `PYTHONPATH=BUILD/python python3 -c "import lvdot"` works after the build.
#
# Built against Debian's python3 (python3-pybind11, pybind11-dev, python3-numpy), not a
# python3 of another installation earlier on PATH (it lacks numpy). On by default when
# pybind11 is found; scripts/demo builds only the command line, scripts/test everything.
find_program(LVDOT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LVDOT_SYSTEM_PYTHON AND NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${LVDOT_SYSTEM_PYTHON})
endif()
find_package(pybind11 CONFIG QUIET)
option(LVDOT_PYTHON "Build the Python module (pybind11)" ${pybind11_FOUND})
if(NOT LVDOT_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "LVDOT_PYTHON needs pybind11 (pybind11-dev): run scripts/install-deps")
endif()

# A Python extension is a shared object: the static libraries it links are built as
# position-independent code.
set_target_properties(lvdot lvdot_ros lvdot_run PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(LVDOT_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/python/lvdot)
file(GLOB LVDOT_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/src/*.cpp)
# No LTO (NO_EXTRAS): the module is glue; the libraries it links are not LTO objects.
pybind11_add_module(lvdot_python NO_EXTRAS ${LVDOT_PY_SOURCES})
set_target_properties(lvdot_python PROPERTIES OUTPUT_NAME _lvdot LIBRARY_OUTPUT_DIRECTORY
                                                                 ${LVDOT_PY_DIR})
# The config visitor walks the one table of keys (src/io/config_fields.hpp).
target_include_directories(lvdot_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
target_link_libraries(lvdot_python PRIVATE lvdot lvdot_run lvdot_options yaml-cpp
                                           nlohmann_json::nlohmann_json)

# The pure-Python parts beside the extension, copied when they change.
file(GLOB LVDOT_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/lvdot/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/python/lvdot/*.pyi)
set(LVDOT_PY_COPIES)
foreach(file ${LVDOT_PY_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${LVDOT_PY_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${LVDOT_PY_DIR}/${name}
                     DEPENDS ${file} VERBATIM)
  list(APPEND LVDOT_PY_COPIES ${LVDOT_PY_DIR}/${name})
endforeach()
add_custom_target(lvdot_python_files ALL DEPENDS ${LVDOT_PY_COPIES})
add_dependencies(lvdot_python lvdot_python_files)
# The codec plugin beside the module, which loads it on its first picture or compressed
# image (lvdot/media/codecs.hpp): `import lvdot` does not load OpenCV's imgcodecs.
add_dependencies(lvdot_python lvdot_media_plugin)
add_custom_command(TARGET lvdot_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:lvdot_media_plugin>
                           ${LVDOT_PY_DIR}/$<TARGET_FILE_NAME:lvdot_media_plugin> VERBATIM)
# The YOLO model beside the package in the build tree (installed: share/lvdot/models).
file(MAKE_DIRECTORY ${LVDOT_PY_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/models ${LVDOT_PY_DIR}/models SYMBOLIC)

# Installed into <prefix>/lib/python3/dist-packages (Debian's layout) unless set.
set(LVDOT_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package lvdot (relative to the prefix)")
install(TARGETS lvdot_python LIBRARY DESTINATION ${LVDOT_PYTHON_INSTALL_DIR}/lvdot)
install(TARGETS lvdot_media_plugin LIBRARY DESTINATION ${LVDOT_PYTHON_INSTALL_DIR}/lvdot)
install(FILES ${LVDOT_PY_FILES} DESTINATION ${LVDOT_PYTHON_INSTALL_DIR}/lvdot)

if(LVDOT_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${PYTHON_EXECUTABLE} -m unittest discover -s
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/tests -t ${CMAKE_CURRENT_SOURCE_DIR}/python/tests
                   -v)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/python;LVDOT_CLI=$<TARGET_FILE:lvdot_cli>"
    TIMEOUT 600)
endif()
