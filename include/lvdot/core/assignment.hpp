#pragma once
// Optimal one-to-one assignment (Hungarian method) on a rectangular cost matrix.
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace lvdot {

// Minimises the summed cost over pairs (row, col), each row and column used at most once.
// Entries >= `forbidden` (or non-finite) may never be paired. Returns the chosen pairs,
// sorted by row. Rows or columns left without an allowed partner stay unpaired.
std::vector<std::pair<int, int>> solveAssignment(const Eigen::MatrixXd& cost, double forbidden);

// As solveAssignment, but leaving a row and a column both unpaired costs `unpaired`: a pair
// is chosen only where it costs less than that, and the pairs' summed cost plus `unpaired`
// for each row-column pair left out is the least possible. solveAssignment instead takes
// the most pairs first: two poor pairs there beat one good pair and two left out.
std::vector<std::pair<int, int>> solveAssignmentOptional(const Eigen::MatrixXd& cost,
                                                         double forbidden, double unpaired);

}  // namespace lvdot
