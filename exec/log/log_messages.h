// The executive's own record types in the ROS 1 bag (package name toponav_msgs). Their
// definitions travel in each connection header, so Foxglove and rqt_bag can decode them.
//
//   toponav_msgs/DeviceBytes  uint64 frame, string stream, uint32[] reads,
//                             uint64[] connection_ids, uint8[] data
//       Everything a driver read from one device stream in one frame; `reads` holds the length
//       returned by each Read call (empty reads only when the connection changed in them) and
//       `connection_ids` the stream's connection id after it, so replay returns exactly the same
//       chunks and reconnections at the same calls.
//   toponav_msgs/FrameHashes  uint64 frame, uint64 records_digest, uint64[] hashes, uint64 check
//       Written last in every frame: the hash of every channel (ChannelBus order), a digest of
//       every other record of the frame, and a check over this record, so one flipped byte
//       anywhere in a frame's records is reported as corruption.
//   toponav_msgs/Schedule     uint64 frame, uint8[] actions
//       Written only in a frame where the executive, on the real clock, did not run every released
//       task as usual (a skip_next or degrade policy, background work shed in a late frame, frames
//       skipped to catch up): one exec::TaskAction per task-table row. Replay applies it, so a run
//       that overran on the robot replays bit for bit on any machine.
//   toponav_msgs/RunInfo      string json, uint64 check
//       /toponav/meta before frame 0 (config, seed, channels, task table) and /toponav/summary
//       at the end (statistics, run hash).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exec/hash.h"
#include "exec/log/bag_writer.h"
#include "exec/log/ros_wire.h"

namespace toponav::exec::log {

struct DeviceBytes {
  uint64_t frame = 0;
  std::string stream;
  std::vector<uint32_t> reads;
  std::vector<uint64_t> connection_ids;
  std::vector<uint8_t> data;

  static constexpr RosMessageType kType = {
      "toponav_msgs/DeviceBytes", "4ce1c46d372facc4c67c4ff5f157b64c",
      "uint64 frame\nstring stream\nuint32[] reads\nuint64[] connection_ids\nuint8[] data\n"};
  void Serialize(std::vector<uint8_t>* out) const {
    RosWriter w(out);
    w.Scalar(frame);
    w.String(stream);
    w.Vector(reads);
    w.Vector(connection_ids);
    w.Vector(data);
  }
  bool Parse(RosCursor* c) {
    return c->U64(&frame) && c->String(&stream) && c->Vector(&reads) &&
           c->Vector(&connection_ids) && c->Vector(&data) && connection_ids.size() == reads.size();
  }
};

struct FrameHashes {
  uint64_t frame = 0;
  uint64_t records_digest = 0;
  std::vector<uint64_t> hashes;
  uint64_t check = 0;

  static constexpr RosMessageType kType = {
      "toponav_msgs/FrameHashes", "f99a4c3452010d9df1315b4c2d50a13a",
      "uint64 frame\nuint64 records_digest\nuint64[] hashes\nuint64 check\n"};
  uint64_t ComputeCheck() const {
    Hasher h;
    h.Add(frame);
    h.Add(records_digest);
    h.AddBytes(hashes.data(), hashes.size() * sizeof(uint64_t));
    return h.digest();
  }
  void Serialize(std::vector<uint8_t>* out) const {
    RosWriter w(out);
    w.Scalar(frame);
    w.Scalar(records_digest);
    w.Vector(hashes);
    w.Scalar(check);
  }
  bool Parse(RosCursor* c) {
    return c->U64(&frame) && c->U64(&records_digest) && c->Vector(&hashes) && c->U64(&check) &&
           check == ComputeCheck();
  }
};

struct Schedule {
  uint64_t frame = 0;
  std::vector<uint8_t> actions;

  static constexpr RosMessageType kType = {"toponav_msgs/Schedule",
                                           "8c7fc2325ae6a708cc4d2b4e5dcca46b",
                                           "uint64 frame\nuint8[] actions\n"};
  void Serialize(std::vector<uint8_t>* out) const {
    RosWriter w(out);
    w.Scalar(frame);
    w.Vector(actions);
  }
  bool Parse(RosCursor* c) { return c->U64(&frame) && c->Vector(&actions); }
};

struct RunInfo {
  std::string json;
  uint64_t check = 0;

  static constexpr RosMessageType kType = {
      "toponav_msgs/RunInfo", "8833beadfd21f98eec4d752284c9c77f", "string json\nuint64 check\n"};
  uint64_t ComputeCheck() const {
    Hasher h;
    h.Add(std::string_view(json));
    return h.digest();
  }
  void Serialize(std::vector<uint8_t>* out) const {
    RosWriter w(out);
    w.String(json);
    w.Scalar(check);
  }
  bool Parse(RosCursor* c) { return c->String(&json) && c->U64(&check) && check == ComputeCheck(); }
};

inline constexpr const char* kTopicMeta = "/toponav/meta";
inline constexpr const char* kTopicSummary = "/toponav/summary";
inline constexpr const char* kTopicFrame = "/toponav/frame";
inline constexpr const char* kTopicSchedule = "/toponav/schedule";
inline constexpr const char* kTopicDevicePrefix = "/toponav/device/";

}  // namespace toponav::exec::log
