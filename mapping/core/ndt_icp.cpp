#include "mapping/core/odometry.hpp"
#include "mapping/core/registration.hpp"
#include "mapping/core/voxel.hpp"

#include <pcl/point_types.h>
#include <pcl/registration/ndt.h>

#include <algorithm>
#include <optional>

namespace orchard::mapping {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const PointCloud& pts) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) (*cloud)[i].getVector3fMap() = pts[i];
  return cloud;
}

using Ndt = pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>;

/// One NDT pass from `guess`; the guess comes back unchanged when NDT does not converge.
Eigen::Isometry3d run_ndt(Ndt& ndt, const pcl::PointCloud<pcl::PointXYZ>::Ptr& source,
                          const Eigen::Isometry3d& guess) {
  ndt.setInputSource(source);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  ndt.align(aligned, guess.matrix().cast<float>());
  if (!ndt.hasConverged()) return guess;
  const Eigen::Matrix4d m = ndt.getFinalTransformation().cast<double>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Re-orthonormalise: the float matrix drifts slightly from SO(3).
  T.linear() = Eigen::Quaterniond(Eigen::Matrix3d(m.topLeftCorner<3, 3>())).normalized()
                   .toRotationMatrix();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

}  // namespace

struct NdtIcpMatcher::Impl {
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt_coarse;
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
  std::optional<PointIndex> target_index;
  std::optional<FeatureMap> target_planes;
  /// NDT's voxel covariances are built on first use after a target change: with good
  /// odometry NDT is skipped and most local maps never need them.
  pcl::PointCloud<pcl::PointXYZ>::Ptr ndt_target;
  bool ndt_target_set = false;
  void ensure_ndt_target(bool coarse_pass) {
    if (ndt_target_set || !ndt_target) return;
    ndt.setInputTarget(ndt_target);
    if (coarse_pass) ndt_coarse.setInputTarget(ndt_target);
    ndt_target_set = true;
  }
};

NdtIcpMatcher::NdtIcpMatcher(NdtIcpConfig cfg) : cfg_(cfg), impl_(new Impl) {
  for (auto* ndt : {&impl_->ndt_coarse, &impl_->ndt}) {
    ndt->setStepSize(cfg_.ndt_step_size_m);
    ndt->setTransformationEpsilon(cfg_.ndt_epsilon);
    ndt->setMaximumIterations(cfg_.ndt_max_iterations);
  }
  impl_->ndt.setResolution(static_cast<float>(cfg_.ndt_resolution_m));
  if (cfg_.ndt_coarse_resolution_m > 0)
    impl_->ndt_coarse.setResolution(static_cast<float>(cfg_.ndt_coarse_resolution_m));
}

NdtIcpMatcher::~NdtIcpMatcher() = default;
NdtIcpMatcher::NdtIcpMatcher(NdtIcpMatcher&&) noexcept = default;
NdtIcpMatcher& NdtIcpMatcher::operator=(NdtIcpMatcher&&) noexcept = default;

void NdtIcpMatcher::set_target(const PointCloud& target_map) {
  impl_->target_index.emplace(target_map);
  if (cfg_.plane_refine_iterations > 0) impl_->target_planes.emplace(PointCloud{}, target_map);
  impl_->ndt_target.reset();
  impl_->ndt_target_set = false;
  if (!cfg_.use_ndt || target_map.empty()) return;
  impl_->ndt_target = to_pcl(target_map);
}

bool NdtIcpMatcher::has_target() const {
  return impl_->target_index && !impl_->target_index->empty();
}

RegistrationResult NdtIcpMatcher::align(const PointCloud& source, const Eigen::Isometry3d& guess,
                                        bool guess_is_good) const {
  if (!has_target()) {
    RegistrationResult none;
    none.T_target_source = guess;
    none.failure = "no_target";
    return none;
  }
  Eigen::Isometry3d start = guess;
  // The coarser clouds are filtered from the finer one (one pass over the full scan).
  const PointCloud fine = voxel_downsample(source, cfg_.icp_source_voxel_m);
  if (cfg_.use_ndt && !(guess_is_good && cfg_.skip_ndt_with_good_guess)) {
    const auto coarse = to_pcl(cfg_.source_voxel_m > cfg_.icp_source_voxel_m
                                   ? voxel_downsample(fine, cfg_.source_voxel_m)
                                   : voxel_downsample(source, cfg_.source_voxel_m));
    impl_->ensure_ndt_target(cfg_.ndt_coarse_resolution_m > 0);
    if (cfg_.ndt_coarse_resolution_m > 0) start = run_ndt(impl_->ndt_coarse, coarse, start);
    start = run_ndt(impl_->ndt, coarse, start);
  }
  const PointCloud polish_src = cfg_.plane_refine_voxel_m == cfg_.icp_source_voxel_m
                                    ? fine
                                    : voxel_downsample(source, cfg_.plane_refine_voxel_m);
  IcpConfig icp = cfg_.icp;
  if (guess_is_good && cfg_.skip_ndt_with_good_guess)
    icp.max_iterations = std::max(1, std::min(icp.max_iterations, cfg_.icp_iterations_with_good_guess));
  RegistrationResult res = icp_svd(fine, *impl_->target_index, start, icp);
  // A capped ICP (few iterations per scan) is still a usable start for the polish.
  const bool capped = !res.converged && res.failure == "not_converged";
  if ((!res.converged && !capped) || cfg_.plane_refine_iterations <= 0) return res;
  OdometryConfig pc;
  pc.max_iterations = cfg_.plane_refine_iterations;
  pc.reassociate_every = 2;
  pc.max_plane_fit_error_m = 0.1;
  pc.huber_delta_m = 0.1;
  const OdometryResult polish =
      match_features(PointCloud{}, polish_src,
                     *impl_->target_planes, res.T_target_source, pc);
  if (polish.failure.empty() &&
      (polish.T_prev_curr.translation() - res.T_target_source.translation()).norm() <
          cfg_.icp.inlier_distance_m)
  {
    res.T_target_source = polish.T_prev_curr;
    res.converged = true;
    res.failure.clear();
  }
  return res;
}

}  // namespace orchard::mapping
