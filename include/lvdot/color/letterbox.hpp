#pragma once
// Letterboxing: fit an image into a square network input keeping its aspect ratio, padding
// the rest with grey, and map points between the two (YOLO's input convention); and the
// network's input blob made from it.
#include <opencv2/core.hpp>

namespace lvdot {

// Darknet pads with 0.5 grey (its letterbox_image), so its weights are trained on that.
inline constexpr int kLetterboxGrey = 127;

// Where the resized image sits inside the size × size input. Separate x and y scales hold
// the exact ratios after the resized width and height were rounded to whole pixels.
struct Letterbox {
  int size = 0;                     // side of the square network input, pixels
  double scale_x = 1, scale_y = 1;  // input pixels per image pixel
  int pad_x = 0, pad_y = 0;         // offset of the resized image inside the input
  int width = 0, height = 0;        // size of the resized image inside the input

  // Image pixel → network input pixel, and back.
  cv::Point2d toInput(const cv::Point2d& p) const;
  cv::Point2d toImage(const cv::Point2d& q) const;
};

// The letterbox of an image of `image_size` into a size × size input (size > 0). A tiny
// image side still gets at least one pixel, so odd inputs give a defined result.
Letterbox letterboxFor(const cv::Size& image_size, int size);

// The letterboxed image: `image` resized by `box` (bilinear, as darknet) centred on a grey
// size × size canvas of the same type.
cv::Mat letterboxImage(const cv::Mat& image, const Letterbox& box, int grey = kLetterboxGrey);
// The same into `canvas`, whose memory is reused when it already has the size and type
// (a detector's per-frame buffer: no allocation, no page faults).
void letterboxInto(const cv::Mat& image, const Letterbox& box, cv::Mat& canvas,
                   int grey = kLetterboxGrey);

// A CV_8UC3 BGR image as a 1 × 3 × rows × cols CV_32F blob of RGB planes scaled by 1/255,
// in one pass and into `blob`'s memory when it has the shape: bit for bit what
// cv::dnn::blobFromImage(bgr, 1 / 255.0, {}, {}, swapRB = true) gives, without its
// intermediate float image, channel copies and zero fills.
void rgbBlobInto(const cv::Mat& bgr, cv::Mat& blob);

}  // namespace lvdot
