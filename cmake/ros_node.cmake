# The live ROS1 node (ros/node/): lvdot_node, its messages (ros/lvdot_msgs/), the unit tests of
# its pure parts (lvdot_node_tests), the integration listener lvdot_listen and the
# integration test. Include after cmake/ros.cmake (it needs lvdot_ros).
#
# No catkin project: the .msg/.srv files go through Debian's gencpp (python3-gencpp,
# ros-message-generation) run with /usr/bin/python3 from add_custom_command, into the build
# tree. roscpp is found with pkg-config, like the rest of ros.cmake.

pkg_check_modules(LVDOT_ROSCPP IMPORTED_TARGET roscpp)
find_program(LVDOT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_file(LVDOT_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(LVDOT_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
find_path(LVDOT_STD_MSGS_DIR Header.msg PATHS /usr/share/std_msgs/msg NO_DEFAULT_PATH)
find_path(LVDOT_GEOMETRY_MSGS_DIR Point.msg PATHS /usr/share/geometry_msgs/msg NO_DEFAULT_PATH)
find_path(LVDOT_VIZ_MSGS visualization_msgs/MarkerArray.h)
find_path(LVDOT_DIAG_MSGS diagnostic_msgs/DiagnosticArray.h)
foreach(found LVDOT_ROSCPP_FOUND LVDOT_SYSTEM_PYTHON LVDOT_GENCPP LVDOT_GENCPP_TEMPLATES
        LVDOT_STD_MSGS_DIR LVDOT_GEOMETRY_MSGS_DIR LVDOT_VIZ_MSGS)
  if(NOT ${found})
    message(FATAL_ERROR "The ROS1 node needs roscpp, gencpp and the std, geometry and "
                        "visualization messages (${found} not found): run scripts/install-deps")
  endif()
endforeach()

# Message generation: one header per .msg, three per .srv (service, request, response).
set(LVDOT_MSGS_SRC ${CMAKE_CURRENT_SOURCE_DIR}/ros/lvdot_msgs)
set(LVDOT_MSGS_GEN ${CMAKE_CURRENT_BINARY_DIR}/ros_gen)
set(LVDOT_MSGS_FLAGS -Ilvdot_msgs:${LVDOT_MSGS_SRC}/msg -Istd_msgs:${LVDOT_STD_MSGS_DIR}
                     -Igeometry_msgs:${LVDOT_GEOMETRY_MSGS_DIR})
set(LVDOT_MSGS_MSG ${LVDOT_MSGS_SRC}/msg/PathPoint.msg ${LVDOT_MSGS_SRC}/msg/Obstacle.msg
                   ${LVDOT_MSGS_SRC}/msg/ObstacleArray.msg)
set(LVDOT_MSGS_HEADERS)
function(lvdot_generate_message file template)
  get_filename_component(name ${file} NAME_WE)
  set(outputs ${LVDOT_MSGS_GEN}/lvdot_msgs/${name}.h)
  if(template STREQUAL "srv.h.template")
    list(APPEND outputs ${LVDOT_MSGS_GEN}/lvdot_msgs/${name}Request.h
         ${LVDOT_MSGS_GEN}/lvdot_msgs/${name}Response.h)
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${LVDOT_SYSTEM_PYTHON} ${LVDOT_GENCPP} ${file} ${LVDOT_MSGS_FLAGS} -p lvdot_msgs
            -o ${LVDOT_MSGS_GEN}/lvdot_msgs -e ${LVDOT_GENCPP_TEMPLATES}
    DEPENDS ${file} ${LVDOT_MSGS_MSG} ${LVDOT_GENCPP} ${LVDOT_GENCPP_TEMPLATES}/${template}
    COMMENT "Generating C++ code from lvdot_msgs/${name}"
    VERBATIM)
  set(LVDOT_MSGS_HEADERS ${LVDOT_MSGS_HEADERS} ${outputs} PARENT_SCOPE)
endfunction()
foreach(msg ${LVDOT_MSGS_MSG})
  lvdot_generate_message(${msg} msg.h.template)
endforeach()
lvdot_generate_message(${LVDOT_MSGS_SRC}/srv/GetDynamicObstacles.srv srv.h.template)
add_custom_target(lvdot_msgs_generate DEPENDS ${LVDOT_MSGS_HEADERS})
add_library(lvdot_msgs INTERFACE)
target_include_directories(lvdot_msgs SYSTEM INTERFACE ${LVDOT_MSGS_GEN} ${LVDOT_VIZ_MSGS}
                           ${LVDOT_DIAG_MSGS})
add_dependencies(lvdot_msgs lvdot_msgs_generate)

# The results as ROS messages (ros/results/): obstacles, markers and the results bag of
# `lvdot run --record`; shared by the node and the command line, no roscpp.
file(GLOB LVDOT_RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros/results/*.cpp)
add_library(lvdot_ros_results STATIC ${LVDOT_RESULTS_SOURCES})
add_dependencies(lvdot_ros_results lvdot_msgs_generate)
target_include_directories(lvdot_ros_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ros/results)
# The CDR field lists and schema texts of the ROS 2 record (cdr_fields.hpp, cdr_msgs.hpp).
target_include_directories(lvdot_ros_results PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ros/src)
target_link_libraries(lvdot_ros_results PUBLIC lvdot_ros lvdot_msgs PRIVATE lvdot_options)
target_link_libraries(lvdot_cli PRIVATE lvdot_ros_results)

# The node's parts (everything in ros/node/ but the main program), shared with the tests
# and the listener.
file(GLOB LVDOT_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros/node/*.cpp)
list(REMOVE_ITEM LVDOT_NODE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ros/node/lvdot_node.cpp)
add_library(lvdot_node_core STATIC ${LVDOT_NODE_SOURCES})
add_dependencies(lvdot_node_core lvdot_msgs_generate)
target_include_directories(lvdot_node_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ros/node)
target_link_libraries(lvdot_node_core PUBLIC lvdot_ros_results PkgConfig::LVDOT_ROSCPP
                                      PRIVATE lvdot_options)

add_executable(lvdot_node ${CMAKE_CURRENT_SOURCE_DIR}/ros/node/lvdot_node.cpp)
target_link_libraries(lvdot_node PRIVATE lvdot_node_core lvdot_media_codecs lvdot_options)

if(LVDOT_BUILD_TESTS)
  file(GLOB LVDOT_NODE_TEST_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/ros/node_tests/*.cpp)
  add_executable(lvdot_node_tests ${LVDOT_NODE_TEST_SOURCES})
  target_link_libraries(lvdot_node_tests PRIVATE lvdot_node_core lvdot_media_codecs lvdot_options
                                                 GTest::gtest
                                                 GTest::gtest_main ${LVDOT_ROSBAG_STORAGE}
                                                 nlohmann_json::nlohmann_json)
  # test_record_bag.cpp runs `lvdot run --record` and reads the bag back with rosbag.
  target_include_directories(lvdot_node_tests SYSTEM PRIVATE ${LVDOT_ROS_BAG_INCLUDES})
  # test_record_mcap.cpp reads the MCAP back with lvdot's reader and the results' CDR.
  target_include_directories(lvdot_node_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ros/src)
  target_compile_definitions(lvdot_node_tests PRIVATE LVDOT_CLI_PATH="$<TARGET_FILE:lvdot_cli>")
  add_dependencies(lvdot_node_tests lvdot_cli)
  gtest_discover_tests(lvdot_node_tests DISCOVERY_TIMEOUT 60)

  add_executable(lvdot_listen ${CMAKE_CURRENT_SOURCE_DIR}/ros/tests_integration/lvdot_listen.cpp)
  target_link_libraries(lvdot_listen PRIVATE lvdot_node_core lvdot_media_codecs lvdot_options)

  # A simulated bag played through roscore into lvdot_node, scored against `lvdot run`.
  add_test(NAME ros_integration
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros/tests_integration/ros_integration.sh
                   $<TARGET_FILE:lvdot_cli> $<TARGET_FILE:lvdot_node> $<TARGET_FILE:lvdot_listen>)
  set_tests_properties(ros_integration PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# roslaunch finds nodes by package: BUILD/ros_pkg/lvdot is a package (package.xml and a link
# to lvdot_node) for ros/launch/lvdot.launch with ROS_PACKAGE_PATH=BUILD/ros_pkg.
set(LVDOT_ROS_PKG ${CMAKE_CURRENT_BINARY_DIR}/ros_pkg/lvdot)
file(WRITE ${LVDOT_ROS_PKG}/package.xml
     "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name>lvdot</name>\n"
     "  <version>${PROJECT_VERSION}</version>\n"
     "  <description>lvdot_node from the build tree</description>\n"
     "  <maintainer email=\"lvdot@example.com\">lvdot</maintainer>\n"
     "  <license>MIT</license>\n</package>\n")
add_custom_command(TARGET lvdot_node POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:lvdot_node>
                           ${LVDOT_ROS_PKG}/lvdot_node
                   VERBATIM)
