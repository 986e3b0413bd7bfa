#pragma once
// det2d.jsonl (docs/formats.md §2): an outside color detector's 2D boxes, one line per color
// frame, `{"stamp": s, "boxes": [[x1, y1, x2, y2, score, "person"], ...]}` in image pixels.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

struct Det2dReadResult {
  std::vector<Detections2D> frames;   // the good lines, by stamp (ties in file order)
  long lines = 0;                     // non-blank lines seen
  long skipped = 0;                   // bad lines dropped
  std::vector<std::string> warnings;  // "PATH:LINE: reason", the first max_warnings only
};

// Reads det2d.jsonl for color images of the given sizes, one [width, height] per camera
// (each > 0, at least one camera, else std::invalid_argument). A line may name its camera
// by index with "camera" (lvdot's extension of docs/formats.md §2; without it, camera 0).
// Throws std::runtime_error naming the path if it cannot be opened. A bad line is skipped
// whole and counted: not a JSON object; "stamp" missing or not a finite number, or not
// greater than the previous good frame's of its camera; "camera" not a whole number of a
// listed camera; "boxes" not an array; a box not [x1, y1, x2, y2, score, label] (at least 6
// elements, extra ones ignored) with finite numbers and a string label; x2 < x1 or
// y2 < y1; a corner more than 1 px outside the image. A corner outside by at most 1 px
// (rounding of another tool) is clipped. Blank lines are ignored.
Det2dReadResult readDet2d(const std::string& path, const std::vector<std::array<int, 2>>& sizes,
                          std::size_t max_warnings = 10);
// One camera of image_width × image_height pixels.
Det2dReadResult readDet2d(const std::string& path, int image_width, int image_height,
                          std::size_t max_warnings = 10);

// Replayed 2D boxes joining a message stream in stamp order (`lvdot run --det2d`, the node's
// ~det2d): before each message, the frames stamped at or before it; at the end the rest.
// Each frame is handed out once, in the file's stamp order.
class Det2dReplay {
 public:
  Det2dReplay() = default;
  explicit Det2dReplay(std::vector<Detections2D> frames) : frames_(std::move(frames)) {}
  // `take(frame)` for each frame not yet handed out with stamp <= `stamp`.
  template <class Take>
  void until(double stamp, Take&& take) {
    while (next_ < frames_.size() && frames_[next_].stamp <= stamp) take(frames_[next_++]);
  }
  template <class Take>
  void rest(Take&& take) {
    while (next_ < frames_.size()) take(frames_[next_++]);
  }
  std::size_t size() const { return frames_.size(); }

 private:
  std::vector<Detections2D> frames_;
  std::size_t next_ = 0;
};

// One det2d.jsonl line (no trailing newline). Numbers are written in their shortest
// round-trip form, so readDet2d gives back the same stamps and boxes bit for bit.
// A non-finite value is written as null (and readDet2d rejects that line). "camera" is
// written only for cameras other than 0, so one-camera files are exactly docs/formats.md's.
std::string toDet2dLine(const Detections2D& frame);

}  // namespace lvdot
