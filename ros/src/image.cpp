#include "lvdot_ros/image.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "lvdot/core/depth_pixels.hpp"

namespace lvdot::ros1 {

namespace {

[[noreturn]] void fail(const std::string& topic, const std::string& what) {
  throw ConversionError("Image on " + topic + ": " + what);
}

void checkColorLayout(const ImageView& image, const std::string& topic) {
  if (image.width == 0 || image.height == 0)
    fail(topic, "empty image " + std::to_string(image.width) + "x" + std::to_string(image.height));
  const std::uint64_t row = std::uint64_t{image.width} * 3;
  if (image.step < row)
    fail(topic, "step " + std::to_string(image.step) + " is shorter than a row of " +
                    std::to_string(image.width) + " pixels (" + std::to_string(row) + " bytes)");
  const std::uint64_t need = std::uint64_t{image.step} * image.height;
  if (image.size < need || image.data == nullptr)
    fail(topic, std::to_string(image.size) + " bytes of data, " + std::to_string(image.width) +
                    "x" + std::to_string(image.height) + " with step " +
                    std::to_string(image.step) + " needs " + std::to_string(need));
}

std::uint16_t millimetres(float metres) {
  if (!std::isfinite(metres) || metres <= 0.0f) return 0;
  const double mm = std::round(static_cast<double>(metres) * 1000.0);
  return mm > 65535.0 ? 0 : static_cast<std::uint16_t>(mm);
}

msg::Image header(double stamp, const std::string& frame_id, int width, int height) {
  msg::Image image;
  image.header.stamp = toRosTime(stamp, "image stamp");
  image.header.frame_id = toRos(frame_id);
  image.width = static_cast<std::uint32_t>(width);
  image.height = static_cast<std::uint32_t>(height);
  image.is_bigendian = 0;
  return image;
}

}  // namespace

ImageView viewOf(const msg::Image& image) {
  return {toSeconds(image.header.stamp),
          toStd(image.encoding),
          image.width,
          image.height,
          image.step,
          image.is_bigendian != 0,
          image.data.data(),
          image.data.size()};
}

DepthFrame toDepthFrame(const ImageView& image, const std::string& topic, double depth_scale,
                        cv::Mat into) {
  try {
    return decodeDepth(image.encoding, static_cast<int>(image.width),
                       static_cast<int>(image.height), image.step, image.data, image.size,
                       image.big_endian, image.stamp, depth_scale, std::move(into));
  } catch (const DepthFormatError& e) {
    throw ConversionError("Image on " + topic + ": " + e.what());
  }
}

DepthFrame toDepthFrame(const msg::Image& image, const std::string& topic, double depth_scale) {
  return toDepthFrame(viewOf(image), topic, depth_scale);
}

ColorImage toColorImage(const msg::Image& image, const std::string& topic) {
  return toColorImage(viewOf(image), topic);
}

ColorImage toColorImage(const ImageView& image, const std::string& topic) {
  const bool rgb = image.encoding == "rgb8";
  if (!rgb && image.encoding != "bgr8")
    fail(topic, "unsupported color encoding '" + image.encoding + "' (expected rgb8 or bgr8)");
  checkColorLayout(image, topic);
  ColorImage out;
  out.stamp = image.stamp;
  out.image.create(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  const std::size_t row = std::size_t{image.width} * 3;
  for (std::uint32_t v = 0; v < image.height; ++v) {
    const std::uint8_t* in = image.data + std::size_t{v} * image.step;
    std::uint8_t* dst = out.image.ptr<std::uint8_t>(static_cast<int>(v));
    if (!rgb) {
      std::memcpy(dst, in, row);
      continue;
    }
    for (std::size_t i = 0; i < row; i += 3) {
      dst[i] = in[i + 2];
      dst[i + 1] = in[i + 1];
      dst[i + 2] = in[i];
    }
  }
  return out;
}

msg::Image toDepthImage(const DepthFrame& frame, const std::string& frame_id) {
  const bool units = frame.depth.type() == CV_16UC1 && frame.metres_per_unit > 0.0f;
  if (frame.depth.empty() || !(frame.depth.type() == CV_32FC1 || units))
    throw ConversionError(
        "depth frame to write is not a non-empty CV_32FC1 image or CV_16UC1 one with a scale");
  msg::Image image = header(frame.stamp, frame_id, frame.depth.cols, frame.depth.rows);
  image.encoding = "16UC1";
  image.is_bigendian = std::endian::native == std::endian::big ? 1 : 0;
  image.step = image.width * 2;
  image.data.resize(std::size_t{image.step} * image.height);
  visitDepthRows(frame, [&](const auto& rows) {  // through metres: any scale to mm
    for (int v = 0; v < frame.depth.rows; ++v) {
      const auto in = rows[v];
      std::uint8_t* out = image.data.data() + std::size_t(v) * image.step;
      for (int u = 0; u < frame.depth.cols; ++u) {
        const std::uint16_t mm = millimetres(in[u]);
        std::memcpy(out + 2 * u, &mm, 2);  // host order, as is_bigendian says
      }
    }
  });
  return image;
}

msg::Image toColorMessage(const ColorImage& color, const std::string& frame_id) {
  if (color.image.type() != CV_8UC3 || color.image.empty())
    throw ConversionError("color image to write is not a non-empty CV_8UC3 image");
  msg::Image image = header(color.stamp, frame_id, color.image.cols, color.image.rows);
  image.encoding = "bgr8";
  image.step = image.width * 3;
  image.data.resize(std::size_t{image.step} * image.height);
  for (int v = 0; v < color.image.rows; ++v)
    std::memcpy(image.data.data() + std::size_t(v) * image.step, color.image.ptr(v), image.step);
  return image;
}

}  // namespace lvdot::ros1
