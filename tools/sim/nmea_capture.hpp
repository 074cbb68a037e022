#pragma once
/// A raw receiver capture replayed at its recorded pace (orchard-sim --gnss-capture FILE): the
/// file is cut into lines (each with its line end, bytes kept verbatim, non-NMEA bytes too) and
/// each line is due at the UTC time of day its sentence carries (GGA, GNS, RMC, GST, ZDA:
/// field 1; GLL: field 5), relative to the first timed line. A line without a time is due with
/// the line before it; lines before the first time are due at 0. Midnight wraps forward.

#include <string>
#include <string_view>
#include <vector>

namespace orchard::sim {

struct CaptureLine {
  std::string bytes;    ///< verbatim, including the line end
  double due_s = 0.0;   ///< since the first timed line, at recorded pace [s]
};

/// The UTC seconds of day an NMEA line carries, or a negative number when it carries none.
double nmea_utc_seconds(std::string_view line);

/// Cuts a capture into paced lines (pure; orchard-sim reads the file).
std::vector<CaptureLine> pace_capture(std::string_view bytes);

}  // namespace orchard::sim
