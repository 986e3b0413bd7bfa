// ros2msg schema texts as rosbag2 stores them (the type's fields, then each dependency after
// a line of '=' and "MSG: pkg/Type"), written here independently of lvdot's.
const rule = "=".repeat(80) + "\n";
const dep = (type, fields) => `${rule}MSG: ${type}\n${fields}`;
const time = dep("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
const header = dep("std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n") + time;
const point = dep("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n");
const quaternion = dep("geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n");
const vector3 = dep("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n");
const pose = dep("geometry_msgs/Pose", "Point position\nQuaternion orientation\n") + point + quaternion;

export const definitions = {
  "nav_msgs/msg/Odometry":
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n" +
    "geometry_msgs/TwistWithCovariance twist\n" + header +
    dep("geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n") + pose +
    dep("geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n") +
    dep("geometry_msgs/Twist", "Vector3 linear\nVector3 angular\n") + vector3,
  "geometry_msgs/msg/PoseStamped": "std_msgs/Header header\nPose pose\n" + header + pose,
  "sensor_msgs/msg/PointCloud2":
    "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n" +
    "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n" + header +
    dep("sensor_msgs/PointField", "uint8 FLOAT32 = 7\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n"),
  "sensor_msgs/msg/Image":
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\n" +
    "uint32 step\nuint8[] data\n" + header,
  "sensor_msgs/msg/CompressedImage": "std_msgs/Header header\nstring format\nuint8[] data\n" + header,
  "sensor_msgs/msg/CameraInfo":
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n" +
    "float64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\n" +
    "RegionOfInterest roi\n" + header +
    dep("sensor_msgs/RegionOfInterest", "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n"),
  "tf2_msgs/msg/TFMessage":
    "geometry_msgs/TransformStamped[] transforms\n" +
    dep("geometry_msgs/TransformStamped", "std_msgs/Header header\nstring child_frame_id\nTransform transform\n") +
    header + dep("geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n") + vector3 + quaternion,
  "livox_ros_driver2/msg/CustomMsg":
    "std_msgs/Header header\nuint64 timebase\nuint32 point_num\nuint8 lidar_id\nuint8[3] rsvd\n" +
    "CustomPoint[] points\n" + header +
    dep("livox_ros_driver2/CustomPoint", "uint32 offset_time\nfloat32 x\nfloat32 y\nfloat32 z\n" +
        "uint8 reflectivity\nuint8 tag\nuint8 line\n"),
};
