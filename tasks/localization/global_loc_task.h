// global_loc: the global start (algorithms/localization/global_start.h) when a map run is given
// no start pose. Takes the first fresh merged scan (and, with the camera, the panorama), then
// tries one candidate node per step, so that a step stays within its budget; publishes the
// outcome. An ambiguous or failed search is tried again on a new scan, up to kMaxAttempts, then
// given up for good (final): the EKF then never starts, so the robot never moves, and the session
// says why. The robot is held still meanwhile: nothing drives without a map pose.
//   inputs   scan (ScanMsg); with camera, panorama (PanoramaMsg)
//   outputs  global_start (GlobalStartMsg), after each search
// Rate and budget: the task table (exec/app/stack/task_table.cc). Everything is sized at
// construction; Step allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/localization/appearance.h"
#include "algorithms/localization/global_start.h"
#include "algorithms/localization/reference_map.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class GlobalLocTask final : public exec::Task {
 public:
  static constexpr uint32_t kMaxAttempts = 3;
  static constexpr int kWaitForBothScans = 20;
  // `camera`: use the panorama (the map's nodes must have appearance).
  GlobalLocTask(const algorithms::ReferenceMap* map, bool camera,
                const algorithms::GlobalStartParams& params = {});
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  const GlobalStartMsg& last() const { return out_; }

 private:
  bool BeginSearch();  // false: no fresh input yet
  void Publish(const exec::StepContext& ctx);

  bool camera_;
  algorithms::GlobalStart search_;
  algorithms::DfcComputer dfc_;
  algorithms::Dfc current_dfc_;
  algorithms::AppearanceDescriptor current_{};
  std::vector<double> xs_, ys_;
  exec::Reader<ScanMsg> scan_in_;
  exec::Reader<PanoramaMsg> pano_in_;
  exec::Writer<GlobalStartMsg> out_writer_;
  GlobalStartMsg out_;
  bool searching_ = false;
  bool done_ = false;
  uint64_t last_scan_seq_ = 0;
  int partial_scans_ = 0;
};

}  // namespace toponav::tasks
