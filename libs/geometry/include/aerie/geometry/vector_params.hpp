#pragma once
/// A 3-vector from a parameter file: a list of exactly three numbers, each
/// within `b` (params.hpp's strict rules: the file, line and key on error).
/// Kept out of core so that core needs no Eigen.

#include <Eigen/Core>
#include <string_view>

#include "aerie/core/params.hpp"

namespace aerie::geometry {

[[nodiscard]] inline Eigen::Vector3d read_vector3(const params::Reader& r, std::string_view key,
                                                  params::Bounds b = params::Bounds::any()) {
  const auto v = r.numbers(key, 3, b);
  return {v[0], v[1], v[2]};
}

}  // namespace aerie::geometry
