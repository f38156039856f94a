#include "aerie/vision/tag_bundle.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "aerie/vision/tag_family.hpp"

namespace aerie::vision {

using params::Bounds;

std::array<Eigen::Vector3d, 4> BundleTag::corners_P() const {
  const double h = 0.5 * size_m;
  return {T_PT * Eigen::Vector3d(-h, -h, 0), T_PT * Eigen::Vector3d(h, -h, 0),
          T_PT * Eigen::Vector3d(h, h, 0), T_PT * Eigen::Vector3d(-h, h, 0)};
}

const BundleTag* TagBundle::find(int id) const {
  for (const auto& t : tags) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

std::string TagBundle::to_yaml() const {
  std::ostringstream os;
  os.precision(9);
  os << "family: " << family << "\ntag_bundles:\n  - name: " << name << "\n    layout:\n";
  for (const auto& t : tags) {
    const auto& q = t.T_PT.q;
    const auto& p = t.T_PT.p;
    os << "      - {id: " << t.id << ", size: " << t.size_m << ", x: " << p.x() << ", y: " << p.y()
       << ", z: " << p.z() << ", qw: " << q.w() << ", qx: " << q.x() << ", qy: " << q.y()
       << ", qz: " << q.z() << "}\n";
  }
  return os.str();
}

TagBundle read_bundle(const params::Reader& root) {
  TagBundle b;
  b.family = root.text_or("family", "tag36h11");
  auto family = TagFamily::create(b.family);
  if (!family) root.fail("family", family.error().message);
  const auto bundles = root.list("tag_bundles", 1);
  if (bundles.size() != 1) root.fail("tag_bundles", "expected exactly one bundle per file");
  const params::Reader& br = bundles[0];
  b.name = br.text("name");
  std::set<int> ids;
  for (const auto& t : br.list("layout", 1)) {
    BundleTag tag;
    tag.id = static_cast<int>(t.integer("id", Bounds::closed(0, (*family)->count() - 1)));
    if (!ids.insert(tag.id).second) t.fail("id", "tag id appears twice in the bundle");
    // A landing pad's tags: at most 2 m across, within 2.5 m of the pad
    // origin. The simulator's pad texture (1.5 mm texels) then stays under
    // 25 megapixels; a 1e5 m offset had asked for terabytes.
    tag.size_m = t.number("size", Bounds::open_closed(0.0, 2.0));
    tag.T_PT.p = Eigen::Vector3d(t.number("x", Bounds::closed(-2.5, 2.5)),
                                 t.number("y", Bounds::closed(-2.5, 2.5)),
                                 t.number("z", Bounds::closed(-2.5, 2.5)));
    Eigen::Quaterniond q(t.number("qw"), t.number("qx"), t.number("qy"), t.number("qz"));
    if (std::abs(q.norm() - 1.0) > 1e-3) t.fail("qw", "the quaternion must have unit norm");
    tag.T_PT.q = q.normalized();
    t.finish();
    b.tags.push_back(tag);
  }
  br.finish();
  root.finish();
  return b;
}

Result<TagBundle> load_bundle_file(const std::string& path) {
  return params::load<TagBundle>(path, [](params::Reader& r) { return read_bundle(r); });
}

}  // namespace aerie::vision
