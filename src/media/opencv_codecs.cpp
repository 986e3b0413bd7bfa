// The codecs behind lvdot/media/codecs.hpp: OpenCV's imgcodecs and videoio. Built twice,
// as the plugin liblvdot_media.so for the `lvdot` executable and as the object library
// lvdot_media_codecs for programs that link it in (CMakeLists.txt).
#include <climits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "lvdot/media/codecs.hpp"

namespace lvdot::media {
namespace {

class OpenCvVideo : public VideoOutput {
 public:
  explicit OpenCvVideo(cv::VideoWriter writer) : writer_(std::move(writer)) {}
  void write(const cv::Mat& frame) override { writer_.write(frame); }

 private:
  cv::VideoWriter writer_;
};

class OpenCvCodecs : public Codecs {
 public:
  cv::Mat decode(const std::uint8_t* data, std::size_t size, int flags) const override {
    if (size > static_cast<std::size_t>(INT_MAX)) return {};
    const cv::Mat buffer(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(data));
    return cv::imdecode(buffer, flags);
  }
  bool encode(const std::string& ext, const cv::Mat& image, std::vector<std::uint8_t>& out,
              const std::vector<int>& params) const override {
    return cv::imencode(ext, image, out, params);
  }
  std::unique_ptr<VideoOutput> openVideo(const std::string& path, int fourcc, double fps,
                                         cv::Size size) const override {
    cv::VideoWriter writer;
    try {
      if (!writer.open(path, cv::CAP_FFMPEG, fourcc, fps, size, true)) return nullptr;
    } catch (const cv::Exception&) {
      return nullptr;
    }
    return std::make_unique<OpenCvVideo>(std::move(writer));
  }
};

}  // namespace
}  // namespace lvdot::media

extern "C" const lvdot::media::Codecs* lvdot_media_codecs_v1() {
  static const lvdot::media::OpenCvCodecs codecs;
  return &codecs;
}
