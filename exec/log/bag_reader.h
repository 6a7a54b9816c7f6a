// A sequential reader of ROS 1 bag v2.0 files (http://wiki.ros.org/Bags/Format/2.0) that trusts
// nothing in the file. Unlike rosbag::View it needs no index, so a bag cut short by a crash or
// power loss reads up to its last complete chunk. It checks everything it can against
// everything else: record lengths against the file, the index records after each chunk against
// the chunk's messages, the chunk infos and connections of the final index against the chunks,
// the header's counts and padding. Any inconsistency stops reading with an error naming the file
// and the byte offset. Chunks may be uncompressed, bz2 or lz4.
#pragma once

#include <cstdint>
#include <deque>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "exec/log/ros_wire.h"
#include "exec/status.h"

namespace toponav::exec::log {

struct BagConnection {
  std::string topic;
  std::string datatype;
  std::string md5sum;
  std::string definition;
  bool operator==(const BagConnection&) const = default;
};

struct BagMessage {
  const BagConnection* connection = nullptr;
  std::string topic;
  int64_t time_ns = 0;
  std::vector<uint8_t> data;
  uint64_t offset = 0;  // file offset of the chunk that holds the record
};

class BagReader {
 public:
  Status Open(const std::string& path);
  // The next message in file order. False at the end of the readable data or on an error;
  // then status() says which (ok only at a clean, complete end).
  bool Next(BagMessage* out);

  const Status& status() const { return status_; }
  // True when the file ended inside a chunk or before its index: a log cut short.
  bool truncated() const { return truncated_; }
  uint64_t file_size() const { return file_size_; }
  uint64_t position() const { return pos_; }
  const std::string& path() const { return path_; }

 private:
  struct Record {
    uint64_t offset = 0;
    std::map<std::string, std::string> fields;
    uint8_t op = 0;
    std::vector<uint8_t> data;
  };
  struct ChunkSummary {
    uint64_t offset = 0;
    uint64_t start_time = 0;  // raw ROS time (sec | nsec << 32)
    uint64_t end_time = 0;
    std::map<uint32_t, uint32_t> counts;  // messages per connection
  };
  struct Pending {
    uint32_t conn = 0;
    uint64_t time = 0;
    uint32_t inner_offset = 0;
    std::vector<uint8_t> data;
  };

  // Reads the record at pos_ (header and data). False at EOF (clean) or on error.
  bool ReadRecord(Record* r, bool* at_end);
  bool LoadNextChunk();
  bool ParseChunk(const Record& chunk, const std::vector<uint8_t>& bytes);
  bool CheckIndexData(const Record& r, std::map<uint32_t, uint32_t>* indexed);
  bool ReadIndexSection();
  bool CutShort(uint64_t offset, const std::string& what);
  bool Fail(uint64_t offset, const std::string& what);

  std::ifstream file_;
  std::string path_;
  uint64_t file_size_ = 0;
  uint64_t pos_ = 0;
  uint64_t index_pos_ = 0;
  uint32_t conn_count_ = 0;
  uint32_t chunk_count_ = 0;
  std::map<uint32_t, BagConnection> connections_;
  std::vector<ChunkSummary> chunks_;
  std::deque<Pending> pending_;
  std::map<uint32_t, std::pair<uint32_t, uint64_t>> chunk_messages_;  // offset -> conn, time
  uint64_t chunk_offset_ = 0;
  Status status_ = Status::Ok();
  bool truncated_ = false;
  bool done_ = false;
};

}  // namespace toponav::exec::log
