#include "exec/log/replay.h"

#include <algorithm>
#include <cstring>

#include "exec/log/log_messages.h"

namespace toponav::exec::log {

// Returns, read by read, the bytes recorded for the current frame.
class ReplaySource::Stream_ final : public ByteStream {
 public:
  void Load(const std::vector<uint32_t>& reads, const std::vector<uint64_t>& ids,
            std::vector<uint8_t> data) {
    reads_.assign(reads.begin(), reads.end());
    ids_.assign(ids.begin(), ids.end());
    data_ = std::move(data);
    cursor_ = 0;
  }
  void Clear() {
    reads_.clear();
    ids_.clear();
    data_.clear();
    cursor_ = 0;
  }
  size_t Read(std::span<uint8_t> out) override {
    if (reads_.empty()) return 0;
    // A driver asking for less than it got when recording has diverged; the hashes show it.
    const size_t n = std::min<size_t>({reads_.front(), out.size(), data_.size() - cursor_});
    std::memcpy(out.data(), data_.data() + cursor_, n);
    cursor_ += n;
    reads_.pop_front();
    connection_id_ = ids_.front();  // a reconnection happens in the same call as recorded
    ids_.pop_front();
    return n;
  }
  uint64_t connection_id() const override { return connection_id_; }
  bool Write(std::span<const uint8_t> /*bytes*/) override { return true; }

