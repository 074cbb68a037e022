#include "mapping/core/odometry.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace orchard::mapping {

struct FeatureMap::Impl {
  PointIndex edges;
  PointIndex planes;
};

FeatureMap::FeatureMap(PointCloud edges, PointCloud planes)
    : impl_(new Impl{PointIndex(std::move(edges)), PointIndex(std::move(planes))}) {}
FeatureMap::~FeatureMap() = default;
FeatureMap::FeatureMap(FeatureMap&&) noexcept = default;
FeatureMap& FeatureMap::operator=(FeatureMap&&) noexcept = default;

namespace {

/// A source point tied to a line (Eq. 2: P = I - u u^T) or plane (Eq. 3: P = n n^T) of the
/// target: residual e = P (q - m), with q = T p.
struct Association {
  Eigen::Vector3d p;       ///< source point
  Eigen::Vector3d m;       ///< a point on the line / plane
  Eigen::Matrix3d P;       ///< projector onto the residual directions
};

constexpr int kMaxKnn = 32;

/// Mean and covariance of the k nearest target points of q (no allocation: ids is k long).
bool fit_neighbourhood(const PointIndex& index, const Eigen::Vector3f& q, const OdometryConfig& cfg,
                       Eigen::Vector3d* mean, Eigen::Matrix3d* cov, std::vector<int>& ids) {
  float d2[kMaxKnn];
  const int k = std::clamp(cfg.knn, 1, kMaxKnn);
  ids.resize(static_cast<size_t>(k));
  const int found = index.knn(q, k, ids.data(), d2);
  if (found < k) return false;
  const float max2 = static_cast<float>(cfg.max_neighbour_dist_m * cfg.max_neighbour_dist_m);
  for (int i = 0; i < found; ++i)
    if (d2[i] > max2) return false;
  *mean = Eigen::Vector3d::Zero();
  for (int id : ids) *mean += index.points()[static_cast<size_t>(id)].cast<double>();
  *mean /= found;
  *cov = Eigen::Matrix3d::Zero();
  for (int id : ids) {
    const Eigen::Vector3d d = index.points()[static_cast<size_t>(id)].cast<double>() - *mean;
    *cov += d * d.transpose();
  }
  *cov /= found;
  return true;
}

void associate(const PointCloud& edges, const PointCloud& planes, const FeatureMap::Impl& map,
               const Eigen::Isometry3d& T, const OdometryConfig& cfg,
               std::vector<Association>& out, int* n_edges, int* n_planes) {
  out.clear();
  *n_edges = *n_planes = 0;
  std::vector<int> ids;
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  for (const auto& pf : edges) {
    const Eigen::Vector3d p = pf.cast<double>();
    if (!fit_neighbourhood(map.edges, (T * p).cast<float>(), cfg, &mean, &cov, ids)) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);  // closed form for 3x3 (the iterative QR costs ~4x more)
    if (es.eigenvalues()(2) < cfg.line_eigen_ratio * es.eigenvalues()(1)) continue;
    const Eigen::Vector3d u = es.eigenvectors().col(2);
    out.push_back({p, mean, Eigen::Matrix3d::Identity() - u * u.transpose()});
    ++*n_edges;
  }
  for (const auto& pf : planes) {
    const Eigen::Vector3d p = pf.cast<double>();
    if (!fit_neighbourhood(map.planes, (T * p).cast<float>(), cfg, &mean, &cov, ids)) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    const Eigen::Vector3d n = es.eigenvectors().col(0);
    bool flat = true;
    for (int id : ids)
      if (std::abs(n.dot(map.planes.points()[static_cast<size_t>(id)].cast<double>() - mean)) >
          cfg.max_plane_fit_error_m)
        flat = false;
    if (!flat) continue;
    out.push_back({p, mean, n * n.transpose()});
    ++*n_planes;
  }
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// One Gauss-Newton step on the fixed associations (left perturbation, Huber weights).
Eigen::Matrix<double, 6, 1> gauss_newton_step(const std::vector<Association>& as,
                                              const Eigen::Isometry3d& T, double huber,
                                              double* rms) {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  double sq = 0.0;
  for (const auto& a : as) {
    const Eigen::Vector3d q = T * a.p;
    const Eigen::Vector3d e = a.P * (q - a.m);
    const double norm = e.norm();
    sq += norm * norm;
    const double w = norm <= huber ? 1.0 : huber / norm;
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>() = -a.P * skew(q);  // d(exp(w) q)/dw = -[q]x
    J.rightCols<3>() = a.P;
    H += w * J.transpose() * J;
    g += w * J.transpose() * e;
  }
  *rms = as.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(as.size()));
  return H.ldlt().solve(-g);
}

}  // namespace

OdometryResult match_features(const PointCloud& edges, const PointCloud& planes,
                              const FeatureMap& target, const Eigen::Isometry3d& guess,
                              const OdometryConfig& cfg) {
  OdometryResult res;
  Eigen::Isometry3d T = guess;
  std::vector<Association> as;
  const int every = std::max(1, cfg.reassociate_every);
  int since_association = every;
  for (int it = 0; it < cfg.max_iterations; ++it) {
    if (since_association >= every) {
      associate(edges, planes, target.impl(), T, cfg, as, &res.edge_matches, &res.plane_matches);
      since_association = 0;
      if (static_cast<int>(as.size()) < cfg.min_matches) {
        res.failure = "too_few_matches";
        res.T_prev_curr = T;
        return res;
      }
    }
    const bool fresh = since_association == 0;
    ++since_association;
    const Eigen::Matrix<double, 6, 1> dx = gauss_newton_step(as, T, cfg.huber_delta_m,
                                                             &res.rms_residual_m);
    if (!dx.allFinite() || dx.norm() > 1.0) {
      res.failure = "diverged";  // degenerate normal equations: keep the guess
      res.T_prev_curr = guess;
      return res;
    }
    const Eigen::Vector3d w = dx.head<3>();
    const Eigen::Matrix3d dR =
        w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                     : Eigen::Matrix3d::Identity();
    T.linear() = dR * T.linear();
    T.translation() = dR * T.translation() + dx.tail<3>();
    res.iterations = it + 1;
    if (dx.norm() < cfg.converged_update) {
      // Converged right after new fits: done. Otherwise fit again before stopping.
      if (fresh) {
        res.converged = true;
        break;
      }
      since_association = every;
    }
  }
  if (!res.converged && res.iterations == cfg.max_iterations) res.converged = true;
  res.T_prev_curr = T;
  return res;
}

FeatureOdometry::FeatureOdometry(OdometryConfig cfg) : cfg_(cfg) {}
FeatureOdometry::~FeatureOdometry() = default;

OdometryResult FeatureOdometry::process(const FeatureSet& f, const Eigen::Isometry3d& guess) {
  OdometryResult res;
  if (previous_) {
    res = match_features(f.sharp, f.flat, *previous_, guess, cfg_);
  } else {
    res.converged = true;
  }
  previous_ = std::make_unique<FeatureMap>(f.less_sharp, f.less_flat);
  return res;
}

}  // namespace orchard::mapping
