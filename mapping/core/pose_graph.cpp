#include "mapping/core/pose_graph.hpp"

#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/graphslam/levmarq.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussianInf.h>

#include <stdexcept>
#include <vector>

namespace orchard::mapping {
namespace {

constexpr mrpt::graphs::TNodeID kAnchor = 1'000'000;  // fixed ENU origin for RTK factors

mrpt::poses::CPose3D to_mrpt(const Eigen::Isometry3d& T) {
  mrpt::math::CMatrixDouble44 m;
  m.asEigen() = T.matrix();
  return mrpt::poses::CPose3D(m);
}

Eigen::Isometry3d to_eigen(const mrpt::poses::CPose3D& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = p.getHomogeneousMatrixVal<mrpt::math::CMatrixDouble44>().asEigen();
  return T;
}

mrpt::poses::CPose3DPDFGaussianInf edge(const Eigen::Isometry3d& T, double sigma_t,
                                        double sigma_r) {
  mrpt::poses::CPose3DPDFGaussianInf e;
  e.mean = to_mrpt(T);
  e.cov_inv.setZero();
  for (int i = 0; i < 3; ++i) e.cov_inv(i, i) = 1.0 / (sigma_t * sigma_t);
  for (int i = 3; i < 6; ++i) e.cov_inv(i, i) = 1.0 / (sigma_r * sigma_r);
  return e;
}

}  // namespace

struct PoseGraph::Impl {
  mrpt::graphs::CNetworkOfPoses3DInf graph;
  struct Position {
    int node;
    Eigen::Vector3d p_enu, std_enu, lever;
  };
  std::vector<Position> positions;
  struct Attitude {
    int node;
    Eigen::Matrix3d R, info;
  };
  std::vector<Attitude> attitudes;
  int nodes = 0;
  int loops = 0;
};

PoseGraph::PoseGraph(PoseGraphConfig cfg) : cfg_(cfg), impl_(new Impl) { impl_->graph.root = 0; }
PoseGraph::~PoseGraph() = default;
PoseGraph::PoseGraph(PoseGraph&&) noexcept = default;
PoseGraph& PoseGraph::operator=(PoseGraph&&) noexcept = default;

int PoseGraph::add_node(const Eigen::Isometry3d& T) {
  const int id = impl_->nodes++;
  impl_->graph.nodes[static_cast<mrpt::graphs::TNodeID>(id)] = to_mrpt(T);
  return id;
}

void PoseGraph::add_odometry(int i, int j, const Eigen::Isometry3d& T_i_j) {
  if (i < 0 || j < 0 || i >= impl_->nodes || j >= impl_->nodes)
    throw std::invalid_argument("PoseGraph::add_odometry: unknown node");
  impl_->graph.insertEdge(static_cast<mrpt::graphs::TNodeID>(i),
                          static_cast<mrpt::graphs::TNodeID>(j),
                          edge(T_i_j, cfg_.odom_sigma_translation_m, cfg_.odom_sigma_rotation_rad));
}

void PoseGraph::add_loop(int i, int j, const Eigen::Isometry3d& T_i_j) {
  if (i < 0 || j < 0 || i >= impl_->nodes || j >= impl_->nodes)
    throw std::invalid_argument("PoseGraph::add_loop: unknown node");
  impl_->graph.insertEdge(static_cast<mrpt::graphs::TNodeID>(i),
                          static_cast<mrpt::graphs::TNodeID>(j),
                          edge(T_i_j, cfg_.loop_sigma_translation_m, cfg_.loop_sigma_rotation_rad));
  ++impl_->loops;
}

void PoseGraph::add_position(int node, const Eigen::Vector3d& p_enu_m,
                             const Eigen::Vector3d& std_enu_m, const Eigen::Vector3d& lever) {
  if (node < 0 || node >= impl_->nodes)
    throw std::invalid_argument("PoseGraph::add_position: unknown node");
  impl_->positions.push_back({node, p_enu_m, std_enu_m, lever});
}

void PoseGraph::add_attitude(int node, const Eigen::Matrix3d& R_map_lidar,
                             const Eigen::Matrix3d& info_lidar) {
  if (node < 0 || node >= impl_->nodes)
    throw std::invalid_argument("PoseGraph::add_attitude: unknown node");
  if (!R_map_lidar.allFinite() || !info_lidar.allFinite())
    throw std::invalid_argument("PoseGraph::add_attitude: not finite");
  impl_->attitudes.push_back({node, R_map_lidar, info_lidar});
}

void PoseGraph::set_pose(int node, const Eigen::Isometry3d& T) {
  impl_->graph.nodes[static_cast<mrpt::graphs::TNodeID>(node)] = to_mrpt(T);
}

Eigen::Isometry3d PoseGraph::pose(int node) const {
  return to_eigen(impl_->graph.nodes.at(static_cast<mrpt::graphs::TNodeID>(node)));
}

int PoseGraph::size() const { return impl_->nodes; }
int PoseGraph::loop_edges() const { return impl_->loops; }
int PoseGraph::position_factors() const { return static_cast<int>(impl_->positions.size()); }
int PoseGraph::attitude_factors() const { return static_cast<int>(impl_->attitudes.size()); }

PoseGraphReport PoseGraph::optimize() {
  PoseGraphReport rep;
  auto& g = impl_->graph;
  rep.nodes = impl_->nodes;
  if (impl_->nodes < 2 && impl_->positions.empty()) {
    rep.ok = impl_->nodes > 0;
    return rep;
  }
  const bool georef = !impl_->positions.empty();
  // RTK factors are anchor -> node edges: translation p - R lever, rotation = the current
  // estimate with a very weak weight. They are re-derived around each new estimate.
  const int passes = georef ? std::max(1, cfg_.gnss_relinearisations) : 1;
  mrpt::containers::yaml params = mrpt::containers::yaml::Map();
  params["max_iterations"] = static_cast<uint64_t>(cfg_.max_iterations);
  for (int pass = 0; pass < passes; ++pass) {
    mrpt::graphs::CNetworkOfPoses3DInf work = g;
    if (georef) {
      work.root = kAnchor;
      work.nodes[kAnchor] = mrpt::poses::CPose3D();
      for (const auto& pf : impl_->positions) {
        Eigen::Isometry3d meas = pose(pf.node);
        meas.translation() = pf.p_enu - meas.linear() * pf.lever;
        auto e = edge(meas, 1.0, cfg_.gnss_rotation_sigma_rad);
        for (int i = 0; i < 3; ++i)
          e.cov_inv(i, i) = 1.0 / std::max(1e-6, pf.std_enu[i] * pf.std_enu[i]);
        work.insertEdge(kAnchor, static_cast<mrpt::graphs::TNodeID>(pf.node), e);
      }
      // Attitude factors: the measured rotation at the current translation; the error is the
      // pseudo-log of (measurement^-1 * node), rotation part in the node's (LiDAR) frame.
      for (const auto& af : impl_->attitudes) {
        Eigen::Isometry3d meas = pose(af.node);
        meas.linear() = af.R;
        mrpt::poses::CPose3DPDFGaussianInf e;
        e.mean = to_mrpt(meas);
        // A floor of (1 km)^-2 and (1000 rad)^-2 on the free axes: MRPT's chi2 needs a
        // non-singular information matrix; this weak a pull moves nothing.
        e.cov_inv.setZero();
        for (int i = 0; i < 6; ++i) e.cov_inv(i, i) = 1e-6;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) e.cov_inv(3 + r, 3 + c) += af.info(r, c);
        work.insertEdge(kAnchor, static_cast<mrpt::graphs::TNodeID>(af.node), e);
      }
    } else {
      work.root = 0;
    }
    if (pass == 0) rep.initial_error = work.chi2();
    mrpt::graphslam::TResultInfoSpaLevMarq info{};
    mrpt::graphslam::optimize_graph_spa_levmarq(work, info, nullptr, params);
    rep.iterations += static_cast<int>(info.num_iters);
    rep.final_error = work.chi2();
    rep.edges = static_cast<int>(work.edgeCount());
    for (int n = 0; n < impl_->nodes; ++n) {
      const auto id = static_cast<mrpt::graphs::TNodeID>(n);
      g.nodes[id] = work.nodes[id];
    }
  }
  rep.ok = true;
  return rep;
}

}  // namespace orchard::mapping
