#include "lvdot/viz/bev.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "lvdot/media/codecs.hpp"

namespace lvdot {

namespace {

// World x to the right, world y up in the picture.
struct Canvas {
  cv::Mat image;
  Eigen::Vector2d origin;  // world (min x, max y) at pixel (margin, margin)
  double scale;
  int margin;

  cv::Point px(const Eigen::Vector2d& w) const {
    return cv::Point(margin + static_cast<int>(std::lround((w.x() - origin.x()) * scale)),
                     margin + static_cast<int>(std::lround((origin.y() - w.y()) * scale)));
  }
  void rect(const Box3& b, const cv::Scalar& color, int thickness) {
    cv::rectangle(image, px(b.min().head<2>()), px(b.max().head<2>()), color, thickness,
                  cv::LINE_AA);
  }
};

const cv::Scalar kDynamic(40, 40, 230), kStatic(200, 120, 30), kTruth(40, 170, 40);
const cv::Scalar kPoints(120, 120, 120), kStructure(180, 180, 180), kText(20, 20, 20);

void drawObstacle(Canvas& c, const Obstacle& o) {
  const cv::Scalar color = o.dynamic ? kDynamic : kStatic;
  c.rect(o.box, color, 2);
  const Eigen::Vector2d centre = o.box.center.head<2>();
  const Eigen::Vector2d tip = centre + o.velocity.head<2>();  // arrow = 1 s of motion
  if (o.dynamic && o.velocity.head<2>().norm() > 0.05)        // static jitter is not motion
    cv::arrowedLine(c.image, c.px(centre), c.px(tip), color, 2, cv::LINE_AA, 0, 0.25);
  const cv::Point label =
      c.px(Eigen::Vector2d(o.box.min().x(), o.box.max().y())) + cv::Point(0, -4);
  cv::putText(c.image, std::to_string(o.id), label, cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1,
              cv::LINE_AA);
}

void drawRobot(Canvas& c, const Pose& robot) {
  const Eigen::Vector2d p = robot.translation().head<2>();
  const Eigen::Vector2d ahead = p + 0.5 * robot.linear().col(0).head<2>().normalized();
  cv::circle(c.image, c.px(p), 6, kText, 2, cv::LINE_AA);
  cv::line(c.image, c.px(p), c.px(ahead), kText, 2, cv::LINE_AA);
}

void drawLegend(Canvas& c, const std::string& title) {
  cv::putText(c.image, title, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1,
              cv::LINE_AA);
  const std::pair<const char*, cv::Scalar> items[] = {
      {"dynamic", kDynamic}, {"static", kStatic}, {"truth", kTruth}};
  int x = 8;
  const int y = c.image.rows - 10;
  for (const auto& [name, color] : items) {
    cv::rectangle(c.image, cv::Rect(x, y - 10, 12, 10), color, cv::FILLED);
    cv::putText(c.image, name, cv::Point(x + 16, y), cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1,
                cv::LINE_AA);
    x += 90;
  }
}

}  // namespace

cv::Mat renderBev(const BevScene& scene, double ppm) {
  cv::Mat image;
  renderBev(scene, ppm, image);
  return image;
}

void renderBev(const BevScene& scene, double ppm, cv::Mat& image) {
  const Eigen::Vector3d lo = scene.bounds.min(), hi = scene.bounds.max();
  const int margin = 30;
  const double w = std::clamp(hi.x() - lo.x(), 1.0, 200.0),
               h = std::clamp(hi.y() - lo.y(), 1.0, 200.0);
  ppm = std::min(ppm, 1600.0 / std::max(w, h));  // keep the picture a sensible size
  image.create(static_cast<int>(h * ppm) + 2 * margin, static_cast<int>(w * ppm) + 2 * margin,
               CV_8UC3);
  image.setTo(cv::Scalar(255, 255, 255));
  Canvas c{image, Eigen::Vector2d(lo.x(), lo.y() + h), ppm, margin};
  for (const Box3& b : scene.structure) c.rect(b, kStructure, 1);
  for (const Point& p : scene.cloud)
    cv::circle(c.image, c.px(p.head<2>().cast<double>()), 1, kPoints, cv::FILLED);
  for (const TruthObject& t : scene.truth)
    if (t.observable) c.rect(t.box, kTruth, 1);
  for (const Obstacle& o : scene.obstacles.obstacles) drawObstacle(c, o);
  drawRobot(c, scene.robot);
  drawLegend(c, scene.title);
}

void writeBev(const std::string& path, const BevScene& scene) {
  writeImage(path, renderBev(scene));
}

void writeImage(const std::string& path, const cv::Mat& image) {
  // cv::imwrite's choice of format by the extension, through the media codecs.
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<std::uint8_t> bytes;
  bool ok = !image.empty() && !ext.empty();
  try {
    ok = ok && media::encodeImage(ext, image, bytes);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (ok) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.close();
    ok = !out.fail();
  }
  if (!ok) throw std::runtime_error(path + ": cannot write the picture");
}

}  // namespace lvdot
