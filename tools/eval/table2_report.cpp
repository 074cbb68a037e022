#include "tools/eval/table2_report.hpp"

#include <cmath>
#include <cstdio>

#include "common/angles.hpp"

namespace orchard::eval {
namespace {

using common::SegmentKind;

std::string cell(double v, int width = 8) {
  char buf[32];
  if (v < 0.0) std::snprintf(buf, sizeof(buf), "%*s", width, "-");
  else std::snprintf(buf, sizeof(buf), "%*.4f", width, v);
  return buf;
}

std::string line(const std::string& name, const SegmentStats& s, MeanMax paper, MeanMax target,
                 bool show_target) {
  char head[128];
  std::snprintf(head, sizeof(head), "  %-16s", name.c_str());
  std::string out = head;
  out += cell(s.samples ? s.mean_abs_lateral_m : -1) + cell(s.samples ? s.max_abs_lateral_m : -1);
  out += "  |" + cell(paper.mean_m) + cell(paper.max_m);
  out += "  |" + (show_target ? cell(target.mean_m) + cell(target.max_m) : cell(-1) + cell(-1));
  if (show_target && s.samples) {
    const bool ok = (target.mean_m < 0 || s.mean_abs_lateral_m <= target.mean_m) &&
                    s.max_abs_lateral_m <= target.max_m;
    out += ok ? "  met " : "  MISS";
  } else {
    out += "      ";
  }
  char tail[128];
  std::snprintf(tail, sizeof(tail), "  |%7.2f%7.2f  |%7.1f\n",
                common::rad_to_deg(s.mean_abs_heading_rad), common::rad_to_deg(s.max_abs_heading_rad),
                s.time_s);
  return out + tail;
}

}  // namespace

PathStyle path_style_from_string(const std::string& name) {
  if (name == "comb") return PathStyle::kComb;
  if (name == "smooth") return PathStyle::kSmooth;
  return PathStyle::kOther;
}

MeanMax paper_value(PathStyle style, SegmentKind kind, bool overall) {
  if (style == PathStyle::kComb) {
    if (overall) return {0.0300, 1.0};
    return kind == SegmentKind::kHeadlandTurn ? MeanMax{0.2580, 1.0} : MeanMax{0.0162, 0.0505};
  }
  if (style == PathStyle::kSmooth) {
    if (overall) return {0.0176, 0.1768};
    return kind == SegmentKind::kHeadlandTurn ? MeanMax{0.1081, 0.1768} : MeanMax{0.0157, 0.0457};
  }
  return {-1.0, -1.0};
}

MeanMax target_value(SegmentKind kind, bool overall) {
  if (overall) return {-1.0, 0.10};
  return kind == SegmentKind::kHeadlandTurn ? MeanMax{0.05, 0.10} : MeanMax{0.010, 0.04};
}

bool meets_targets(const TrackingStats& s) {
  const MeanMax row = target_value(SegmentKind::kRow, false);
  const MeanMax turn = target_value(SegmentKind::kHeadlandTurn, false);
  const MeanMax all = target_value(SegmentKind::kRow, true);
  return s.ok && s.row.mean_abs_lateral_m <= row.mean_m && s.row.max_abs_lateral_m <= row.max_m &&
         s.turn.mean_abs_lateral_m <= turn.mean_m && s.turn.max_abs_lateral_m <= turn.max_m &&
         s.overall.max_abs_lateral_m <= all.max_m;
}

std::string format_table2(const std::vector<Table2Run>& runs) {
  std::string out =
      "Table 2: lateral deviation of the true position from the path [m]\n"
      "  segment           measured        |  paper (field)    |  target (smooth)        |"
      " heading [deg] | time\n"
      "                      mean     max  |    mean     max   |    mean     max         |"
      "   mean    max |  [s]\n";
  for (const Table2Run& r : runs) {
    const bool targets = r.style == PathStyle::kSmooth;
    out += r.label + (r.stats.ok ? "" : "  (" + r.stats.message + ")") + "\n";
    out += line("straight rows", r.stats.row, paper_value(r.style, SegmentKind::kRow, false),
                target_value(SegmentKind::kRow, false), targets);
    out += line("headland U-turn", r.stats.turn,
                paper_value(r.style, SegmentKind::kHeadlandTurn, false),
                target_value(SegmentKind::kHeadlandTurn, false), targets);
    if (r.stats.transit.samples > 0) {
      out += line("transit", r.stats.transit, {-1, -1}, {-1, -1}, false);
    }
    out += line("overall", r.stats.overall, paper_value(r.style, SegmentKind::kRow, true),
                target_value(SegmentKind::kRow, true), targets);
    char tail[160];
    std::snprintf(tail, sizeof(tail), "  reached %.2f of %.2f m, final position %.3f m from the end\n",
                  r.stats.progress_m, r.stats.path_length_m, r.stats.end_distance_m);
    out += tail;
  }
  return out;
}

}  // namespace orchard::eval
