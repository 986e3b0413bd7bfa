#include "lvdot_ros/compressed_image.hpp"

#include <bit>
#include <climits>
#include <cmath>
#include <cstring>
#include <opencv2/imgcodecs.hpp>  // the IMREAD_ and IMWRITE_ flags
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "lvdot/media/codecs.hpp"
#include "lvdot_ros/image.hpp"

namespace lvdot::ros1 {

namespace {

// A forged PNG or JPEG header could make imdecode allocate gigabytes (OpenCV allows 2^30
// pixels): 8192² is far beyond any depth or color camera.
constexpr std::uint64_t kMaxPixels = std::uint64_t{8192} * 8192;
constexpr int kPngLevel = 1;      // compressed_depth_image_transport's default png_level
constexpr int kJpegQuality = 80;  // compressed_image_transport's default jpeg_quality

[[noreturn]] void fail(const std::string& topic, const std::string& what) {
  throw ConversionError("CompressedImage on " + topic + ": " + what);
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(' ') - first + 1);
}

std::uint32_t be(const std::uint8_t* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

// What a PNG or JPEG says of itself before any decoding: read first, so that a forged
// size is refused before imdecode allocates, and a depth PNG of the wrong kind is named.
struct Declared {
  std::string codec;  // "PNG" or "JPEG"
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, color_type = -1;  // color_type: PNG's (0 = grey), -1 for a JPEG
};

std::optional<Declared> pngHeader(const std::uint8_t* p, std::size_t n) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (n < 8 || std::memcmp(p, kSignature, 8) != 0) return std::nullopt;
  Declared d{"PNG"};
  // The first chunk must be IHDR: length (4), type (4), width, height (4 each), depth, type.
  if (n >= 26 && std::memcmp(p + 12, "IHDR", 4) == 0) {
    d.width = be(p + 16, 4);
    d.height = be(p + 20, 4);
    d.bit_depth = p[24];
    d.color_type = p[25];
  }
  return d;
}

// Walks the JPEG's marker segments to its frame header (SOFn), the one with the size.
std::optional<Declared> jpegHeader(const std::uint8_t* p, std::size_t n) {
  if (n < 2 || p[0] != 0xFF || p[1] != 0xD8) return std::nullopt;
  Declared d{"JPEG"};
  std::size_t i = 2;
  while (i + 4 <= n && p[i] == 0xFF) {
    const std::uint8_t marker = p[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length field
      i += 2;
      continue;
    }
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
                       marker != 0xCC;  // SOF0…15 but DHT, JPG, DAC
    if (frame && i + 9 <= n) {
      d.bit_depth = p[i + 4];
      d.height = be(p + i + 5, 2);
      d.width = be(p + i + 7, 2);
      return d;
    }
    if (frame || marker == 0xDA || marker == 0xD9) break;  // scan or end before a frame
    const std::size_t length = be(p + i + 2, 2);
    if (length < 2) break;
    i += 2 + length;
  }
  return d;  // size 0: refused by declared()
}

Declared declared(const std::uint8_t* p, std::size_t n, const std::string& topic) {
  std::optional<Declared> d = pngHeader(p, n);
  if (!d) d = jpegHeader(p, n);
  if (!d) fail(topic, "data (" + std::to_string(n) + " bytes) is neither a PNG nor a JPEG");
  if (d->width == 0 || d->height == 0)
    fail(topic, d->codec + " of " + std::to_string(n) + " bytes without a readable image size");
  const std::string size = std::to_string(d->width) + "x" + std::to_string(d->height);
  if (std::uint64_t{d->width} * d->height > kMaxPixels)
    fail(topic, d->codec + " declares " + size + " pixels, more than 8192x8192");
  return *d;
}

std::string describe(const Declared& d) {
  const std::string bits =
      (d.bit_depth == 8 ? "an " : "a ") + std::to_string(d.bit_depth) + "-bit ";
  if (d.color_type < 0) return bits + "JPEG";
  static const char* const kTypes[] = {"grey", "", "RGB", "palette", "grey+alpha", "", "RGBA"};
  const bool known = d.color_type <= 6 && kTypes[d.color_type][0] != '\0';
  return bits + (known ? kTypes[d.color_type] : "color type " + std::to_string(d.color_type)) +
         " PNG";
}

cv::Mat decode(const std::uint8_t* p, std::size_t n, int flags, const Declared& d,
               const std::string& topic) {
  if (n > static_cast<std::size_t>(INT_MAX)) fail(topic, d.codec + " too large to decode");
  cv::Mat out;
  try {
    out = media::decodeImage(p, n, flags);
  } catch (const cv::Exception& e) {
    fail(topic, d.codec + " does not decode: " + e.what());
  }
  if (out.empty())
    fail(topic, d.codec + " of " + std::to_string(n) + " bytes does not decode (damaged?)");
  return out;
}

// As compressed_depth_image_transport's decoder reads `format`: "<encoding>; compressedDepth
// png", the older "<encoding>; compressedDepth" and a bare "<encoding>" hold a PNG.
std::string depthEncoding(const std::string& format, const std::string& topic) {
  const std::size_t split = format.find(';');
  if (split != std::string::npos) {
    const std::string rest = format.substr(split);
    const bool png = rest.find("compressedDepth png") != std::string::npos ||
                     (rest.find("compressedDepth") != std::string::npos &&
                      rest.find("compressedDepth ") == std::string::npos);
    if (!png)
      fail(topic, "format '" + format + "' is not a compressedDepth PNG" +
                      (rest.find("rvl") != std::string::npos ? " (RVL is not supported)" : ""));
  }
  const std::string encoding = trim(format.substr(0, split));
  if (encoding != "16UC1" && encoding != "mono16" && encoding != "32FC1")
    fail(topic,
         "depth encoding '" + encoding + "' of format '" + format + "' is not 16UC1 or 32FC1");
  return encoding;
}

// The 32FC1 coding: the PNG holds v = A/z + B truncated to an integer, 0 for no return or
// beyond the publisher's depth_max; A and B are the header's two floats (host order, as the
// encoder copies its struct). Decoded as its decoder does, in float: z = A / (v − B).
DepthFrame inverseDepth(const cv::Mat& raw, const std::uint8_t* header, double stamp,
                        const std::string& topic) {
  float a = 0.0f, b = 0.0f;
  std::memcpy(&a, header + 4, 4);
  std::memcpy(&b, header + 8, 4);
  if (!(std::isfinite(a) && a > 0.0f && std::isfinite(b)))
    fail(topic, "inverse-depth parameters " + std::to_string(a) + ", " + std::to_string(b) +
                    " of the compressedDepth header are not valid");
  DepthFrame frame;
  frame.stamp = stamp;
  frame.depth.create(raw.rows, raw.cols, CV_32FC1);
  for (int v = 0; v < raw.rows; ++v) {
    const auto* in = raw.ptr<std::uint16_t>(v);
    auto* out = frame.depth.ptr<float>(v);
    for (int u = 0; u < raw.cols; ++u) {
      const float z = in[u] != 0 ? a / (static_cast<float>(in[u]) - b) : 0.0f;
      out[u] = std::isfinite(z) && z > 0.0f ? z : 0.0f;
    }
  }
  return frame;
}

// compressed_image_transport encodes color as bgr8 and says so ("rgb8; jpeg compressed
// bgr8"); a color encoding without "compressed bgr" (older publishers) had its RGB bytes
// encoded as they were, and its subscriber swaps them back. No ';': OpenCV's BGR.
bool storedAsRgb(const std::string& format) {
  const std::size_t split = format.find(';');
  if (split == std::string::npos) return false;
  const std::string encoding = trim(format.substr(0, split));
  bool color = false;
  for (const char* e : {"rgb8", "rgba8", "rgb16", "rgba16", "bgr8", "bgra8", "bgr16", "bgra16"})
    color = color || encoding == e;
  return color && format.find("compressed bgr", split) == std::string::npos;
}

std::vector<std::uint8_t> encode(const char* ext, const cv::Mat& image,
                                 const std::vector<int>& params) {
  std::vector<std::uint8_t> out;
  bool ok = false;
  try {
    ok = media::encodeImage(ext, image, out, params);
  } catch (const cv::Exception& e) {
    throw ConversionError(std::string("cannot encode the image as ") + ext + ": " + e.what());
  }
  if (!ok) throw ConversionError(std::string("cannot encode the image as ") + ext);
  return out;
}

}  // namespace

