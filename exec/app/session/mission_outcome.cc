#include "exec/app/session/mission_outcome.h"

#include <csignal>
#include <cstdio>

#include "algorithms/exploration/vantage_explorer.h"
#include "tasks/messages.h"

namespace toponav::app {
namespace {

bool Stopped(const MissionEnd& e) { return e.stop != nullptr && e.stop->load(); }

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f s", s);
  return buf;
}

void AssessExploration(const MissionEnd& e, const tasks::ExploreTask& ex, RunOutcome* out) {
  const tasks::ExploreStatusMsg& st = ex.status();
  const auto end = static_cast<algorithms::ExploreEnd>(st.end);
  const std::string name = algorithms::ExploreEndName(end);
  if (st.finished && end == algorithms::ExploreEnd::kFault) {
    out->Add(Outcome::kDeviceLost, "a sensor fault ended the exploration (" + name + ")");
  } else if (st.finished) {
    out->Done("the exploration ended on its own: " + name + ", " +
              (ex.vantage() != nullptr ? std::to_string(st.nodes) + " nodes"
                                       : std::to_string(st.bases) + " frontier goals"));
  } else if (!Stopped(e)) {
    out->Add(Outcome::kTimeLimit, "the time limit (" + Seconds(e.duration_s) +
                                      ") ended the exploration before it was done (" +
                                      std::to_string(st.unexplored) + " directions unexplored)");
  }
}

void AssessGoals(const MissionEnd& e, RunOutcome* out) {
  const std::vector<std::string> goals = GoalOutcomes(*e.stack, e.scripted_waypoints);
  size_t arrived = 0, pending = 0;
  std::string first_failed;
  for (size_t i = 0; i < goals.size(); ++i) {
    if (goals[i] == "arrived") {
      ++arrived;
    } else if (goals[i] == "pending") {
      ++pending;
    } else if (goals[i] != "preempted" && first_failed.empty()) {  // preempted: not a failure
      first_failed =
          "goal " + std::to_string(i + 1) + " of " + std::to_string(goals.size()) + ": " + goals[i];
    }
  }
  const std::string tally = std::to_string(arrived) + "/" + std::to_string(goals.size());
  if (!first_failed.empty())
    out->Add(Outcome::kGoalFailed, first_failed + " (" + tally + " arrived)");
  if (pending > 0 && !Stopped(e)) {
    out->Add(Outcome::kTimeLimit, "the time limit (" + Seconds(e.duration_s) + ") came with " +
                                      std::to_string(pending) + " of " +
                                      std::to_string(goals.size()) + " goals not reached (" +
                                      tally + " arrived; give a longer --duration-s)");
  }
  if (goals.empty() && e.goals_from_operator) {
    out->Done("no goal came from ROS in " + Seconds(e.duration_s));
  } else if (goals.empty()) {
    out->Done("no mission: the base was held still for " + Seconds(e.duration_s));
  } else {
    out->Done("every goal arrived (" + tally + ")");
  }
}

void AssessLocalization(const MissionEnd& e, RunOutcome* out) {
  if (e.global_start_rejected && !e.stack->localized()) {
    out->Add(Outcome::kNotLocalized, e.global_start_message.empty()
                                         ? std::string("the global start found no pose on the map")
                                         : e.global_start_message);
    return;
  }
  const exec::Reader<tasks::MapPoseMsg> pose =
      e.bus->Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose);
  if (e.localization != nullptr && e.localization->gave_up()) {
    out->Add(Outcome::kNotLocalized,
             "no camera or laser fix fused in the first " +
                 Seconds(e.localization->gave_up_after_s()) +
                 " on the map (localization.give_up_s): the run was ended instead of driving "
                 "blind (is it this world's map, and --map-start right?)");
  } else if (!pose.has_value() || pose.value().fused == 0) {
    out->Add(Outcome::kNotLocalized,
             "the localization never fused a camera or laser fix on the map: the scans do not "
             "match it where the robot stands (is it this world's map, and --map-start right?)");
  } else if (pose.value().degraded && !out->ok()) {
    // Only a problem beside another: a robot that stands at its last goal fuses little (the
    // demo's tour ends degraded at 6 mm mean error), so a tour whose every goal arrived passes.
    out->Add(Outcome::kNotLocalized,
             "the localization was degraded at the end (no fix fused for 5 s): odometry only");
  }
}

}  // namespace

LocalizationWatch::LocalizationWatch(const exec::ChannelBus& bus, double give_up_s, int frame_ms)
    : pose_(bus.Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose)),
      give_up_s_(give_up_s),
      frame_ms_(frame_ms) {}

void LocalizationWatch::OnFrameEnd(int64_t frame, exec::Duration, const std::vector<uint64_t>&) {
  if (gave_up_ || give_up_s_ <= 0.0 || !pose_.has_value()) return;
  if (first_frame_ < 0) first_frame_ = frame;
  const double ran_s = static_cast<double>(frame - first_frame_) * frame_ms_ * 1e-3;
  gave_up_ = pose_.value().fused == 0 && ran_s >= give_up_s_;
}

std::vector<std::string> GoalOutcomes(const RobotStack& stack, size_t scripted_waypoints) {
  std::vector<std::string> out;
  if (const tasks::PlannerTask* p = stack.planner(); p != nullptr) {
    for (tasks::TourOutcome o : p->outcomes()) out.push_back(tasks::TourOutcomeName(o));
    return out;
  }
  if (const tasks::NavTask* nav = stack.nav(); nav != nullptr) {
    for (const tasks::GoalResult& g : nav->results()) out.push_back(GoalOutcomeName(g.outcome));
    return out;
  }
  const size_t reached = stack.waypoints_reached();
  for (size_t i = 0; i < scripted_waypoints; ++i)
    out.push_back(i < reached ? "arrived" : "pending");
  return out;
}

bool MissionEnded(const RobotStack& stack, size_t scripted_waypoints, bool goals_from_operator) {
  if (const tasks::ExploreTask* ex = stack.explore(); ex != nullptr) return ex->status().finished;
  if (goals_from_operator) return false;
  const tasks::NavTask* nav = stack.nav();
  if (nav == nullptr) {
    return scripted_waypoints > 0 && stack.waypoints_reached() == scripted_waypoints;
  }
  if (const tasks::PlannerTask* p = stack.planner(); p != nullptr) {
    return !p->outcomes().empty() && p->tour_index() >= p->outcomes().size();
  }
  const size_t total = nav->routed() ? nav->goals_total() : scripted_waypoints;
  return total > 0 && nav->arrived() + nav->failed() == total;
}

void AssessMission(const MissionEnd& e, RunOutcome* out) {
  if (Stopped(e)) {
    const int signal = e.stop_signal != nullptr ? e.stop_signal->load() : 0;
    out->Signal(signal > 0 ? signal : SIGINT);
  }
  if (const tasks::ExploreTask* ex = e.stack->explore(); ex != nullptr) {
    AssessExploration(e, *ex, out);
  } else {
    AssessGoals(e, out);
  }
  if (e.on_map) AssessLocalization(e, out);
}

}  // namespace toponav::app
