#pragma once
/// Table 2 of the paper (average / maximum lateral deviation per segment kind), printed with
/// the paper's field numbers and this project's targets beside the measured ones.

#include <string>
#include <vector>

#include "tools/eval/tracking_stats.hpp"

namespace orchard::eval {

/// Which of the paper's two paths a run followed.
enum class PathStyle { kComb, kSmooth, kOther };

/// "comb" / "smooth" / anything else.
PathStyle path_style_from_string(const std::string& name);

struct Table2Run {
  std::string label;      ///< e.g. "smooth, 10 Hz, in-process"
  PathStyle style = PathStyle::kOther;
  TrackingStats stats;
};

/// Mean / max lateral deviation [m] of one table cell.
struct MeanMax {
  double mean_m = 0.0;
  double max_m = 0.0;
};

/// The paper's Table 2 (field): straight, U-turn, overall.
MeanMax paper_value(PathStyle style, common::SegmentKind kind, bool overall);
/// The targets for the smooth path (mean absent for overall: negative).
MeanMax target_value(common::SegmentKind kind, bool overall);

/// True when a smooth-path run meets every target.
bool meets_targets(const TrackingStats& stats);

/// The table as text (fixed-width columns), one block per run.
std::string format_table2(const std::vector<Table2Run>& runs);

}  // namespace orchard::eval
