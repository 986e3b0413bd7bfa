# The ROS1 bag layer (ros/): library lvdot_ros and its tests lvdot_ros_tests.
#
# ROS1 comes from Debian (scripts/install-deps). It is found by hand, not with catkin's
# find_package(): the message packages' configs load catkin, which turns BUILD_SHARED_LIBS
# on, calls enable_testing() and defines targets such as `tests`; rosbag_storage's config
# loads ROS 2's pluginlib and ament (which run the pyenv python3 and define `uninstall`).
# What lvdot_ros needs is plain: message headers (header-only), librosbag_storage and
# the serialization libraries, whose pkg-config files work.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LVDOT_ROS_SER IMPORTED_TARGET roscpp_serialization rostime cpp_common roslz4
                  console_bridge)
find_library(LVDOT_ROSBAG_STORAGE rosbag_storage)
find_package(BZip2)
# rosbag/bag.h includes ROS 2 pluginlib and its helpers, installed one folder deeper.
set(LVDOT_ROS_BAG_INCLUDES)
foreach(marker pluginlib/class_loader.hpp class_loader/class_loader.hpp
        ament_index_cpp/get_package_prefix.hpp rcpputils/filesystem_helper.hpp rcutils/types.h)
  string(REGEX REPLACE "/.*" "" sub ${marker})
  find_path(LVDOT_ROS_INC_${sub} ${marker} PATH_SUFFIXES ${sub})
  list(APPEND LVDOT_ROS_BAG_INCLUDES ${LVDOT_ROS_INC_${sub}})
endforeach()
find_path(LVDOT_ROS_MSGS sensor_msgs/PointCloud2.h)
foreach(header nav_msgs/Odometry.h geometry_msgs/PoseStamped.h tf2_msgs/TFMessage.h rosbag/bag.h)
  if(LVDOT_ROS_MSGS AND NOT EXISTS ${LVDOT_ROS_MSGS}/${header})
    set(LVDOT_ROS_MSGS LVDOT_ROS_MSGS-NOTFOUND)
  endif()
endforeach()
foreach(found LVDOT_ROS_SER_FOUND LVDOT_ROSBAG_STORAGE BZIP2_FOUND LVDOT_ROS_MSGS
        LVDOT_ROS_INC_pluginlib LVDOT_ROS_INC_class_loader LVDOT_ROS_INC_ament_index_cpp
        LVDOT_ROS_INC_rcpputils LVDOT_ROS_INC_rcutils)
  if(NOT ${found})
    message(FATAL_ERROR "ROS1 (rosbag, sensor_msgs, nav_msgs, geometry_msgs, tf2_msgs) not "
                        "found (${found}): run scripts/install-deps")
  endif()
endforeach()

# ROS 2 bags (rosbag2 sqlite3, MCAP with zstd or lz4 chunks) are read without ROS 2.
pkg_check_modules(LVDOT_ROS2_LIBS REQUIRED IMPORTED_TARGET sqlite3 libzstd liblz4 zlib)

file(GLOB LVDOT_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros/src/*.cpp)
add_library(lvdot_ros STATIC ${LVDOT_ROS_SOURCES})
target_include_directories(lvdot_ros PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ros/include>)
target_include_directories(lvdot_ros SYSTEM PRIVATE ${LVDOT_ROS_BAG_INCLUDES})
target_include_directories(lvdot_ros SYSTEM PUBLIC ${LVDOT_ROS_MSGS})
target_link_libraries(lvdot_ros
  PUBLIC lvdot PkgConfig::LVDOT_ROS_SER
  PRIVATE lvdot_options ${LVDOT_ROSBAG_STORAGE} BZip2::BZip2 PkgConfig::LVDOT_ROS2_LIBS yaml-cpp)

# The command line reads and writes bags (`lvdot run --bag`, `lvdot sim`).
target_link_libraries(lvdot_cli PRIVATE lvdot_ros)

if(LVDOT_BUILD_BENCH)
  # Reading and decoding bags (`lvdot run`'s prefetch thread).
  add_executable(lvdot_ros_bench ${CMAKE_CURRENT_SOURCE_DIR}/ros/bench/bench_bag_read.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/ros/bench/bench_mcap_read.cpp)
  # It writes compressed ROS1 bags with rosbag directly.
  target_include_directories(lvdot_ros_bench SYSTEM PRIVATE ${LVDOT_ROS_BAG_INCLUDES})
  target_link_libraries(lvdot_ros_bench PRIVATE lvdot_ros lvdot_media_codecs lvdot_options
                                                benchmark::benchmark
                                                ${LVDOT_ROSBAG_STORAGE})
endif()

if(LVDOT_BUILD_TESTS)
  file(GLOB LVDOT_ROS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros/tests/*.cpp)
  add_executable(lvdot_ros_tests ${LVDOT_ROS_TEST_SOURCES})
  # The tests also write odd bags with rosbag directly.
  target_include_directories(lvdot_ros_tests SYSTEM PRIVATE ${LVDOT_ROS_BAG_INCLUDES})
  # White-box tests of the bag parser's parts (chunk merging, memory bound).
  target_include_directories(lvdot_ros_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ros/src)
  target_link_libraries(lvdot_ros_tests PRIVATE lvdot_ros lvdot_media_codecs lvdot_options
                                                ${LVDOT_ROSBAG_STORAGE}
                                                PkgConfig::LVDOT_ROS2_LIBS GTest::gtest
                                                GTest::gtest_main)
  # Some tests run `lvdot run` on bags they write, as a user does.
  target_compile_definitions(lvdot_ros_tests PRIVATE LVDOT_CLI_PATH="$<TARGET_FILE:lvdot_cli>"
                                                     LVDOT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(lvdot_ros_tests lvdot_cli)
  # The MCAP and CDR cross-checks run the official npm implementations (tests/npm) with
  # Node.js; without node the tests fail (scripts/install-deps installs it).
  find_program(LVDOT_NODE node)
  if(NOT LVDOT_NODE)
    set(LVDOT_NODE "")
  endif()
  target_compile_definitions(lvdot_ros_tests PRIVATE LVDOT_NODE_PATH="${LVDOT_NODE}")
  include(GoogleTest)
  gtest_discover_tests(lvdot_ros_tests DISCOVERY_TIMEOUT 60)

  # The format check of CMakeLists.txt covers src/, include/, apps/, tests/, bench/.
  find_program(LVDOT_CLANG_FORMAT clang-format)
  if(LVDOT_CLANG_FORMAT)
    file(GLOB_RECURSE LVDOT_ROS_FORMAT_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros/*.cpp
         ${CMAKE_CURRENT_SOURCE_DIR}/ros/*.hpp)
    add_test(NAME clang_format_ros COMMAND ${LVDOT_CLANG_FORMAT} --dry-run --Werror
                                           ${LVDOT_ROS_FORMAT_FILES})
  endif()
endif()
