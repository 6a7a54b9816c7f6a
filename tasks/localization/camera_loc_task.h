// camera_loc: appearance-based localization (thesis section 4.2, appendix B). Works in frames
// where a new panorama arrived, at most every `camera_every` frames. Position by local
// interpolation (eqs. 4.1-4.6), heading from the DFC phase against the most similar node (eqs.
// 4.8-4.12); publishes them with a fixed covariance.
//   inputs   panorama (PanoramaMsg)
//   outputs  camera_fix (PoseFixMsg)
// Rate and budget: the task table (exec/app/stack/task_table.cc). Everything is sized at
// construction; Step allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/localization/appearance.h"
#include "algorithms/localization/reference_map.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class CameraLocTask final : public exec::Task {
 public:
  CameraLocTask(const algorithms::ReferenceMap* map, int camera_every = 25);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  uint64_t fixes() const { return fixes_; }

 private:
  const algorithms::ReferenceMap* map_;
  int every_;
  algorithms::DfcComputer dfc_;
  std::vector<algorithms::AppearanceNode> nodes_;
  algorithms::Dfc current_;
  exec::Reader<PanoramaMsg> pano_in_;
  exec::Writer<PoseFixMsg> fix_out_;
  uint64_t last_seq_ = 0;
  int64_t last_frame_ = -1000000;
  uint64_t fixes_ = 0;
};

}  // namespace toponav::tasks
