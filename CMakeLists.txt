cmake_minimum_required(VERSION 3.22)
project(lvdot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LVDOT_WERROR "Treat compiler warnings as errors" OFF)
option(LVDOT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(LVDOT_BUILD_TESTS "Build the test suite" ON)
option(LVDOT_BUILD_BENCH "Build the benchmarks" ON)
option(LVDOT_FUZZ "Build the fuzz targets with libFuzzer (clang; cmake/fuzz.cmake)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs dnn videoio)
# imgcodecs and videoio stay out of the core library: lvdot/media/codecs.hpp.
set(LVDOT_OPENCV_CORE_LIBS opencv_core opencv_imgproc opencv_dnn)
set(LVDOT_OPENCV_MEDIA_LIBS opencv_core opencv_imgcodecs opencv_videoio)
find_package(CLI11 REQUIRED)

# Warnings and sanitizers apply to our targets only.
add_library(lvdot_options INTERFACE)
target_compile_options(lvdot_options INTERFACE -Wall -Wextra -Wpedantic)
if(LVDOT_WERROR)
  target_compile_options(lvdot_options INTERFACE -Werror)
endif()
if(LVDOT_SANITIZE)
  target_compile_options(lvdot_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(lvdot_options INTERFACE -fsanitize=address,undefined)
endif()

# The core library: one concept per file under src/, public headers under include/lvdot/.
file(GLOB_RECURSE LVDOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(LVDOT_MEDIA_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/media/opencv_codecs.cpp)
list(REMOVE_ITEM LVDOT_SOURCES ${LVDOT_MEDIA_SOURCE})
add_library(lvdot STATIC ${LVDOT_SOURCES})
target_include_directories(lvdot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lvdot
  PUBLIC Eigen3::Eigen ${LVDOT_OPENCV_CORE_LIBS} ${CMAKE_DL_LIBS}
  PRIVATE lvdot_options yaml-cpp nlohmann_json::nlohmann_json)
target_include_directories(lvdot SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# Where the installed plugin sits, relative to the prefix (lvdot/media/codecs.hpp).
set(LVDOT_MEDIA_INSTALL_DIR lib/lvdot)
target_compile_definitions(lvdot PRIVATE LVDOT_MEDIA_INSTALL_DIR="${LVDOT_MEDIA_INSTALL_DIR}")

# OpenCV's imgcodecs and videoio behind lvdot/media/codecs.hpp, compiled once and used
# twice: linked into the programs that link lvdot_media_codecs, and as the plugin the
# `lvdot` executable loads on its first picture, compressed image or video (beside it in
# the build tree). The plugin takes the objects alone, not lvdot's static library.
add_library(lvdot_media_codecs OBJECT ${LVDOT_MEDIA_SOURCE})
set_target_properties(lvdot_media_codecs PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(lvdot_media_codecs PUBLIC lvdot ${LVDOT_OPENCV_MEDIA_LIBS}
                                         PRIVATE lvdot_options)
add_library(lvdot_media_plugin MODULE $<TARGET_OBJECTS:lvdot_media_codecs>)
set_target_properties(lvdot_media_plugin PROPERTIES OUTPUT_NAME lvdot_media
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(lvdot_media_plugin PRIVATE ${LVDOT_OPENCV_MEDIA_LIBS} lvdot_options)
install(TARGETS lvdot_media_plugin LIBRARY DESTINATION ${LVDOT_MEDIA_INSTALL_DIR})

# The command line shell.
file(GLOB LVDOT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
# `lvdot run` on a bag and `lvdot eval`'s metrics, shared with the Python module (python/):
# library lvdot_run (it needs lvdot_ros, cmake/ros.cmake).
set(LVDOT_RUN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/apps/bag_run.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/apps/bag_accounting.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/apps/eval_json.cpp)
list(REMOVE_ITEM LVDOT_APP_SOURCES ${LVDOT_RUN_SOURCES})
add_library(lvdot_run STATIC ${LVDOT_RUN_SOURCES})
target_include_directories(lvdot_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(lvdot_run PUBLIC lvdot lvdot_ros nlohmann_json::nlohmann_json
                                PRIVATE lvdot_options)
add_executable(lvdot_cli ${LVDOT_APP_SOURCES})
set_target_properties(lvdot_cli PROPERTIES OUTPUT_NAME lvdot)
target_link_libraries(lvdot_cli PRIVATE lvdot lvdot_run lvdot_options CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
add_dependencies(lvdot_cli lvdot_media_plugin)

# The YOLO model ships in models/ and is looked up beside the executable (yolo_detector.hpp):
# <exe dir>/models in the build tree (a link to the source's), <prefix>/share/lvdot/models
# once installed.
if(NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_CURRENT_BINARY_DIR)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/models SYMBOLIC)
endif()
install(TARGETS lvdot_cli RUNTIME DESTINATION bin)
install(DIRECTORY models/ DESTINATION share/lvdot/models)

if(LVDOT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB LVDOT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(lvdot_tests ${LVDOT_TEST_SOURCES})
  target_link_libraries(lvdot_tests PRIVATE lvdot lvdot_media_codecs lvdot_options GTest::gtest
                                            GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(lvdot_tests PRIVATE
    LVDOT_CLI_PATH="$<TARGET_FILE:lvdot_cli>"
    LVDOT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(lvdot_tests lvdot_cli)
  include(GoogleTest)
  gtest_discover_tests(lvdot_tests DISCOVERY_TIMEOUT 60)
  # `cmake --install` into a fresh prefix, and the installed lvdot run from there.
  add_test(NAME installed_tree
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check-install ${CMAKE_BINARY_DIR})
endif()

if(LVDOT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB LVDOT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  add_executable(lvdot_bench ${LVDOT_BENCH_SOURCES})
  target_link_libraries(lvdot_bench PRIVATE lvdot lvdot_media_codecs lvdot_options
                                            benchmark::benchmark)
endif()

# The code follows .clang-format: checked as a test so CI catches drift.
find_program(LVDOT_CLANG_FORMAT clang-format)
if(LVDOT_BUILD_TESTS AND LVDOT_CLANG_FORMAT)
  file(GLOB_RECURSE LVDOT_FORMAT_FILES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp
       ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/python/src/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/python/src/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.hpp)
  add_test(NAME clang_format COMMAND ${LVDOT_CLANG_FORMAT} --dry-run --Werror ${LVDOT_FORMAT_FILES})
endif()

# The ROS1 bag layer under ros/ (ROS1 from Debian is a required dependency).
include(cmake/ros.cmake)
# `lvdot run` and `lvdot sim` read and write bags.
find_package(Threads REQUIRED)
target_link_libraries(lvdot_cli PRIVATE lvdot_ros Threads::Threads)
# The live ROS1 node, its messages and its integration test.
include(cmake/ros_node.cmake)
# The Python module `lvdot` (python/, option LVDOT_PYTHON). Include after cmake/ros.cmake.
include(cmake/python.cmake)
# The fuzz targets and their replay tests.
include(cmake/fuzz.cmake)
