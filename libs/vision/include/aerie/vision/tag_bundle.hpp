#pragma once
/// A landing bundle: tags rigidly placed in the pad frame P (z up out of the
/// landing surface, origin at the landing point). Files use the apriltag_ros
/// `tag_bundles` layout plus the tag family:
///
///   family: tag36h11
///   tag_bundles:
///     - name: flight_bundle
///       layout:
///         - {id: 0, size: 0.48, x: 0.85, y: 0.12, z: 0, qw: 1, qx: 0, qy: 0, qz: 0}
///
/// `size` is the edge of the black border square [m]; x y z qw qx qy qz the
/// pose of the tag centre in P (tag frame: x to the right of the printed
/// bitmap, y to its top, z out of the surface).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/core/result.hpp"
#include "aerie/geometry/pose.hpp"

namespace aerie::vision {

struct BundleTag {
  int id = 0;
  double size_m = 0.0;
  geometry::Pose T_PT;  ///< tag in the pad frame

  /// Corners of the black square in P, in libapriltag's detection order:
  /// counter-clockwise from the bottom-left, (-s/2,-s/2), (s/2,-s/2),
  /// (s/2,s/2), (-s/2,s/2) in the tag frame.
  [[nodiscard]] std::array<Eigen::Vector3d, 4> corners_P() const;
};

struct TagBundle {
  std::string name;
  std::string family = "tag36h11";
  std::vector<BundleTag> tags;

  [[nodiscard]] const BundleTag* find(int id) const;
  /// The apriltag_ros YAML of this bundle.
  [[nodiscard]] std::string to_yaml() const;
};

[[nodiscard]] TagBundle read_bundle(const params::Reader& root);
[[nodiscard]] Result<TagBundle> load_bundle_file(const std::string& path);

}  // namespace aerie::vision
