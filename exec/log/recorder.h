// Writes a run to a ROS 1 bag (design.md, "Logs and replay"): every byte each driver read
// (toponav_msgs/DeviceBytes), every frame's channel hashes (toponav_msgs/FrameHashes), the run's
// meta data and statistics (toponav_msgs/RunInfo), and telemetry in standard message types that
// the composition root serializes, for RViz, Foxglove and PlotJuggler.
//
// Chunks are written uncompressed and small (`chunk_kb`), so a log cut short by a crash or power
// loss keeps every complete chunk. I/O errors never reach the tasks: the recorder stops, keeps
// what it wrote, counts what it dropped from then on, and reports through status(); the control
// loop runs on. With a space watch it also stops, the same way, before the disk is full.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exec/byte_stream.h"
#include "exec/executive.h"
#include "exec/log/bag_writer.h"
#include "exec/log/log_messages.h"
#include "exec/status.h"

namespace toponav::exec::log {

class Recorder final : public FrameObserver {
 public:
  static std::unique_ptr<Recorder> Open(const std::string& path, int chunk_kb, Status* status);
  ~Recorder() override;

  // Returns a stream that forwards to `inner` and records what each Read returned under
  // `name`. Buffers for `max_bytes_per_frame` are allocated here, not in the frame loop.
  ByteStream* Tap(const std::string& name, ByteStream* inner, size_t max_bytes_per_frame);

  void WriteMeta(const std::string& json);
  // One serialized telemetry message, stamped with the frame time and covered by the frame's
  // record digest. Call from a FrameObserver registered before the recorder.
  void WriteTelemetry(const std::string& topic, const RosMessageType& type, Duration now,
                      const std::vector<uint8_t>& serialized);

  // A message after the last frame (the explored map once the run is over): in the log, but in no
  // frame's record digest.
  void WriteFinal(const std::string& topic, const RosMessageType& type, Duration now,
                  const std::vector<uint8_t>& serialized) {
    Write(topic, type, now, serialized, /*digest=*/false);
  }

  void OnIrregularSchedule(int64_t frame, Duration now,
                           const std::vector<uint8_t>& actions) override;
  void OnFrameEnd(int64_t frame, Duration now, const std::vector<uint64_t>& hashes) override;
  // Writes the summary and the index, and closes the bag.
  void Close(const std::string& summary_json, Duration now);

  // Every `every_frames` frames, asks `free_bytes` (statvfs of the log's file system on the
  // robot; a test's own function) and stops recording when fewer than `floor_bytes` are left, so
  // that the map and the summary still fit. Call before the first frame.
  void WatchSpace(std::function<uint64_t()> free_bytes, uint64_t floor_bytes, int every_frames);

  const Status& status() const { return status_; }
  // Messages (and their bytes) not written since recording stopped.
  int64_t dropped_messages() const { return dropped_messages_; }
  int64_t dropped_bytes() const { return dropped_bytes_; }
  // Messages written, and the frame at which recording stopped (-1: it did not).
  int64_t written_messages() const { return written_messages_; }
  int64_t stopped_at_frame() const { return stopped_at_frame_; }
  // Bag stamps are frame times from an epoch: by default a fixed 1 s (simulation: identical runs
  // give identical logs); on the robot the wall clock when the run started (SetEpochNs), so that
  // RViz, Foxglove and PlotJuggler show the run at the time it was.
  int64_t BagTimeNs(Duration now) const { return now.count() + epoch_ns_; }
  void SetEpochNs(int64_t epoch_ns) { epoch_ns_ = epoch_ns; }
  static constexpr int64_t kFixedEpochNs = 1'000'000'000;

 private:
  class TapStream;
  explicit Recorder(std::unique_ptr<BagWriter> bag);
  void Write(const std::string& topic, const RosMessageType& type, Duration now,
             const std::vector<uint8_t>& bytes, bool digest);
  void Stop(Status why);
  void CheckSpace(int64_t frame);

  std::unique_ptr<BagWriter> bag_;
  std::vector<std::unique_ptr<TapStream>> taps_;
  std::vector<uint8_t> scratch_;
  std::string topic_scratch_;
  Hasher frame_digest_;
  log::FrameHashes frame_msg_;
  log::Schedule schedule_msg_;
  Status status_ = Status::Ok();
  bool closed_ = false;
  int64_t epoch_ns_ = kFixedEpochNs;
  int64_t frame_ = 0;
  int64_t dropped_messages_ = 0, dropped_bytes_ = 0, written_messages_ = 0;
  int64_t stopped_at_frame_ = -1;
  std::function<uint64_t()> free_bytes_;
  uint64_t floor_bytes_ = 0;
  int space_every_frames_ = 0;
};

}  // namespace toponav::exec::log
