#include "aerie/vision/bundle_calibration.hpp"

#include <Eigen/Eigenvalues>

#include "aerie/vision/bundle_pose.hpp"

namespace aerie::vision {

using Eigen::Vector3d;

Vector3d geometric_median(const std::vector<Vector3d>& points) {
  Vector3d m = Vector3d::Zero();
  for (const auto& p : points) m += p;
  m /= static_cast<double>(points.size());
  for (int it = 0; it < 200; ++it) {
    Vector3d num = Vector3d::Zero();
    double den = 0.0;
    for (const auto& p : points) {
      const double d = (p - m).norm();
      if (d < 1e-12) continue;  // on a sample: skip it (Weiszfeld's singular case)
      num += p / d;
      den += 1.0 / d;
    }
    if (den == 0.0) break;
    const Vector3d next = num / den;
    const double step = (next - m).norm();
    m = next;
    if (step < 1e-10) break;
  }
  return m;
}

Eigen::Quaterniond mean_quaternion(const std::vector<Eigen::Quaterniond>& qs) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (const auto& q : qs) {
    const Eigen::Vector4d v = q.normalized().coeffs();
    M += v * v.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(M);
  const Eigen::Vector4d v = es.eigenvectors().col(3);  // largest eigenvalue last
  Eigen::Quaterniond q;
  q.coeffs() = v;
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q.normalized();
}

BundleCalibrator::BundleCalibrator(TagBundle layout, int master_id)
    : layout_(std::move(layout)), master_id_(master_id) {}

bool BundleCalibrator::add(const std::vector<TagDetection>& detections,
                           const CameraModel& pinhole) {
  const BundleTag* master = layout_.find(master_id_);
  const TagDetection* m = nullptr;
  for (const auto& d : detections) {
    if (d.id == master_id_) m = &d;
  }
  if (master == nullptr || m == nullptr) return false;
  const auto T_cm = estimate_tag_pose(*m, master->size_m, pinhole);
  if (!T_cm) return false;
  ++frames_;
  for (const auto& d : detections) {
    const BundleTag* tag = layout_.find(d.id);
    if (tag == nullptr || d.id == master_id_) continue;
    const auto T_ct = estimate_tag_pose(d, tag->size_m, pinhole);
    if (!T_ct) continue;
    samples_[d.id].push_back(T_cm->inverse() * *T_ct);  // T_lt_i = T_cm^-1 T_ct_i
  }
  return true;
}

int BundleCalibrator::observations(int id) const {
  const auto it = samples_.find(id);
  return it == samples_.end() ? 0 : static_cast<int>(it->second.size());
}

Result<TagBundle> BundleCalibrator::solve() const {
  if (layout_.find(master_id_) == nullptr) {
    return Error{"master tag " + std::to_string(master_id_) + " is not in the bundle layout"};
  }
  TagBundle out = layout_;
  out.name = layout_.name;
  for (auto& tag : out.tags) {
    if (tag.id == master_id_) {
      tag.T_PT = geometry::Pose{};
      continue;
    }
    const auto it = samples_.find(tag.id);
    if (it == samples_.end() || it->second.empty()) {
      return Error{"tag " + std::to_string(tag.id) + " was never seen together with master tag " +
                   std::to_string(master_id_)};
    }
    std::vector<Vector3d> positions;
    std::vector<Eigen::Quaterniond> attitudes;
    for (const auto& T : it->second) {
      positions.push_back(T.p);
      attitudes.push_back(T.q);
    }
    tag.T_PT.p = geometric_median(positions);
    tag.T_PT.q = mean_quaternion(attitudes);
  }
  return out;
}

}  // namespace aerie::vision
