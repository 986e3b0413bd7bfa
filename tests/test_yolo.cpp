// YOLO person detector (OpenCV DNN, Yolo-Fastest 1.1): letterbox geometry and detections
// on the darknet package's person.jpg.
#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "lvdot/color/letterbox.hpp"
#include "lvdot/color/yolo_detector.hpp"

#include "yolo_fixtures.hpp"

namespace lvdot {
namespace {

using namespace lvdot::testing;
namespace fs = std::filesystem;
TEST(YoloLetterbox, PointMapsBackToItself) {
  // 640 × 424 into 320: scale 1/2, resized 320 × 212, centred 54 px down.
  const Letterbox wide = letterboxFor({640, 424}, 320);
  EXPECT_EQ(wide.width, 320);
  EXPECT_EQ(wide.height, 212);
  EXPECT_EQ(wide.pad_x, 0);
  EXPECT_EQ(wide.pad_y, 54);
  const cv::Point2d q = wide.toInput({100, 200});
  EXPECT_DOUBLE_EQ(q.x, 50);
  EXPECT_DOUBLE_EQ(q.y, 154);
  const cv::Point2d p = wide.toImage(q);
  EXPECT_DOUBLE_EQ(p.x, 100);
  EXPECT_DOUBLE_EQ(p.y, 200);

  // 300 × 600 into 416: scale 416/600, resized 208 × 416, centred 104 px right; the image
  // centre lands on the input centre.
  const Letterbox tall = letterboxFor({300, 600}, 416);
  EXPECT_EQ(tall.width, 208);
  EXPECT_EQ(tall.pad_x, 104);
  EXPECT_EQ(tall.pad_y, 0);
  const cv::Point2d c = tall.toInput({150, 300});
  EXPECT_NEAR(c.x, 208, 1e-9);
  EXPECT_NEAR(c.y, 208, 1e-9);
  const cv::Point2d corner = tall.toImage(tall.toInput({299, 17.25}));
  EXPECT_NEAR(corner.x, 299, 1e-9);
  EXPECT_NEAR(corner.y, 17.25, 1e-9);
}

TEST(YoloLetterbox, ImageSitsCentredOnGrey) {
  // A uniform red 64 × 32 image into 32: rows 8–23 red, the rest grey.
  const cv::Mat red(32, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  const cv::Mat out = letterboxImage(red, letterboxFor(red.size(), 32));
  ASSERT_EQ(out.size(), cv::Size(32, 32));
  ASSERT_EQ(out.type(), CV_8UC3);
  for (int y : {0, 7, 24, 31}) EXPECT_EQ(out.at<cv::Vec3b>(y, 5), cv::Vec3b(127, 127, 127));
  for (int y : {8, 15, 23}) EXPECT_EQ(out.at<cv::Vec3b>(y, 0), cv::Vec3b(0, 0, 255));
}

TEST(YoloLetterbox, DegenerateSizesStayDefined) {
  // A 1000 × 1 strip would round to 0 rows: it keeps one.
  const Letterbox strip = letterboxFor({1000, 1}, 320);
  EXPECT_EQ(strip.width, 320);
  EXPECT_EQ(strip.height, 1);
  EXPECT_EQ(strip.pad_y, 159);
  const cv::Mat out = letterboxImage(cv::Mat(1, 1000, CV_8UC3, cv::Scalar::all(0)), strip);
  EXPECT_EQ(out.at<cv::Vec3b>(159, 10), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(out.at<cv::Vec3b>(158, 10), cv::Vec3b(127, 127, 127));
  // An empty image gives a grey canvas, not a crash.
  EXPECT_EQ(letterboxImage(cv::Mat(), letterboxFor({0, 0}, 32)).size(), cv::Size(32, 32));
}

TEST(YoloLetterbox, IntoABufferReusesItAndMatchesTheCopy) {
  REQUIRE_MODEL();
  const cv::Mat photo = personImage().image;
  const Letterbox box = letterboxFor(photo.size(), 320);
  cv::Mat canvas;
  letterboxInto(photo, box, canvas);
  const uchar* memory = canvas.data;
  letterboxInto(photo, box, canvas);  // the second frame: no new buffer
  EXPECT_EQ(canvas.data, memory);
  const cv::Mat copy = letterboxImage(photo, box);
  ASSERT_EQ(canvas.size(), copy.size());
  EXPECT_EQ(cv::norm(canvas, copy, cv::NORM_INF), 0.0);
}

TEST(YoloLetterbox, BlobIsBitForBitOpenCvs) {
  REQUIRE_MODEL();
  const cv::Mat photo = personImage().image;
  cv::Mat canvas, blob;
  letterboxInto(photo, letterboxFor(photo.size(), 320), canvas);
  rgbBlobInto(canvas, blob);
  const float* memory = blob.ptr<float>();
  rgbBlobInto(canvas, blob);
  EXPECT_EQ(blob.ptr<float>(), memory);
  const cv::Mat expected =
      cv::dnn::blobFromImage(canvas, 1.0 / 255.0, cv::Size(), cv::Scalar(), true, false);
  ASSERT_EQ(blob.dims, 4);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(blob.size[i], expected.size[i]) << "axis " << i;
  ASSERT_EQ(blob.type(), expected.type());
  EXPECT_EQ(std::memcmp(blob.ptr<float>(), expected.ptr<float>(), blob.total() * sizeof(float)), 0);
}

TEST(YoloDetector, FindsThePersonAt320) {
  REQUIRE_MODEL();
  YoloDetector yolo;
  const Detections2D out = yolo.detect(personImage());
  EXPECT_DOUBLE_EQ(out.stamp, 12.5);
  ASSERT_EQ(out.boxes.size(), 1u);  // dog and horse are not kept classes
  expectPersonBox(out.boxes[0]);
}

TEST(YoloDetector, FindsThePersonAt416) {
  REQUIRE_MODEL();
  YoloConfig config;
  config.input_size = 416;
  YoloDetector yolo(config);
  const Detections2D out = yolo.detect(personImage());
  ASSERT_EQ(out.boxes.size(), 1u);
  expectPersonBox(out.boxes[0]);
}

TEST(YoloDetector, BodyModelFindsThePerson) {
  REQUIRE_MODEL();
  YoloConfig config;
  config.cfg = "yolo-fastest-1.1_body.cfg";
  config.weights = "yolo-fastest-1.1_body.weights";
  config.names = "body.names";
  config.classes = {"body"};
  YoloDetector yolo(config);
  const Detections2D out = yolo.detect(personImage());
  ASSERT_EQ(out.boxes.size(), 1u);
  Detection2D d = out.boxes[0];
  EXPECT_EQ(d.label, "body");
  d.label = "person";
  expectPersonBox(d);
}

TEST(YoloDetector, KeepsTheConfiguredClassesSortedByScore) {
  REQUIRE_MODEL();
  YoloConfig config;
  // Yolo-Fastest calls the white horse a sheep (0.93; "horse" stays below 0.4): either
  // label is accepted there, as one box.
  config.classes = {"person", "dog", "horse", "sheep"};
  YoloDetector yolo(config);
  const Detections2D out = yolo.detect(personImage());
  int persons = 0, dogs = 0, horses = 0;
  for (std::size_t i = 0; i < out.boxes.size(); ++i) {
    const Detection2D& d = out.boxes[i];
    if (i > 0) {
      EXPECT_GE(out.boxes[i - 1].score, d.score);
    }
    EXPECT_GE(d.score, config.confidence);
    const double cx = 0.5 * (d.box.x1 + d.box.x2), cy = 0.5 * (d.box.y1 + d.box.y2);
    if (d.label == "person") {
      ++persons;
    } else if (d.label == "dog") {
      ++dogs;
      EXPECT_NEAR(cx, 135, 25);
      EXPECT_NEAR(cy, 305, 25);
    } else if (d.label == "horse" || d.label == "sheep") {
      ++horses;
      EXPECT_NEAR(cx, 505, 30);
      EXPECT_NEAR(cy, 240, 30);
    } else {
      ADD_FAILURE() << "unexpected label " << d.label;
    }
  }
  EXPECT_EQ(persons, 1);
  EXPECT_EQ(dogs, 1);
  EXPECT_EQ(horses, 1);
}

TEST(YoloDetector, IsDeterministicAndQuietOnBlankImages) {
  REQUIRE_MODEL();
  YoloDetector yolo;
  const Detections2D a = yolo.detect(personImage());
  const Detections2D b = yolo.detect(personImage());
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_EQ(a.boxes[i].box.x1, b.boxes[i].box.x1);
    EXPECT_EQ(a.boxes[i].box.y2, b.boxes[i].box.y2);
    EXPECT_EQ(a.boxes[i].score, b.boxes[i].score);
  }
  const ColorImage grey{1.0, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(90))};
  EXPECT_TRUE(yolo.detect(grey).boxes.empty());
  // Extreme shapes give a defined (empty or in-image) result.
  for (const cv::Size& s : {cv::Size(1, 1), cv::Size(3, 2000), cv::Size(2000, 3)}) {
    const Detections2D out = yolo.detect({0.0, cv::Mat(s, CV_8UC3, cv::Scalar(20, 200, 90))});
    for (const Detection2D& d : out.boxes) {
      EXPECT_GE(d.box.x1, 0);
      EXPECT_LE(d.box.x2, s.width);
      EXPECT_GE(d.box.y1, 0);
      EXPECT_LE(d.box.y2, s.height);
    }
  }
}

// color.threads: OpenCV splits the network's layers over threads; each output is computed
// the same way whichever thread does it, so the boxes are the same to the last bit.
TEST(YoloDetector, OpenCvThreadsGiveTheSameBoxes) {
  REQUIRE_MODEL();
  const int before = cv::getNumThreads();
  std::vector<Detections2D> outs;
  for (const int threads : {1, 2}) {
    YoloConfig config;
    config.classes = {"person", "dog", "sheep"};
    config.threads = threads;
    YoloDetector yolo(config);
    EXPECT_EQ(cv::getNumThreads(), threads);
    outs.push_back(yolo.detect(personImage()));
  }
  cv::setNumThreads(before);  // process-wide
  ASSERT_EQ(outs[0].boxes.size(), 3u);
  ASSERT_EQ(outs[0].boxes.size(), outs[1].boxes.size());
  for (std::size_t i = 0; i < outs[0].boxes.size(); ++i) {
    const Detection2D &a = outs[0].boxes[i], &b = outs[1].boxes[i];
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.score, b.score);
    EXPECT_EQ(a.box.x1, b.box.x1);
    EXPECT_EQ(a.box.y1, b.box.y1);
    EXPECT_EQ(a.box.x2, b.box.x2);
    EXPECT_EQ(a.box.y2, b.box.y2);
  }
}

TEST(YoloDetector, RejectsImagesThatAreNotBgr8) {
  REQUIRE_MODEL();
  YoloDetector yolo;
  EXPECT_THROW(yolo.detect({0.0, cv::Mat()}), std::invalid_argument);
  for (int type : {CV_8UC1, CV_8UC4, CV_32FC3, CV_16UC3}) {
    try {
      yolo.detect({0.0, cv::Mat(48, 64, type, cv::Scalar::all(0))});
      ADD_FAILURE() << "no exception for type " << type;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("CV_8UC3"), std::string::npos) << e.what();
    }
  }
}

TEST(YoloDetector, RejectsBadConfig) {
  YoloConfig config;
  config.input_size = 300;  // not a multiple of 32: checked before any file is read
  EXPECT_THROW(YoloDetector{config}, std::invalid_argument);
  config.input_size = 320;
  config.confidence = 1.5;
  EXPECT_THROW(YoloDetector{config}, std::invalid_argument);
}

}  // namespace
}  // namespace lvdot
