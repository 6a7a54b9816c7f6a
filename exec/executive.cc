#include "exec/executive.h"

#include <algorithm>

namespace toponav::exec {

void ThreadTimeMeter::Start(int /*task_index*/) {
  wall0_ = MonotonicNow();
  cpu0_ = ThreadCpuNow();
}

ExecutionMeter::Sample ThreadTimeMeter::Stop(int /*task_index*/) {
  const Duration cpu = ThreadCpuNow();
  const Duration wall = MonotonicNow();
  return {(cpu - cpu0_).count(), (wall - wall0_).count()};
}

Executive::Executive(ExecutiveOptions options, Clock* clock, ExecutionMeter* meter)
    : options_(options), clock_(clock), meter_(meter) {}

void Executive::AddTask(const TaskSpec& spec, Task* task) {
  table_.push_back(spec);
  tasks_.push_back(task);
}

Status Executive::Start() {
  for (size_t i = 0; i < tasks_.size(); ++i) {
    bus_.BeginTask(table_[i].name);
    if (Status s = tasks_[i]->Wire(bus_); !s.ok()) {
      return Status::Error("task '" + table_[i].name + "': " + s.message());
    }
  }
  if (Status s = bus_.Validate(); !s.ok()) return s;
  if (Status s = CheckSchedulable(table_, options_.frame_ms, options_.budget_margin); !s.ok()) {
    return s;
  }
  rngs_.clear();
  for (const TaskSpec& spec : table_) rngs_.emplace_back(Rng::DeriveSeed(options_.seed, spec.name));
  stats_.assign(table_.size(), TaskStats{});
  skip_next_.assign(table_.size(), 0);
  degrade_next_.assign(table_.size(), 0);
  actions_.assign(table_.size(), 0);
  hashes_.assign(bus_.channels().size(), 0);
  return Status::Ok();
}

TaskAction Executive::RunTask(size_t i, bool frame_late, const TaskAction* recorded) {
  TaskStats& s = stats_[i];
  ++s.releases;
  bool degrade = false;
  if (recorded != nullptr) {
    if (*recorded == TaskAction::kSkipped) {
      ++s.skips;
      return TaskAction::kSkipped;
    }
    degrade = *recorded == TaskAction::kDegraded;
  } else {
    if (skip_next_[i] != 0) {
      skip_next_[i] = 0;
      ++s.skips;
      return TaskAction::kSkipped;
    }
    if (frame_late && table_[i].criticality == Criticality::kBackground) {
      ++s.skips;  // shed background work while catching up
      return TaskAction::kSkipped;
    }
    degrade = degrade_next_[i] != 0;
    degrade_next_[i] = 0;
  }
  StepContext ctx;
  ctx.frame = frame_;
  ctx.now = Milliseconds(frame_ * options_.frame_ms);
  ctx.rng = &rngs_[i];
  ctx.degrade = degrade;
  if (ctx.degrade) ++s.degraded_runs;

  meter_->Start(static_cast<int>(i));
  const StepStatus status = tasks_[i]->Step(ctx);
  const ExecutionMeter::Sample sample = meter_->Stop(static_cast<int>(i));

  ++s.statuses[static_cast<size_t>(status)];
  s.cpu_ns.Record(sample.cpu_ns);
  s.wall_ns.Record(sample.wall_ns);
  const TaskAction done = degrade ? TaskAction::kDegraded : TaskAction::kRan;
  if (sample.cpu_ns <= static_cast<int64_t>(table_[i].budget_us) * 1000) return done;
  ++s.overruns;
  // A replayed schedule already holds what the policies decided; so does a virtual clock's run.
  if (recorded != nullptr) return done;
  if (!options_.enforce_overload && clock_->is_virtual()) return done;
  switch (table_[i].overload) {
    case OverloadPolicy::kRunLate:
      break;
    case OverloadPolicy::kSkipNext:
      skip_next_[i] = 1;
      break;
    case OverloadPolicy::kDegrade:
      degrade_next_[i] = 1;
      break;
  }
  return done;
}

void Executive::EndFrame(Duration release, bool irregular) {
  const auto& channels = bus_.channels();
  for (size_t c = 0; c < channels.size(); ++c) {
    hashes_[c] = channels[c]->Hash();
    run_hash_.Add(hashes_[c]);
  }
  if (irregular) {
    for (FrameObserver* observer : observers_) {
      observer->OnIrregularSchedule(frame_, release, actions_);
    }
  }
  for (FrameObserver* observer : observers_) observer->OnFrameEnd(frame_, release, hashes_);
  ++frame_;
}

void Executive::SkipAhead(int64_t to_frame) {
  const Duration frame_len = Milliseconds(options_.frame_ms);
  while (frame_ < to_frame) {
    ++frame_stats_.missed_frames;
    for (size_t i = 0; i < table_.size(); ++i) {
      actions_[i] = static_cast<uint8_t>(TaskAction::kNotReleased);
      if (!IsReleased(table_[i], options_.frame_ms, frame_)) continue;
      ++stats_[i].releases;
      ++stats_[i].skips;
      actions_[i] = static_cast<uint8_t>(TaskAction::kSkipped);
    }
    EndFrame(frame_ * frame_len, /*irregular=*/true);
  }
}

void Executive::RunFrame() {
  const Duration frame_len = Milliseconds(options_.frame_ms);
  Duration release = frame_ * frame_len;
  clock_->SleepUntil(release);
  Duration start = clock_->Now();
  if (!clock_->is_virtual() && start - release > options_.max_catchup_frames * frame_len) {
    SkipAhead(start / frame_len);
    release = frame_ * frame_len;
  }
  const Duration lateness = start - release;
  frame_stats_.lateness_ns.Record(lateness.count());
  const bool late = lateness >= frame_len;
  if (late) ++frame_stats_.missed_frames;

  if (environment_ != nullptr) environment_->Advance(frame_, release);
  const std::vector<uint8_t>* recorded =
      environment_ != nullptr ? environment_->RecordedSchedule() : nullptr;
  bool irregular = false;
  meter_->BeginFrame();
  for (size_t i = 0; i < tasks_.size(); ++i) {
    actions_[i] = static_cast<uint8_t>(TaskAction::kNotReleased);
    if (!IsReleased(table_[i], options_.frame_ms, frame_)) continue;
    TaskAction imposed = TaskAction::kRan;
    const bool has_imposed = recorded != nullptr && i < recorded->size();
    if (has_imposed) imposed = static_cast<TaskAction>((*recorded)[i]);
    const TaskAction action = RunTask(i, late, has_imposed ? &imposed : nullptr);
    actions_[i] = static_cast<uint8_t>(action);
    irregular = irregular || action == TaskAction::kSkipped || action == TaskAction::kDegraded;
  }
  meter_->EndFrame();
  EndFrame(release, irregular);
  ++frame_stats_.frames;
}

void Executive::Run(int64_t frames, const std::atomic<bool>* stop) {
  for (int64_t n = 0; n < frames; ++n) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) return;
    RunFrame();
  }
}

}  // namespace toponav::exec
