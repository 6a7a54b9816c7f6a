// Hardware-in-the-loop replay of a recorded log (design.md, "Logs and replay").
//
// ReplaySource is the Environment of a replay run. LoadNextFrame() reads the log up to and
// including the next FrameHashes record and checks the frame's record digest (corruption ->
// error, exit 2); the replay loop runs a frame only when it loaded, so a replay runs exactly the
// recorded frames. Advance() then hands each recorded device read to the stream of that name and
// the frame's recorded schedule (toponav_msgs/Schedule, when the recorded run skipped or degraded
// a task) to the executive. The
// Verifier compares the re-run's channel hashes with the recorded ones and keeps the first
// difference (frame, channel, producing task: exit 1).
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exec/byte_stream.h"
#include "exec/executive.h"
#include "exec/hash.h"
#include "exec/log/bag_reader.h"
#include "exec/log/bag_writer.h"

namespace toponav::exec::log {

class ReplaySource final : public Environment {
 public:
  ReplaySource();
  ~ReplaySource() override;
  // Opens the log and reads its meta record (the recorded run's config and identity).
  Status Open(const std::string& path);
  const std::string& meta_json() const { return meta_json_; }

  // The stream that replays what the driver of `name` read. Create all before the first frame.
  ByteStream* Stream(const std::string& name);
  // Declares a telemetry topic the log may hold. Any other topic, or a known topic whose type,
  // md5sum or definition differ from the declared one, is corruption.
  void ExpectTopic(const std::string& topic, const RosMessageType& type);

  // Reads the next frame's records. False at the end of the log or on corruption (status()).
  bool LoadNextFrame();
  int64_t loaded_frame() const { return loaded_frame_; }
  void Advance(int64_t frame, Duration now) override;
  // The executive's recorded schedule of the frame last advanced to, if the log holds one.
  const std::vector<uint8_t>* RecordedSchedule() const override {
    return schedule_active_ ? &schedule_ : nullptr;
  }

  // True once the log holds no further frame (clean end, truncation or corruption).
  bool finished() const { return finished_; }
  // Recorded hashes of the frame last advanced to (empty if the log ended before it).
  const std::vector<uint64_t>& expected_hashes() const { return expected_; }
  bool has_expected() const { return has_expected_; }
  // Error when the log is corrupt or cut short; ok at a clean end.
  const Status& status() const { return status_; }
  std::optional<std::string> summary_json() const { return summary_json_; }
  double progress() const;

 private:
  class Stream_;
  void Corrupt(uint64_t offset, const std::string& what);
  bool CheckType(const BagMessage& msg);

  BagReader reader_;
  std::string meta_json_;
  std::optional<std::string> summary_json_;
  std::map<std::string, std::unique_ptr<Stream_>> streams_;
  std::map<std::string, RosMessageType> expected_types_;
  struct Pending {
    std::string stream;
    std::vector<uint32_t> reads;
    std::vector<uint64_t> connection_ids;
    std::vector<uint8_t> data;
  };
  std::vector<Pending> pending_;
  std::vector<uint8_t> schedule_;  // of the loaded frame, when has_schedule_
  bool has_schedule_ = false;
  bool schedule_active_ = false;
  int64_t loaded_frame_ = -1;
  std::vector<uint64_t> expected_;
  bool has_expected_ = false;
  bool finished_ = false;
  Status status_ = Status::Ok();
};

class ReplayVerifier final : public FrameObserver {
 public:
  ReplayVerifier(const ReplaySource* source, const ChannelBus* bus) : source_(source), bus_(bus) {}
  void OnFrameEnd(int64_t frame, Duration now, const std::vector<uint64_t>& hashes) override;

  int64_t frames_verified() const { return verified_; }
  // Empty while every frame matched; else names the first frame, channel and task that differ.
  const std::string& first_difference() const { return first_difference_; }

 private:
  const ReplaySource* source_;
  const ChannelBus* bus_;
  int64_t verified_ = 0;
  std::string first_difference_;
};

}  // namespace toponav::exec::log
