#include "lvdot/depth/depth_image.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

namespace lvdot {

namespace {

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// Bytes per pixel of a supported encoding; throws for any other.
std::size_t bytesPerPixel(const std::string& encoding) {
  if (encoding == "16UC1") return 2;
  if (encoding == "32FC1") return 4;
  throw DepthFormatError("depth image: unsupported encoding '" + encoding +
                         "' (expected 16UC1 or 32FC1)");
}

void checkLayout(int width, int height, std::size_t step, const std::uint8_t* data,
                 std::size_t size, std::size_t bpp) {
  if (width <= 0 || height <= 0)
    throw DepthFormatError("depth image: non-positive size " + sizeText(width, height));
  const std::size_t row = static_cast<std::size_t>(width) * bpp;
  if (step < row)
    throw DepthFormatError("depth image: step " + std::to_string(step) +
                           " bytes is shorter than a row of " + std::to_string(width) +
                           " pixels (" + std::to_string(row) + " bytes)");
  const std::size_t need = step * static_cast<std::size_t>(height);
  if (size < need || data == nullptr)
    throw DepthFormatError("depth image: " + std::to_string(data ? size : 0) + " bytes of data, " +
                           sizeText(width, height) + " with step " + std::to_string(step) +
                           " needs " + std::to_string(need));
}

// Reads one value of type T at `p`, swapping its bytes when the data's byte order is not
// the host's. memcpy: rows of a padded image need not be aligned for T.
// (std::byteswap is C++23.)
template <typename T>
T load(const std::uint8_t* p, bool swap) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

float cleanMetres(float z) {
  return std::isfinite(z) && z > 0.0f ? z : 0.0f;
}

// The common case (a D435i's 16UC1 in host order) is kept as its units: one row copy
// (memcpy: a row in a bag need not be 2-byte aligned). Its metres are computed where they
// are read (depth_pixels.hpp), as this decoder computed them before: units times a positive
// scale that cannot overflow, 0 staying 0 ("no return").
void copyNative16(const std::uint8_t* data, std::size_t step, cv::Mat& depth) {
  const auto bytes = static_cast<std::size_t>(depth.cols) * 2;
  for (int v = 0; v < depth.rows; ++v)
    std::memcpy(depth.ptr(v), data + static_cast<std::size_t>(v) * step, bytes);
}

// A scale that is 0 as a float (a tiny one) gives 0 m everywhere: decoded to floats, as before.
bool keptAsUnits(std::size_t bpp, bool swap, double depth_scale) {
  const auto scale = static_cast<float>(depth_scale);
  return bpp == 2 && !swap && scale > 0.0f && std::isfinite(scale * 65535.0f);
}

bool swapped(bool big_endian) {
  return big_endian != (std::endian::native == std::endian::big);
}

}  // namespace

DepthFrame decodeDepth(const std::string& encoding, int width, int height, std::size_t step,
                       const std::uint8_t* data, std::size_t size, bool big_endian, double stamp,
                       double depth_scale, cv::Mat into) {
  const std::size_t bpp = bytesPerPixel(encoding);
  checkLayout(width, height, step, data, size, bpp);
  if (bpp == 2 && !(depth_scale > 0.0 && std::isfinite(depth_scale)))
    throw DepthFormatError("depth image: depth scale " + std::to_string(depth_scale) +
                           " m per unit is not positive");
  const bool swap = swapped(big_endian);
  DepthFrame frame;
  frame.stamp = stamp;
  frame.depth = std::move(into);
  const auto scale = static_cast<float>(depth_scale);
  if (keptAsUnits(bpp, swap, depth_scale)) {
    frame.depth.create(height, width, CV_16UC1);  // kept when it has that size and type
    frame.metres_per_unit = scale;
    copyNative16(data, step, frame.depth);
    return frame;
  }
  frame.depth.create(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v) {
    const std::uint8_t* in = data + static_cast<std::size_t>(v) * step;
    float* out = frame.depth.ptr<float>(v);
    if (bpp == 2) {
      for (int u = 0; u < width; ++u)
        out[u] = cleanMetres(static_cast<float>(load<std::uint16_t>(in + 2 * u, swap)) * scale);
    } else {
      for (int u = 0; u < width; ++u) out[u] = cleanMetres(load<float>(in + 4 * u, swap));
    }
  }
  return frame;
}

int decodedDepthType(const std::string& encoding, bool big_endian, double depth_scale) {
  return encoding == "16UC1" && keptAsUnits(2, swapped(big_endian), depth_scale) ? CV_16UC1
                                                                                 : CV_32FC1;
}

void checkIntrinsics(const DepthFrame& frame, const PinholeCamera& camera) {
  if (!camera.valid())
    throw DepthFormatError("depth camera intrinsics are not valid (size " +
                           sizeText(camera.width, camera.height) + ")");
  if (frame.depth.cols != camera.width || frame.depth.rows != camera.height)
    throw DepthFormatError("depth image is " + sizeText(frame.depth.cols, frame.depth.rows) +
                           " but the depth camera intrinsics are for " +
                           sizeText(camera.width, camera.height));
  const bool units = frame.depth.type() == CV_16UC1 &&
                     std::isfinite(frame.metres_per_unit * 65535.0f) &&
                     frame.metres_per_unit > 0.0f;
  if (frame.depth.type() != CV_32FC1 && !units)
    throw DepthFormatError(
        "depth frame is neither CV_32FC1 metres nor CV_16UC1 units of a positive scale");
}

}  // namespace lvdot
