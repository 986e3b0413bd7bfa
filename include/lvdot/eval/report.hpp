#pragma once
// Plain-text tables of evaluation results, laid out like the LV-DOT paper's Table I.
#include <string>
#include <utility>
#include <vector>

#include "lvdot/eval/metrics.hpp"

namespace lvdot {

// One run: P / R / F1 / position error / TP / FP / FN per main threshold, then MOTA, ID
// switches, fragmentations and the mostly tracked / partially tracked / mostly lost
// counts, HOTA / DetA / AssA (and AssA at alpha 0.5). Undefined values (NaN) print as "-".
std::string formatTable(const EvalResult& result);

// One row per method or mode: P, R, F1 at each main threshold of the first result (looked
// up by IoU in every row; "-" when absent), the position error (m, mean centre distance
// of the true positives) at each, MOTA and ID switches.
std::string formatComparison(const std::vector<std::pair<std::string, EvalResult>>& rows);

}  // namespace lvdot
