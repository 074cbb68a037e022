#pragma once
/// Place descriptor for loop closure: a ring x sector polar grid of the highest point above the
/// ground (scan-context style), compared by cosine similarity (Eq. 4).

#include "mapping/core/types.hpp"

#include <vector>

namespace orchard::mapping {

struct DescriptorConfig {
  int rings = 20;                  ///< radial bins
  int sectors = 60;                ///< azimuth bins
  double max_radius_m = 40.0;      ///< outer radius [m]
  double ground_offset_m = 0.0;    ///< added to z so the ground is ~0 (pipeline: base frame) [m]
};

struct PlaceDescriptor {
  int rings = 0;
  int sectors = 0;
  std::vector<float> cells;        ///< ring-major rings*sectors, max height above ground [m]
  std::vector<float> ring_key;     ///< rotation-invariant: per ring, mean of its cells [m]
};

/// Builds the descriptor from points in a gravity-aligned frame centred on the sensor.
PlaceDescriptor make_descriptor(const PointCloud& points, const DescriptorConfig& cfg);

/// Eq. (4): a.b / (|a| |b|); 0 when either is all zero. Sizes must agree.
double cosine_similarity(const std::vector<float>& a, const std::vector<float>& b);

struct DescriptorMatch {
  double similarity = 0.0;  ///< best cosine over sector shifts (Eq. 4 on the flattened grid)
  int sector_shift = 0;     ///< b shifted by this many sectors matches a
  double yaw_rad = 0.0;     ///< yaw of frame a in frame b implied by the shift [rad]
};

/// Best cosine similarity over all sector shifts of `b` against `a`.
DescriptorMatch compare_descriptors(const PlaceDescriptor& a, const PlaceDescriptor& b);

}  // namespace orchard::mapping