DepthFrame toDepthFrame(const msg::CompressedImage& image, const std::string& topic,
                        double depth_scale) {
  const std::string encoding = depthEncoding(toStd(image.format), topic);
  const std::size_t size = image.data.size();
  if (size <= kCompressedDepthHeaderBytes)
    fail(topic, std::to_string(size) + " bytes of data: no PNG after the " +
                    std::to_string(kCompressedDepthHeaderBytes) + "-byte compressedDepth header");
  const std::uint8_t* png = image.data.data() + kCompressedDepthHeaderBytes;
  const std::size_t n = size - kCompressedDepthHeaderBytes;
  const Declared d = declared(png, n, topic);
  if (d.color_type != 0 || d.bit_depth != 16)
    fail(topic, describe(d) + " where compressedDepth needs a 16-bit grey PNG");
  const cv::Mat raw = decode(png, n, cv::IMREAD_UNCHANGED, d, topic);
  if (raw.type() != CV_16UC1) fail(topic, "PNG did not decode to 16-bit one-channel data");
  const double stamp = toSeconds(image.header.stamp);
  if (encoding == "32FC1") return inverseDepth(raw, image.data.data(), stamp, topic);
  try {  // units of depth_scale, in host order as imdecode gives them
    return decodeDepth("16UC1", raw.cols, raw.rows, raw.step[0], raw.data,
                       raw.step[0] * static_cast<std::size_t>(raw.rows),
                       std::endian::native == std::endian::big, stamp, depth_scale);
  } catch (const DepthFormatError& e) {
    fail(topic, e.what());
  }
}

