// The interface every fixed-rate task implements (style.md: Init may allocate and fail, Step is
// bounded, allocation-free and returns a status).
#pragma once

#include <cstdint>
#include <vector>

#include "exec/channel.h"
#include "exec/rng.h"
#include "exec/status.h"
#include "exec/time.h"

namespace toponav::exec {

// What the executive hands a task at each release. Tasks never read a clock or a random source:
// `now` is the release time of the frame and `rng` the task's own seeded generator.
struct StepContext {
  int64_t frame = 0;     // minor frame index since start
  Duration now{0};       // release time of this frame since start
  Rng* rng = nullptr;    // the task's generator, seeded from the run seed and the task's name
  bool degrade = false;  // overload policy "degrade": do a cheaper step this release
};

class Task {
 public:
  virtual ~Task() = default;
  // Declares the task's input and output channels and allocates what Step needs.
  virtual Status Wire(ChannelBus& bus) = 0;
  // One release. Bounded, no heap allocation, no exceptions.
  virtual StepStatus Step(const StepContext& ctx) = 0;
};

// What the executive did with each task-table row in one frame. On the real clock the overload
// policies make this depend on measured time, so a frame where any released task did not run as
// usual is recorded (toponav_msgs/Schedule) and replay applies it.
enum class TaskAction : uint8_t { kNotReleased = 0, kRan = 1, kSkipped = 2, kDegraded = 3 };

// Something outside the tasks that advances with the schedule: the simulated world in `sim`, the
// log reader in `replay`. Called at the start of every frame, before the first task.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual void Advance(int64_t frame, Duration now) = 0;
  // The schedule recorded for the frame last advanced to (one TaskAction per table row), or null
  // when the executive is to decide itself. Only the replay of a log returns one.
  virtual const std::vector<uint8_t>* RecordedSchedule() const { return nullptr; }
};

}  // namespace toponav::exec
