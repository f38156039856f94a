#pragma once
/// The fault matrix (docs/reliability.md): every fault kind the simulator can
/// inject, crossed with the phase of flight it hits, each cell with the safe
/// outcome the system must reach. The matrix is one file,
/// config/fault-matrix.yaml; the test that flies every cell and the table in
/// docs/reliability.md are both made from it.
///
/// A cell is judged from the run alone (what an operator would see):
///   crash           the simulator's crash report -- never allowed
///   fly-away        the vehicle farther from the pad than the mission goes,
///                   plus the matrix's margin -- never allowed
///   emergency_control  the estimate was lost: the emergency landing controller
///   land_in_place   a flight ended away from the pad (emergency landing)
///   stay_on_pad     the run ends grounded, or waiting in standby, with a reason
///   return          the mission was cut short and the vehicle landed on the pad
///   search          the landing searched for the pad and landed on it
///   continue        nothing of the above: every flight on the pad

#include <array>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/runtime/autonomy_run.hpp"
#include "aerie/sim/faults.hpp"

namespace aerie::runtime {

enum class SafeOutcome { kContinue, kReturn, kSearch, kLandInPlace, kEmergencyControl, kStayOnPad };

[[nodiscard]] std::string_view to_string(SafeOutcome o);

/// The phases of the matrix's columns, in order.
inline constexpr const auto& kMatrixPhases = sim::kFaultPhases;

struct FaultMatrixRow {
  std::string name;                     ///< the row's name (a fault kind, or a kind with a setting)
  std::string fault;                    ///< the fault as a YAML flow map, without at_s and phase
  double at_s = 0.0;                    ///< after the phase starts
  std::string why;                      ///< what the fault stands for
  std::array<SafeOutcome, 5> expect{};  ///< per phase of kMatrixPhases
};

struct FaultMatrix {
  std::string base_scenario;  ///< resolved path
  int flights = 2;            ///< each cell's run stops after this many flights
  double duration_s = 10800;  ///< or after this long
  std::vector<uint64_t> seeds;
  double margin_m = 15.0;  ///< beyond the nominal run's farthest point: a fly-away
  std::vector<FaultMatrixRow> rows;
};

[[nodiscard]] Result<FaultMatrix> load_fault_matrix(const std::string& path);

/// The scenario override (`faults=[...]`) of one cell.
[[nodiscard]] std::string cell_override(const FaultMatrixRow& row, sim::FaultPhase phase);

struct CellVerdict {
  bool crashed = false;
  bool fly_away = false;
  double max_distance_m = 0.0;  ///< the farthest any flight went
  SafeOutcome outcome = SafeOutcome::kContinue;
  std::string detail;  ///< the events that decided, for a failure message
  std::string crash_reason;
};

/// What a flight without a fault does: the mission's farthest point from the
/// pad and its duration.
struct NominalFlight {
  double far_m = 0.0;
  double mission_s = 0.0;
};

/// The mission trajectory's extent, for judging cells.
[[nodiscard]] NominalFlight nominal_flight(const guidance::Trajectory& mission,
                                           const Eigen::Vector2d& home_xy);

/// Judges a cell's run.
[[nodiscard]] CellVerdict judge_cell(const AutonomyRunReport& run, const NominalFlight& nominal,
                                     double margin_m);

/// Flies one cell (the base scenario with the row's fault aimed at `phase`,
/// on `seed`) and judges it.
[[nodiscard]] Result<CellVerdict> fly_cell(const FaultMatrix& m, const FaultMatrixRow& row,
                                           sim::FaultPhase phase, uint64_t seed);

/// The matrix as the markdown table of docs/reliability.md.
[[nodiscard]] std::string fault_matrix_table(const FaultMatrix& m);

}  // namespace aerie::runtime
