#include "lvdot/eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace lvdot {

namespace {

// Fixed-point number right-aligned in `width` columns; "-" for NaN or infinity.
std::string num(double v, int width, int decimals = 3) {
  char buf[64];
  if (std::isfinite(v))
    std::snprintf(buf, sizeof buf, "%*.*f", width, decimals, v);
  else
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  return buf;
}

std::string integer(long v, int width) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%*ld", width, v);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

std::string rightAlign(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

// Column header like "F1@0.3", right-aligned in `width` columns.
std::string header(const char* metric, double tau, int width) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s@%.1f", metric, tau);
  return rightAlign(buf, width);
}

}  // namespace

std::string formatTable(const EvalResult& r) {
  std::string out = "  IoU      P      R     F1  pos err (m)      TP      FP      FN\n";
  for (const ThresholdResult& t : r.main) {
    out += num(t.iou, 5, 2) + num(t.precision, 7) + num(t.recall, 7) + num(t.f1, 7) +
           num(t.position_error, 13) + integer(t.tp, 8) + integer(t.fp, 8) + integer(t.fn, 8) +
           "\n";
  }
  out += "MOTA (IoU " + num(r.mot_iou, 0, 2) + ") " + num(r.mota, 0) + "  ID switches " +
         std::to_string(r.id_switches) + "  fragmentations " +
         std::to_string(r.tracks.fragmentations) + "\n";
  out += std::to_string(r.tracks.truth_tracks) +
         " truth tracks: " + std::to_string(r.tracks.mostly_tracked) + " mostly tracked, " +
         std::to_string(r.tracks.partially_tracked) + " partially tracked, " +
         std::to_string(r.tracks.mostly_lost) + " mostly lost\n";
  // AssA at alpha 0.5 beside the mean: the association of boxes that overlap well.
  const HotaAlpha* half = findAlpha(r.hota, 0.5);
  const double assa_half = half && std::isfinite(r.hota.assa) ? half->assa() : std::nan("");
  out += "HOTA " + num(r.hota.hota, 0) + "  DetA " + num(r.hota.deta, 0) + "  AssA " +
         num(r.hota.assa, 0) + "  (AssA@0.5 " + num(assa_half, 0) + ")\n";
  out += std::to_string(r.frames) + " truth frames (" + std::to_string(r.frames_without_output) +
         " without output), " + std::to_string(r.gt_objects) + " observable objects\n";
  return out;
}

std::string formatComparison(const std::vector<std::pair<std::string, EvalResult>>& rows) {
  if (rows.empty()) return "";
  std::size_t name_width = 6;
  for (const auto& row : rows) name_width = std::max(name_width, row.first.size() + 2);
  std::vector<double> taus;
  for (const ThresholdResult& t : rows.front().second.main) taus.push_back(t.iou);

  std::string out = pad("method", name_width);
  for (double tau : taus) out += header("P", tau, 7) + header("R", tau, 7) + header("F1", tau, 8);
  for (double tau : taus) out += header("err", tau, 9);
  out += rightAlign("MOTA", 8) + rightAlign("IDSW", 7) + "\n";

  const double nan = std::nan("");
  for (const auto& [name, result] : rows) {
    out += pad(name, name_width);
    for (double tau : taus) {
      const ThresholdResult* t = findThreshold(result, tau);
      out += num(t ? t->precision : nan, 7) + num(t ? t->recall : nan, 7) + num(t ? t->f1 : nan, 8);
    }
    for (double tau : taus) {
      const ThresholdResult* t = findThreshold(result, tau);
      out += num(t ? t->position_error : nan, 9);
    }
    out += num(result.mota, 8) + integer(result.id_switches, 7) + "\n";
  }
  return out;
}

}  // namespace lvdot
