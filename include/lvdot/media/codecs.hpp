#pragma once
// Image and video files, through OpenCV's imgcodecs and videoio.
//
// The two OpenCV modules pull in about 220 shared libraries (GDAL, DICOM, ffmpeg, GStreamer):
// loading them took 0.17 s at every start of `lvdot`, a third of a 20 s bag's run
// (docs/benchmarks.md, "Start-up"). So the `lvdot` executable does not link them: they live
// in a plugin, liblvdot_media.so, loaded on the first picture, compressed image or video.
// The Python module loads it from beside itself. Programs that link the target
// lvdot_media_codecs (the tests, the ROS node, the benchmarks) have the same code built in.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace lvdot::media {

// The plugin cannot be found or loaded: a broken installation, not bad input.
struct PluginError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A video file being written, frame by frame (BGR, the size it was opened with).
class VideoOutput {
 public:
  virtual ~VideoOutput() = default;
  virtual void write(const cv::Mat& frame) = 0;
};

// What the plugin provides; `lvdot_media_codecs_v1` returns it. A new entry point name for
// any change of this interface, so a stale plugin is refused rather than called wrongly.
class Codecs {
 public:
  virtual ~Codecs() = default;
  // cv::imdecode of `size` bytes; empty when they do not decode; throws cv::Exception as it.
  virtual cv::Mat decode(const std::uint8_t* data, std::size_t size, int flags) const = 0;
  // cv::imencode; false when the format cannot hold the image.
  virtual bool encode(const std::string& ext, const cv::Mat& image, std::vector<std::uint8_t>& out,
                      const std::vector<int>& params) const = 0;
  // cv::VideoWriter with ffmpeg; nullptr when the file cannot be opened.
  virtual std::unique_ptr<VideoOutput> openVideo(const std::string& path, int fourcc, double fps,
                                                 cv::Size size) const = 0;
};

// The codecs: built in, or the plugin loaded on the first call (then kept for the process).
// Throws PluginError naming where it looked; LVDOT_MEDIA_PLUGIN names the file explicitly.
const Codecs& codecs();

// Where the plugin is looked for, in order: $LVDOT_MEDIA_PLUGIN alone when set; else beside
// `library` (the shared object holding lvdot's code, "" when that is the executable: the
// Python module), beside the executable `exe`, and in <exe dir>/../lib/lvdot.
std::vector<std::string> pluginCandidates(const std::string& exe, const std::string& library = "");

inline cv::Mat decodeImage(const std::uint8_t* data, std::size_t size, int flags) {
  return codecs().decode(data, size, flags);
}
inline bool encodeImage(const std::string& ext, const cv::Mat& image,
                        std::vector<std::uint8_t>& out, const std::vector<int>& params = {}) {
  return codecs().encode(ext, image, out, params);
}
inline std::unique_ptr<VideoOutput> openVideo(const std::string& path, int fourcc, double fps,
                                              cv::Size size) {
  return codecs().openVideo(path, fourcc, fps, size);
}
// cv::VideoWriter::fourcc without videoio.
constexpr int fourcc(char a, char b, char c, char d) {
  return (a & 255) | ((b & 255) << 8) | ((c & 255) << 16) | ((d & 255) << 24);
}

}  // namespace lvdot::media

// The plugin's entry point (and the built-in codecs' when lvdot_media_codecs is linked).
extern "C" const lvdot::media::Codecs* lvdot_media_codecs_v1();
