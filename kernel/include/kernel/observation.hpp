// Observation: what the kernel reports about a step, as plain records passed to a caller-supplied sink. The
// kernel does no I/O; the sink decides what to keep (the CLI writes dense.csv and sparse.csv from it).
#pragma once

#include <cstdint>
#include <limits>

namespace kernel {

// Whether a driving point is the last of its vehicle's trajectory in this run, and why.
enum class TrajectoryEnd : std::uint8_t {
  none,        // the vehicle drives on
  exit,        // it leaves the network during this step: the trajectory is over (terminal)
  time_limit,  // the run's last step (Model::duration_ms) cuts the trajectory: it would have gone on
};

// One driving point: a running vehicle at the start of a step, the features it sensed (DESIGN.md section 3, in
// the order of the trajectory CSV) and the speed it drives at the end of the step (the paper's action).
struct DensePoint {
  std::uint32_t ordinal = 0;         // spawn ordinal (Model::spawns index)
  std::int64_t time_ms = 0;          // time of the point, milliseconds
  std::uint32_t drivable = 0;        // lane or lane link it is on
  double route_m = 0.0;              // distance travelled along its route, metres
  double speed_mps = 0.0;
  double position_m = 0.0;           // on the drivable, from its start
  double max_speed_mps = 0.0;        // of the drivable
  bool exit_lane = false;            // on the last road of its route
  double distance_to_signal_m = 0.0; // to the end of the lane when a signal is there, else to the lane end
  bool green = false;                // its next movement is allowed now
  bool has_leader = false;
  double leader_speed_mps = 0.0;     // sentinel 20 without a leader, as in the paper's data
  double gap_m = 0.0;                // sentinel 1000 without a leader
  double next_speed_mps = 0.0;       // speed at the end of the step
  bool sighted = false;              // a camera observes this point
  TrajectoryEnd end = TrajectoryEnd::none;
  // The policy driver's decision (other drivers leave features null, action NaN and alpha = beta = 0):
  const float* features = nullptr;   // the kFeatureCount features it saw; valid only during on_point
  double action = std::numeric_limits<double>::quiet_NaN();  // x in (0, 1) drawn or taken as the mean, before
                                                             // the speed scale and the collision guard
  double alpha = 0.0;                // the Beta head's parameters for this point
  double beta = 0.0;
};

// Receives the observations of each step, in a fixed order (dense index order).
class ObservationSink {
 public:
  virtual ~ObservationSink() = default;
  // One dense point (every running vehicle, every step).
  virtual void on_point(const DensePoint& point) = 0;
  // A vehicle left the network: its entry and exit times, milliseconds (reported before the step's points).
  virtual void on_exit(std::uint32_t ordinal, std::int64_t entry_ms, std::int64_t exit_ms) = 0;
};

}  // namespace kernel