 private:
  std::deque<uint32_t> reads_;
  std::deque<uint64_t> ids_;
  uint64_t connection_id_ = 0;
  std::vector<uint8_t> data_;
  size_t cursor_ = 0;
};

ReplaySource::ReplaySource() {
  expected_types_[log::kTopicMeta] = log::RunInfo::kType;
  expected_types_[log::kTopicSummary] = log::RunInfo::kType;
  expected_types_[log::kTopicFrame] = log::FrameHashes::kType;
  expected_types_[log::kTopicSchedule] = log::Schedule::kType;
}

void ReplaySource::ExpectTopic(const std::string& topic, const RosMessageType& type) {
  expected_types_[topic] = type;
}

bool ReplaySource::CheckType(const BagMessage& msg) {
  const std::string device_prefix = log::kTopicDevicePrefix;
  const RosMessageType* type = nullptr;
  if (auto it = expected_types_.find(msg.topic); it != expected_types_.end()) {
    type = &it->second;
  } else if (msg.topic.rfind(device_prefix, 0) == 0) {
    type = &log::DeviceBytes::kType;
  }
  if (type == nullptr) {
    Corrupt(msg.offset, "unexpected topic '" + msg.topic + "'");
    return false;
  }
  const BagConnection& c = *msg.connection;
  if (c.datatype != type->datatype || c.md5sum != type->md5sum ||
      c.definition != type->definition) {
    Corrupt(msg.offset, "topic '" + msg.topic + "' has the wrong message type");
    return false;
  }
  return true;
}
ReplaySource::~ReplaySource() = default;

Status ReplaySource::Open(const std::string& path) {
  if (Status s = reader_.Open(path); !s.ok()) return s;
  BagMessage msg;
  if (!reader_.Next(&msg)) {
    return reader_.status().ok() ? Status::Error(path + ": log holds no records")
                                 : reader_.status();
  }
  log::RunInfo info;
  RosCursor c(msg.data.data(), msg.data.size());
  if (msg.topic != log::kTopicMeta || !CheckType(msg) || !info.Parse(&c)) {
    return Status::Error(path + ": corrupt log at byte offset " + std::to_string(msg.offset) +
                         ": first record is not a valid " + log::kTopicMeta);
  }
  meta_json_ = info.json;
  return Status::Ok();
}

ByteStream* ReplaySource::Stream(const std::string& name) {
  auto& slot = streams_[name];
  if (!slot) slot = std::make_unique<Stream_>();
  return slot.get();
}

void ReplaySource::Corrupt(uint64_t offset, const std::string& what) {
  status_ = Status::Error(reader_.path() + ": corrupt log at byte offset " +
                          std::to_string(offset) + ": " + what);
  finished_ = true;
  has_expected_ = false;
}

double ReplaySource::progress() const {
  return reader_.file_size() == 0
             ? 1.0
             : static_cast<double>(reader_.position()) / static_cast<double>(reader_.file_size());
}

bool ReplaySource::LoadNextFrame() {
  pending_.clear();
  has_expected_ = false;
  has_schedule_ = false;
  if (finished_) return false;
  const int64_t frame = loaded_frame_ + 1;
  Hasher digest;
  BagMessage msg;
  const std::string device_prefix = log::kTopicDevicePrefix;
  while (reader_.Next(&msg)) {
    if (!CheckType(msg)) return false;
    RosCursor c(msg.data.data(), msg.data.size());
    if (msg.topic == log::kTopicFrame) {
      log::FrameHashes fh;
      if (!fh.Parse(&c)) {
        Corrupt(msg.offset, "frame record fails its check");
        return false;
      }
      if (fh.frame != static_cast<uint64_t>(frame)) {
        Corrupt(msg.offset,
                "expected frame " + std::to_string(frame) + ", found " + std::to_string(fh.frame));
        return false;
      }
      if (fh.records_digest != digest.digest()) {
        Corrupt(msg.offset,
                "records of frame " + std::to_string(frame) + " do not match their digest");
        return false;
      }
      expected_ = std::move(fh.hashes);
      has_expected_ = true;
      loaded_frame_ = frame;
      return true;
    }
    if (msg.topic == log::kTopicSummary) {
      log::RunInfo info;
      if (!info.Parse(&c)) {
        Corrupt(msg.offset, "summary record fails its check");
        return false;
      }
      summary_json_ = info.json;
      continue;
    }
    digest.Add(std::string_view(msg.topic));
    digest.AddBytes(msg.data.data(), msg.data.size());
    if (msg.topic == log::kTopicSchedule) {
      log::Schedule schedule;
      if (!schedule.Parse(&c) || schedule.frame != static_cast<uint64_t>(frame) || has_schedule_) {
        Corrupt(msg.offset, "schedule record of frame " + std::to_string(frame) + " is invalid");
        return false;
      }
      schedule_ = std::move(schedule.actions);
      has_schedule_ = true;
      continue;
    }
    if (msg.topic.rfind(device_prefix, 0) == 0) {
      log::DeviceBytes dev;
      if (!dev.Parse(&c)) {
        Corrupt(msg.offset, "device record does not parse");
        return false;
      }
      if (streams_.count(dev.stream) == 0) {
        Corrupt(msg.offset, "device stream '" + dev.stream + "' has no driver");
        return false;
      }
      pending_.push_back(
          {dev.stream, std::move(dev.reads), std::move(dev.connection_ids), std::move(dev.data)});
    }
  }
  finished_ = true;
  if (!reader_.status().ok()) status_ = reader_.status();
  return false;
}

void ReplaySource::Advance(int64_t frame, Duration /*now*/) {
  for (auto& [name, stream] : streams_) stream->Clear();
  schedule_active_ = frame == loaded_frame_ && has_schedule_;
  if (frame != loaded_frame_) return;  // nothing recorded for this frame
  for (Pending& p : pending_)
    streams_[p.stream]->Load(p.reads, p.connection_ids, std::move(p.data));
  pending_.clear();
}

void ReplayVerifier::OnFrameEnd(int64_t frame, Duration /*now*/,
                                const std::vector<uint64_t>& hashes) {
  if (!first_difference_.empty()) return;
  if (!source_->has_expected() || source_->loaded_frame() != frame) {
    first_difference_ = "frame " + std::to_string(frame) + ": not in the log";
    return;
  }
  const std::vector<uint64_t>& expected = source_->expected_hashes();
  if (expected.size() != hashes.size()) {
    first_difference_ = "frame " + std::to_string(frame) + ": the log has " +
                        std::to_string(expected.size()) + " channels, this build " +
                        std::to_string(hashes.size());
    return;
  }
  for (size_t c = 0; c < hashes.size(); ++c) {
    if (hashes[c] == expected[c]) continue;
    const ChannelBase* channel = bus_->channels()[c];
    first_difference_ = "frame " + std::to_string(frame) + ", task '" +
                        bus_->endpoints(channel->name()).producer + "', channel '" +
                        channel->name() + "'";
    return;
  }
  ++verified_;
}

}  // namespace toponav::exec::log
