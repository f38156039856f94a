#pragma once
// The fault matrix's file and the check of one cell, shared by the default
// (first seed) and long (every seed) tests.

#include <gtest/gtest.h>

#include "aerie/runtime/fault_matrix.hpp"
#include "sitl_support.hpp"

namespace aerie::testing {

inline const runtime::FaultMatrix& fault_matrix() {
  static const runtime::FaultMatrix m =
      runtime::load_fault_matrix(config_file("fault-matrix.yaml")).value();
  return m;
}

/// Flies a cell and checks it: no crash, no fly-away, the expected outcome.
inline void check_cell(const runtime::FaultMatrixRow& row, size_t phase, uint64_t seed) {
  namespace rt = runtime;
  const auto v = rt::fly_cell(fault_matrix(), row, rt::kMatrixPhases[phase], seed);
  ASSERT_TRUE(v) << v.error().message;
  const std::string what = row.name + " at " +
                           std::string(sim::to_string(rt::kMatrixPhases[phase])) + ", seed " +
                           std::to_string(seed) + ": " + v->detail;
  EXPECT_FALSE(v->crashed) << what << " crash: " << v->crash_reason;
  EXPECT_FALSE(v->fly_away) << what << " went " << v->max_distance_m << " m from the pad";
  EXPECT_EQ(rt::to_string(v->outcome), rt::to_string(row.expect[phase])) << what;
}

}  // namespace aerie::testing
