// The end of a simulated run: what only a simulated run adds to the skeleton's end
// (SessionKind::Finish, which keeps the order that saves the most on a failing disk): the truth's
// sections, the map saved at the end, the log's last /map and explored map, the pictures.
#include <spdlog/spdlog.h>

#include <iostream>

#include "exec/app/session/ros_messages.h"
#include "exec/app/session/sim_run.h"

namespace toponav::app::internal {

void SimSession::AddSections(SessionResult* result, nlohmann::json* summary) {
  AddSimSections(run_, result, summary);
}

void SimSession::SaveMap(const SessionResult&, nlohmann::json* summary, RunOutcome* outcome) {
  if (run_.stack.explore() != nullptr) {
    size_t saved_nodes = static_cast<size_t>(-1);  // the last save, even with no new node
    SaveMapIfGrown(&saved_nodes);
  }
  if (args_.save_map_path.empty()) return;
  (*summary)["map"] = SavedMapJson(args_.save_map_path, run_.saved_map, run_.map_error);
  if (!run_.map_error.empty()) outcome->Add(Outcome::kSaveFailed, run_.map_error);
}

// The explored grid as the log's last /map; the explored map in the closing record, so that
// the log alone carries it.
void SimSession::EndLog(const SessionResult& result, nlohmann::json* closing) {
  const exec::Duration end = exec::Milliseconds(result.frames * run_.frame_ms);
  const tasks::ExploreTask* ex = run_.stack.explore();
  if (ex == nullptr) return;
  if (ex->vantage() != nullptr) {
    std::vector<uint8_t> grid;
    if (MapGridMessage(run_.explored, run_.config, run_.recorder->BagTimeNs(end), &grid)) {
      run_.recorder->WriteFinal("/map", OccupancyGridType(), end, grid);
    }
  }
  (*closing)["explored_map"] = ExploredMapJson(run_);
}

void SimSession::Draw(const SessionResult& result, const RunOutcome&) {
  internal::Draw(args_, run_, result);
}

void SimSession::Print(const SessionResult& result) { PrintResult(args_, run_, result); }

}  // namespace toponav::app::internal
