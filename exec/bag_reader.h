// A sequential reader of ROS 1 bag v2.0 files (http://wiki.ros.org/Bags/Format/2.0) that trusts
// nothing in the file. Unlike rosbag::View it needs no index, so a bag cut short by a crash or
// power loss reads up to its last complete chunk; every length is checked against the file, and
// any inconsistency stops reading with an error naming the file and the byte offset.
// Chunks may be uncompressed, bz2 or lz4.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "exec/ros_wire.h"
#include "exec/status.h"

namespace toponav::exec {

struct BagMessage {
  std::string topic;
  std::string datatype;
  int64_t time_ns = 0;
  std::vector<uint8_t> data;
  uint64_t offset = 0;  // file offset of the chunk that holds the record
};

class BagReader {
 public:
  Status Open(const std::string& path);
  // The next message in file order. False at the end of the readable data or on an error;
  // then status() says which (ok at a clean end).
  bool Next(BagMessage* out);

  const Status& status() const { return status_; }
  // True when the file ended inside a chunk or before its index: a log cut short.
  bool truncated() const { return truncated_; }
  uint64_t file_size() const { return file_size_; }
  uint64_t position() const { return pos_; }
  const std::string& path() const { return path_; }

 private:
  struct Connection {
    std::string topic;
    std::string datatype;
  };
  bool LoadNextChunk();
  bool ParseInnerRecord(BagMessage* out);
  bool ReadIndexSection();
  bool Fail(uint64_t offset, const std::string& what);

  std::ifstream file_;
  std::string path_;
  uint64_t file_size_ = 0;
  uint64_t pos_ = 0;
  uint64_t index_pos_ = 0;
  uint32_t chunk_count_ = 0;
  std::vector<uint8_t> chunk_;
  size_t chunk_cursor_ = 0;
  uint64_t chunk_offset_ = 0;
  std::map<uint32_t, Connection> connections_;
  std::set<uint64_t> chunk_offsets_;
  Status status_ = Status::Ok();
  bool truncated_ = false;
  bool done_ = false;
};

}  // namespace toponav::exec
