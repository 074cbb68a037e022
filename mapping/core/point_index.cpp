#include "mapping/core/registration.hpp"

#include <nanoflann.hpp>

#include <cstdint>
#include <limits>

namespace orchard::mapping {
namespace {

/// nanoflann's dataset view of our own point vector (no copy).
struct CloudView {
  const PointCloud* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::uint32_t i, std::size_t dim) const { return (*pts)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudView>,
                                                 CloudView, 3, std::uint32_t>;

/// Nearest neighbour within a radius: the bound prunes the search from the start.
class BoundedNearest {
 public:
  using DistanceType = float;
  using IndexType = std::uint32_t;
  using CountType = std::size_t;
  explicit BoundedNearest(float max_d2) : best_d2_(max_d2) {}
  std::size_t size() const { return found_ ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(float d2, std::uint32_t i) {
    if (d2 < best_d2_) {
      best_d2_ = d2;
      best_ = i;
      found_ = true;
    }
    return true;
  }
  float worstDist() const { return best_d2_; }
  bool found() const { return found_; }
  std::uint32_t index() const { return best_; }

 private:
  float best_d2_;
  std::uint32_t best_ = 0;
  bool found_ = false;
};

}  // namespace

struct PointIndex::Impl {
  explicit Impl(const PointCloud* pts)
      : view{pts}, tree(3, view, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree.buildIndex();
  }
  CloudView view;
  Tree tree;
};

PointIndex::PointIndex(PointCloud points) : points_(std::move(points)) {
  if (!points_.empty()) impl_ = std::make_unique<Impl>(&points_);
}

PointIndex::~PointIndex() = default;
// The tree holds a pointer to points_: moving the vector keeps its buffer, so the pointer is
// re-seated on the new owner.
PointIndex::PointIndex(PointIndex&& o) noexcept
    : points_(std::move(o.points_)), impl_(std::move(o.impl_)) {
  if (impl_) impl_->view.pts = &points_;
}
PointIndex& PointIndex::operator=(PointIndex&& o) noexcept {
  points_ = std::move(o.points_);
  impl_ = std::move(o.impl_);
  if (impl_) impl_->view.pts = &points_;
  return *this;
}

int PointIndex::nearest(const Eigen::Vector3f& q, float max_dist_m, float* dist2_m2) const {
  if (!impl_) return -1;
  // Slightly above the bound so that a point exactly at max_dist is still found.
  BoundedNearest r(std::nextafter(max_dist_m * max_dist_m, std::numeric_limits<float>::max()));
  impl_->tree.findNeighbors(r, q.data(), nanoflann::SearchParams(32, 0.f, false));
  if (!r.found()) return -1;
  if (dist2_m2) *dist2_m2 = r.worstDist();
  return static_cast<int>(r.index());
}

int PointIndex::knn(const Eigen::Vector3f& q, int k, int* indices, float* dist2_m2) const {
  if (!impl_ || k <= 0) return 0;
  constexpr int kMaxK = 64;
  std::uint32_t idx[kMaxK];
  const auto kk = static_cast<std::size_t>(std::min(k, kMaxK));
  nanoflann::KNNResultSet<float, std::uint32_t> r(kk);
  r.init(idx, dist2_m2);
  impl_->tree.findNeighbors(r, q.data(), nanoflann::SearchParams(32, 0.f, false));
  const int found = static_cast<int>(r.size());
  for (int i = 0; i < found; ++i) indices[i] = static_cast<int>(idx[i]);
  return found;
}

}  // namespace orchard::mapping
