#include "exec/log/recorder.h"

#include <algorithm>

namespace toponav::exec::log {

// Records each Read's result into the frame's DeviceBytes message (capacity reserved up front).
class Recorder::TapStream final : public ByteStream {
 public:
  TapStream(std::string name, ByteStream* inner, size_t max_bytes) : inner_(inner) {
    msg_.stream = std::move(name);
    msg_.data.reserve(max_bytes);
    msg_.reads.reserve(256);
    msg_.connection_ids.reserve(256);
    topic_ = std::string(log::kTopicDevicePrefix) + msg_.stream;
  }
  size_t Read(std::span<uint8_t> out) override {
    const size_t n = inner_->Read(out);
    const uint64_t id = inner_->connection_id();
    if (n > 0 || id != last_id_) {
      msg_.reads.push_back(static_cast<uint32_t>(n));
      msg_.connection_ids.push_back(id);
      msg_.data.insert(msg_.data.end(), out.begin(), out.begin() + static_cast<ptrdiff_t>(n));
    }
    last_id_ = id;
    return n;
  }
  bool Write(std::span<const uint8_t> bytes) override { return inner_->Write(bytes); }
  uint64_t connection_id() const override { return inner_->connection_id(); }
  log::DeviceBytes& message() { return msg_; }
  const std::string& topic() const { return topic_; }

 private:
  ByteStream* inner_;
  uint64_t last_id_ = 0;
  log::DeviceBytes msg_;
  std::string topic_;
};

Recorder::Recorder(std::unique_ptr<BagWriter> bag) : bag_(std::move(bag)) {
  scratch_.reserve(1 << 16);
}

Recorder::~Recorder() {
  if (!closed_) Close("{}", Duration(0));
}

std::unique_ptr<Recorder> Recorder::Open(const std::string& path, int chunk_kb, Status* status) {
  std::string error;
  std::unique_ptr<BagWriter> bag = BagWriter::Open(path, chunk_kb, &error);
  if (!bag) {
    *status = Status::Error("cannot write log " + path + ": " + error);
    return nullptr;
  }
  *status = Status::Ok();
  return std::unique_ptr<Recorder>(new Recorder(std::move(bag)));
}

ByteStream* Recorder::Tap(const std::string& name, ByteStream* inner, size_t max_bytes_per_frame) {
  taps_.push_back(std::make_unique<TapStream>(name, inner, max_bytes_per_frame));
  return taps_.back().get();
}

void Recorder::Write(const std::string& topic, const RosMessageType& type, Duration now,
                     const std::vector<uint8_t>& bytes, bool digest) {
  if (!status_.ok() || closed_) {
    ++dropped_messages_;
    dropped_bytes_ += static_cast<int64_t>(bytes.size());
    return;
  }
  if (digest) {
    frame_digest_.Add(std::string_view(topic));
    frame_digest_.AddBytes(bytes.data(), bytes.size());
  }
  std::string error;
  if (!bag_->Write(topic, type, BagTimeNs(now), bytes.data(), bytes.size(), &error)) {
    Stop(Status::Error("recording stopped at frame " + std::to_string(frame_) + ": " + error));
    ++dropped_messages_;
    dropped_bytes_ += static_cast<int64_t>(bytes.size());
    return;
  }
  ++written_messages_;
}

void Recorder::Stop(Status why) {
  status_ = std::move(why);
  stopped_at_frame_ = frame_;
}

void Recorder::WatchSpace(std::function<uint64_t()> free_bytes, uint64_t floor_bytes,
                          int every_frames) {
  free_bytes_ = std::move(free_bytes);
  floor_bytes_ = floor_bytes;
  space_every_frames_ = std::max(1, every_frames);
}

void Recorder::CheckSpace(int64_t frame) {
  if (!free_bytes_ || !status_.ok() || frame % space_every_frames_ != 0) return;
  const uint64_t left = free_bytes_();
  if (left >= floor_bytes_) return;
  Stop(Status::Error("recording stopped at frame " + std::to_string(frame) + ": " +
                     std::to_string(left / 1024) + " kB left on the disk, below the " +
                     std::to_string(floor_bytes_ / 1024) +
                     " kB kept for the map and the summary (record.keep_free_mb)"));
}

void Recorder::WriteMeta(const std::string& json) {
  log::RunInfo info;
  info.json = json;
  info.check = info.ComputeCheck();
  scratch_.clear();
  info.Serialize(&scratch_);
  Write(log::kTopicMeta, log::RunInfo::kType, Duration(0), scratch_, /*digest=*/false);
}

void Recorder::WriteTelemetry(const std::string& topic, const RosMessageType& type, Duration now,
                              const std::vector<uint8_t>& serialized) {
  Write(topic, type, now, serialized, /*digest=*/true);
}

void Recorder::OnIrregularSchedule(int64_t frame, Duration now,
                                   const std::vector<uint8_t>& actions) {
  schedule_msg_.frame = static_cast<uint64_t>(frame);
  schedule_msg_.actions = actions;  // same size every frame: no allocation after the first
  scratch_.clear();
  schedule_msg_.Serialize(&scratch_);
  Write(log::kTopicSchedule, log::Schedule::kType, now, scratch_, /*digest=*/true);
}

void Recorder::OnFrameEnd(int64_t frame, Duration now, const std::vector<uint64_t>& hashes) {
  frame_ = frame;
  CheckSpace(frame);
  for (auto& tap : taps_) {
    log::DeviceBytes& msg = tap->message();
    if (!msg.reads.empty()) {
      msg.frame = static_cast<uint64_t>(frame);
      scratch_.clear();
      msg.Serialize(&scratch_);
      Write(tap->topic(), log::DeviceBytes::kType, now, scratch_, /*digest=*/true);
    }
    msg.reads.clear();
    msg.connection_ids.clear();
    msg.data.clear();
  }
  frame_msg_.frame = static_cast<uint64_t>(frame);
  frame_msg_.records_digest = frame_digest_.digest();
  frame_msg_.hashes = hashes;
  frame_msg_.check = frame_msg_.ComputeCheck();
  scratch_.clear();
  frame_msg_.Serialize(&scratch_);
  Write(log::kTopicFrame, log::FrameHashes::kType, now, scratch_, /*digest=*/false);
  frame_digest_ = Hasher();
}

void Recorder::Close(const std::string& summary_json, Duration now) {
  if (closed_) return;
  log::RunInfo info;
  info.json = summary_json;
  info.check = info.ComputeCheck();
  scratch_.clear();
  info.Serialize(&scratch_);
  Write(log::kTopicSummary, log::RunInfo::kType, now, scratch_, /*digest=*/false);
  std::string error;
  if (!bag_->Close(&error) && status_.ok()) Stop(Status::Error("closing log: " + error));
  closed_ = true;
}

}  // namespace toponav::exec::log
