#pragma once
/// When a SITL run ends (`aerie sim`): at a crash; once the engine has
/// reached a state it does not leave by itself (done, grounded, landed away)
/// and the vehicle is at rest; or at the end of the run's duration -- except
/// that a flight in the air then is flown to its end, for a while. Checked
/// at every engine tick, after the engine and the scoring.

#include "aerie/autonomy/master.hpp"
#include "aerie/core/timestamp.hpp"

namespace aerie::runtime {

struct RunStopParams {
  double duration_s = 3600.0;
  /// How long a flight still in the air at the end is flown on [s].
  double finish_flight_s = 900.0;
  /// How long after a terminal state the run waits for the vehicle to come
  /// to rest [s]: a touchdown misjudged in the air must still fall and be
  /// scored, but a vehicle that never settles must not keep the run going.
  double settle_s = 60.0;
};

enum class RunStop { kGoOn, kCrash, kSettled, kOver };

[[nodiscard]] const char* to_string(RunStop s);

class RunStopRule {
 public:
  explicit RunStopRule(const RunStopParams& p) : p_(p) {}
  /// The rule at time `t`, with the engine in `s`, the vehicle at rest or
  /// not, and crashed or not. The settling time counts from the first tick
  /// in a terminal state.
  [[nodiscard]] RunStop update(Timestamp t, autonomy::MasterState s, bool resting, bool crashed);
  /// Where the scheduler may stop at the latest, whatever happens.
  [[nodiscard]] Timestamp hard_end() const {
    return Timestamp::from_seconds(p_.duration_s + p_.finish_flight_s + 1.0);
  }

 private:
  RunStopParams p_;
  bool terminal_seen_ = false;
  double terminal_since_s_ = 0.0;
};

}  // namespace aerie::runtime