ColorImage toColorImage(const msg::CompressedImage& image, const std::string& topic) {
  const std::string format = toStd(image.format);
  if (format.find("compressedDepth") != std::string::npos)
    fail(topic, "format '" + format + "' is a compressedDepth image, not a color one");
  const Declared d = declared(image.data.data(), image.data.size(), topic);
  ColorImage out;
  out.stamp = toSeconds(image.header.stamp);
  out.image = decode(image.data.data(), image.data.size(), cv::IMREAD_COLOR, d, topic);
  if (out.image.type() != CV_8UC3) fail(topic, d.codec + " did not decode to 8-bit color");
  if (storedAsRgb(format)) cv::cvtColor(out.image, out.image, cv::COLOR_RGB2BGR);
  return out;
}

msg::CompressedImage toCompressedDepth(const DepthFrame& frame, const std::string& frame_id) {
  const msg::Image mm = toDepthImage(frame, frame_id);  // checks the type; host order
  const cv::Mat raw(static_cast<int>(mm.height), static_cast<int>(mm.width), CV_16UC1,
                    const_cast<std::uint8_t*>(mm.data.data()), mm.step);
  msg::CompressedImage out;
  out.header = mm.header;
  out.format = "16UC1; compressedDepth png";
  // As the real encoder writes for 16UC1: format INV_DEPTH (0), no quantisation parameters.
  out.data.assign(kCompressedDepthHeaderBytes, 0);
  const auto png = encode(".png", raw, {cv::IMWRITE_PNG_COMPRESSION, kPngLevel});
  out.data.insert(out.data.end(), png.begin(), png.end());
  return out;
}

msg::CompressedImage toCompressedColor(const ColorImage& image, const std::string& frame_id,
                                       const std::string& codec) {
  if (codec != "jpeg" && codec != "png")
    throw ConversionError("color codec '" + codec + "' is not jpeg or png");
  if (image.image.type() != CV_8UC3 || image.image.empty())
    throw ConversionError("color image to write is not a non-empty CV_8UC3 image");
  msg::CompressedImage out;
  out.header.stamp = toRosTime(image.stamp, "image stamp");
  out.header.frame_id = toRos(frame_id);
  out.format = toRos("bgr8; " + codec + " compressed bgr8");
  const std::vector<int> params = codec == "jpeg"
                                      ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, kJpegQuality}
                                      : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, kPngLevel};
  const auto data = encode(codec == "jpeg" ? ".jpg" : ".png", image.image, params);
  out.data.assign(data.begin(), data.end());
  return out;
}

}  // namespace lvdot::ros1
