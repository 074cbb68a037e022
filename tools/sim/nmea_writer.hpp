#pragma once
/// NMEA 0183 sentences of a dual-antenna RTK receiver: GGA, RMC, VTG, GST, HDT.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tools/sim/rtk_receiver.hpp"

namespace orchard::sim {

struct NmeaOptions {
  std::string talker = "GN";         ///< talker ID of GGA/RMC/VTG/GST/HDT
  double geoid_separation_m = 0.0;   ///< GGA field 11: ellipsoid minus geoid [m]
  int station_id = 1;                ///< GGA differential reference station ID
};

/// "*HH" checksum of the characters between '$' and '*' (exclusive).
uint8_t nmea_checksum(const std::string& body);
/// "$" + body + "*HH\r\n".
std::string nmea_frame(const std::string& body);

/// The sentences of one epoch, each framed with checksum and CRLF, in receiver order
/// (GGA, RMC, VTG, GST, HDT). `utc_us` is the epoch's UTC time [us since 1970].
std::vector<std::string> nmea_sentences(const RtkEpoch& epoch, int64_t utc_us,
                                        const NmeaOptions& options = {});

/// A burst of line noise for the garbage fault: random bytes, sometimes a torn sentence
/// start or a sentence with a wrong checksum; never a valid sentence.
std::string garbage_burst(std::mt19937_64& rng);

}  // namespace orchard::sim
