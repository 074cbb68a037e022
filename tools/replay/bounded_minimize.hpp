#pragma once
/// Bound-constrained minimisation for gain tuning through NLopt: BOBYQA (Powell's
/// derivative-free trust region on quadratic models, respects the box exactly) or SBPLX
/// (Rowan's subplex: Nelder-Mead on subspaces, robust on noisy objectives), or the project's
/// own Nelder-Mead (which clamps points into the box) for comparison. Variables are scaled to
/// [0, 1] inside the box; dimensions whose bounds coincide are held fixed.

#include <functional>
#include <string>
#include <vector>

namespace orchard::replay {

enum class BoundedMethod { kNelderMead, kBobyqa, kSbplx };

/// "nelder-mead", "bobyqa", "sbplx".
const char* method_name(BoundedMethod m);
/// Parses a method_name(); throws std::invalid_argument listing the choices.
BoundedMethod parse_method(const std::string& name);

struct BoundedMinimizeConfig {
  BoundedMethod method = BoundedMethod::kSbplx;  ///< best on the recorded runs (README)
  int max_evaluations = 20;
  double initial_step_fraction = 0.25;  ///< first step as a fraction of each box width
  double x_tolerance = 1e-4;            ///< stop when steps fall below this (box units)
};

struct BoundedMinimizeResult {
  std::vector<double> x;
  double cost = 0.0;
  int evaluations = 0;
  std::vector<double> best_so_far;   ///< best cost after each evaluation (convergence trace)
  std::string stop_reason;           ///< NLopt's result code or the Nelder-Mead outcome
};

/// Minimises f over [lower, upper] from x0 (clamped into the box). A non-finite cost counts
/// as twice the worst finite cost seen plus one (finite, so BOBYQA's model survives it).
/// Throws std::invalid_argument on inconsistent sizes or lower > upper.
BoundedMinimizeResult bounded_minimize(const std::function<double(const std::vector<double>&)>& f,
                                       const std::vector<double>& x0,
                                       const std::vector<double>& lower,
                                       const std::vector<double>& upper,
                                       const BoundedMinimizeConfig& config = {});

}  // namespace orchard::replay
