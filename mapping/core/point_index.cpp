#include "mapping/core/registration.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <vector>

namespace orchard::mapping {

struct PointIndex::Impl {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree{false};  // unsorted results: faster k-NN
  mutable std::vector<int> idx;
  mutable std::vector<float> d2;
};

PointIndex::PointIndex(PointCloud points) : points_(std::move(points)), impl_(new Impl) {
  if (points_.empty()) return;
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(points_.size());
  for (size_t i = 0; i < points_.size(); ++i)
    (*cloud)[i].getVector3fMap() = points_[i];
  impl_->tree.setInputCloud(cloud);
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

int PointIndex::nearest(const Eigen::Vector3f& q, float max_dist_m, float* dist2_m2) const {
  if (points_.empty()) return -1;
  pcl::PointXYZ p;
  p.getVector3fMap() = q;
  impl_->idx.resize(1);
  impl_->d2.resize(1);
  if (impl_->tree.nearestKSearch(p, 1, impl_->idx, impl_->d2) < 1) return -1;
  if (impl_->d2[0] > max_dist_m * max_dist_m) return -1;
  if (dist2_m2) *dist2_m2 = impl_->d2[0];
  return impl_->idx[0];
}

int PointIndex::knn(const Eigen::Vector3f& q, int k, int* indices, float* dist2_m2) const {
  if (points_.empty()) return 0;
  pcl::PointXYZ p;
  p.getVector3fMap() = q;
  const int found = impl_->tree.nearestKSearch(p, k, impl_->idx, impl_->d2);
  for (int i = 0; i < found; ++i) {
    indices[i] = impl_->idx[static_cast<size_t>(i)];
    dist2_m2[i] = impl_->d2[static_cast<size_t>(i)];
  }
  return found;
}

}  // namespace orchard::mapping
