// What the table verbs share: table1 and table2 sweep algorithms, iteration budgets and seeds,
// read from the same options, with the same progress line on stderr.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "arguments.h"

namespace rrt_replanner::experiment {

// How a table reads its --iterations list.
enum class Budgets {
  kGrown,     // whole and increasing: one planner is grown through them in turn (table1)
  kSeparate,  // at least 1 each, whole parts, any order: each budget runs afresh (table2)
};

// --iterations a,b,... or the report's 1000, 2500, 5000.
std::vector<long> iterationBudgets(const Arguments& arguments, Budgets budgets);

// --algorithms a,b,... or `defaults` (the verb checks the names).
std::vector<std::string> algorithmList(const Arguments& arguments,
                                       const std::vector<std::string>& defaults);

// The whole part of `value`, a count of at least 1 (`option` names it in the error).
long positiveCount(double value, const std::string& option);

// run(seed) for each seed 0 .. seeds - 1, with the progress on stderr: "WHAT seed I/K",
// rewritten in place, and a line's end after the last.
void forEachSeed(const std::string& what, long seeds, const std::function<void(long)>& run);

}  // namespace rrt_replanner::experiment
