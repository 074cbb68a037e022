#include "tools/replay/bounded_minimize.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tools/replay/nelder_mead.hpp"

namespace orchard::replay {
namespace {

using Vec = std::vector<double>;
constexpr double kBadCost = 1e300;

const char* nlopt_result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time budget used";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff limited";
    case nlopt::FORCED_STOP: return "forced stop";
    default: return "failure";
  }
}

/// The free dimensions of the box and the maps between box units [0, 1] and x.
struct Scaling {
  Vec lo, hi, fixed;
  std::vector<std::size_t> free;
  Vec to_x(const Vec& u) const {
    Vec x = fixed;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const std::size_t i = free[k];
      x[i] = lo[i] + std::clamp(u[k], 0.0, 1.0) * (hi[i] - lo[i]);
    }
    return x;
  }
  Vec to_u(const Vec& x) const {
    Vec u;
    for (std::size_t i : free) u.push_back((x[i] - lo[i]) / (hi[i] - lo[i]));
    return u;
  }
};

/// The box's scaling, x0 clamped into it; throws std::invalid_argument for bad bounds.
Scaling box_scaling(const Vec& x0, const Vec& lower, const Vec& upper) {
  const std::size_t n = x0.size();
  if (n == 0 || lower.size() != n || upper.size() != n) {
    throw std::invalid_argument("bounded_minimize: x0 and bounds must have one size > 0");
  }
  Scaling s{lower, upper, Vec(n), {}};
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lower[i] <= upper[i])) {
      throw std::invalid_argument("bounded_minimize: lower > upper in dimension " +
                                  std::to_string(i));
    }
    s.fixed[i] = std::clamp(x0[i], lower[i], upper[i]);
    if (upper[i] > lower[i]) s.free.push_back(i);
  }
  return s;
}

/// BOBYQA (or SBPLX) over the unit box of the free dimensions from u0; the stop reason.
std::string minimize_with_nlopt(std::function<double(const Vec&)> cost_u, Vec u0,
                                const BoundedMinimizeConfig& config) {
  const std::size_t m = u0.size();
  // BOBYQA needs at least two variables; a single free gain goes to SBPLX.
  const bool bobyqa = config.method == BoundedMethod::kBobyqa && m >= 2;
  nlopt::opt opt(bobyqa ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, static_cast<unsigned>(m));
  opt.set_lower_bounds(Vec(m, 0.0));
  opt.set_upper_bounds(Vec(m, 1.0));
  opt.set_maxeval(config.max_evaluations);
  opt.set_xtol_abs(config.x_tolerance);
  opt.set_initial_step(config.initial_step_fraction);
  opt.set_min_objective(
      [](const Vec& u, Vec& /*grad: derivative-free*/, void* data) {
        return (*static_cast<std::function<double(const Vec&)>*>(data))(u);
      },
      &cost_u);
  double cost = 0.0;
  try {
    return nlopt_result_name(opt.optimize(u0, cost));
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff limited";
  } catch (const std::runtime_error& e) {  // NLopt's generic failure; best point is kept
    return std::string("nlopt failure: ") + e.what();
  }
}

}  // namespace

const char* method_name(BoundedMethod m) {
  switch (m) {
    case BoundedMethod::kNelderMead: return "nelder-mead";
    case BoundedMethod::kBobyqa: return "bobyqa";
    case BoundedMethod::kSbplx: return "sbplx";
  }
  return "?";
}

BoundedMethod parse_method(const std::string& name) {
  for (BoundedMethod m : {BoundedMethod::kNelderMead, BoundedMethod::kBobyqa,
                          BoundedMethod::kSbplx}) {
    if (name == method_name(m)) return m;
  }
  throw std::invalid_argument("unknown optimiser '" + name +
                              "' (expected nelder-mead, bobyqa or sbplx)");
}

BoundedMinimizeResult bounded_minimize(const std::function<double(const Vec&)>& f,
                                       const Vec& x0, const Vec& lower, const Vec& upper,
                                       const BoundedMinimizeConfig& config) {
  const Scaling s = box_scaling(x0, lower, upper);
  BoundedMinimizeResult res;
  res.x = s.fixed;
  res.cost = std::numeric_limits<double>::infinity();
  double worst_finite = 0.0;
  auto eval = [&](const Vec& x) {
    double c = f(x);
    // A non-finite cost becomes worse than anything seen but stays finite and of the same
    // scale, so BOBYQA's quadratic model is not wrecked by one huge value.
    if (std::isfinite(c)) {
      worst_finite = std::max(worst_finite, c);
    } else {
      c = std::min(kBadCost, 2.0 * std::abs(worst_finite) + 1.0);
    }
    ++res.evaluations;
    if (c < res.cost) {
      res.cost = c;
      res.x = x;
    }
    res.best_so_far.push_back(res.cost);
    return c;
  };
  if (s.free.empty() || config.max_evaluations <= 0) {
    if (config.max_evaluations > 0) eval(s.fixed);
    res.stop_reason = "no free dimension";
    return res;
  }
  const std::size_t m = s.free.size();
  if (config.method == BoundedMethod::kNelderMead) {
    const Vec step(m, config.initial_step_fraction);
    const NelderMeadResult nm = nelder_mead([&](const Vec& u) { return eval(s.to_x(u)); },
                                            s.to_u(s.fixed), step, Vec(m, 0.0), Vec(m, 1.0),
                                            {config.max_evaluations, 1e-5});
    res.stop_reason = nm.converged ? "simplex converged" : "evaluation budget used";
    return res;
  }
  res.stop_reason = minimize_with_nlopt([&](const Vec& u) { return eval(s.to_x(u)); },
                                        s.to_u(s.fixed), config);
  return res;
}

}  // namespace orchard::replay
