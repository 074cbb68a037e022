#pragma once
/// A small Nelder-Mead simplex minimiser (Lagarias et al. 1998 coefficients) with box bounds
/// (points are clamped into the box), used by plant identification and gain tuning.

#include <functional>
#include <vector>

namespace orchard::replay {

struct NelderMeadConfig {
  int max_evaluations = 200;
  double tolerance = 1e-6;   ///< stop when the simplex's cost spread falls below this
};

struct NelderMeadResult {
  std::vector<double> x;
  double cost = 0.0;
  int evaluations = 0;
  bool converged = false;
};

/// Minimises f from x0 with initial step sizes `step`, inside [lower, upper].
NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                             std::vector<double> x0, const std::vector<double>& step,
                             const std::vector<double>& lower, const std::vector<double>& upper,
                             const NelderMeadConfig& config = {});

}  // namespace orchard::replay
