// The ros2msg schema texts of what lvdot writes as ROS 2 (its sensor messages, and the
// results of `lvdot run --record x.mcap`), each with its dependencies as rosbag2 stores
// them; the field lists they describe are in cdr_msgs.cpp and ros/results/result_cdr.cpp.
#include <map>

#include "cdr_msgs.hpp"

namespace lvdot::ros1::cdr {

std::string ros1Type(const std::string& type) {
  const auto slash = type.find("/msg/");
  if (slash == std::string::npos) return type;
  return type.substr(0, slash) + type.substr(slash + 4);
}

std::string ros2Type(const std::string& type) {
  const auto slash = type.find('/');
  if (slash == std::string::npos || type.find("/msg/") != std::string::npos) return type;
  return type.substr(0, slash) + "/msg" + type.substr(slash);
}

namespace {

const std::string kRule =
    "=================================================================="
    "==============\n";

std::string dep(const std::string& type, const std::string& fields) {
  return kRule + "MSG: " + type + "\n" + fields;
}

const std::string kTime = dep("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
const std::string kHeader =
    dep("std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n") + kTime;
const std::string kPoint = dep("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n");
const std::string kQuat =
    dep("geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n");
const std::string kVector = dep("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n");
const std::string kPose =
    dep("geometry_msgs/Pose", "Point position\nQuaternion orientation\n") + kPoint + kQuat;
const std::string kCompressedImage =
    dep("sensor_msgs/CompressedImage", "std_msgs/Header header\nstring format\nuint8[] data\n");

// visualization_msgs/msg/Marker as ROS 2 Humble has it (texture and mesh_file added
// since Foxy); its Header, Pose, Point and CompressedImage come with the array's list.
const std::string kMarker =
    dep("visualization_msgs/Marker",
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n"
        "int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n"
        "int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n"
        "int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n"
        "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n"
        "builtin_interfaces/Duration lifetime\nbool frame_locked\n"
        "geometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\n"
        "string texture_resource\nsensor_msgs/CompressedImage texture\n"
        "UVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\n"
        "MeshFile mesh_file\nbool mesh_use_embedded_materials\n") +
    dep("std_msgs/ColorRGBA", "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n") +
    dep("builtin_interfaces/Duration", "int32 sec\nuint32 nanosec\n") + kCompressedImage +
    dep("visualization_msgs/UVCoordinate", "float32 u\nfloat32 v\n") +
    dep("visualization_msgs/MeshFile", "string filename\nuint8[] data\n");

}  // namespace

const std::string& ros2Definition(const std::string& type) {
  static const std::map<std::string, std::string> definitions = {
      {"sensor_msgs/PointCloud2",
       "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\n"
       "bool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n" +
           kHeader +
           dep("sensor_msgs/PointField",
               "uint8 INT8 = 1\nuint8 UINT8 = 2\nuint8 INT16 = 3\nuint8 UINT16 = 4\n"
               "uint8 INT32 = 5\nuint8 UINT32 = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n"
               "string name\nuint32 offset\nuint8 datatype\nuint32 count\n")},
      {"sensor_msgs/Image",
       "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\n"
       "uint8 is_bigendian\nuint32 step\nuint8[] data\n" +
           kHeader},
      {"sensor_msgs/CompressedImage",
       "std_msgs/Header header\nstring format\nuint8[] data\n" + kHeader},
      {"visualization_msgs/MarkerArray",
       "Marker[] markers\n" + kMarker + kHeader + kPose + kVector},
      // ros/lvdot_msgs/msg/*.msg without their comments.
      {"lvdot_msgs/ObstacleArray",
       "std_msgs/Header header\nObstacle[] obstacles\n" + kHeader +
           dep("lvdot_msgs/Obstacle",
               "int32 id\ngeometry_msgs/Point center\ngeometry_msgs/Vector3 size\n"
               "geometry_msgs/Vector3 velocity\nbool dynamic\nbool person\nint32 age\n"
               "PathPoint[] prediction\n") +
           dep("lvdot_msgs/PathPoint", "float64 t\ngeometry_msgs/Point center\nfloat64[4] cov\n") +
           kPoint + kVector},
      {"sensor_msgs/CameraInfo",
       "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\n"
       "float64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\n"
       "uint32 binning_y\nRegionOfInterest roi\n" +
           kHeader +
           dep("sensor_msgs/RegionOfInterest",
               "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\n"
               "bool do_rectify\n")},
      {"nav_msgs/Odometry",
       "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
       "geometry_msgs/TwistWithCovariance twist\n" +
           kHeader +
           dep("geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n") + kPose +
           dep("geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n") +
           dep("geometry_msgs/Twist", "Vector3 linear\nVector3 angular\n") + kVector},
      {"geometry_msgs/PoseStamped", "std_msgs/Header header\nPose pose\n" + kHeader + kPose},
      {"tf2_msgs/TFMessage",
       "geometry_msgs/TransformStamped[] transforms\n" +
           dep("geometry_msgs/TransformStamped",
               "std_msgs/Header header\nstring child_frame_id\nTransform transform\n") +
           kHeader + dep("geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n") +
           kVector + kQuat},
  };
  return definitions.at(type);
}

}  // namespace lvdot::ros1::cdr
