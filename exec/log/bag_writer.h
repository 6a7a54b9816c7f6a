// A thin wrapper over rosbag::Bag that writes pre-serialized messages. ROS 1's headers do not
// compile as C++20 (they use std::allocator::rebind), so bag_writer.cc is the one C++17
// translation unit that includes them, and this header stays plain C++17.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace toponav::exec::log {

// What a ROS 1 connection needs to know about a message type.
struct RosMessageType {
  const char* datatype;    // e.g. "nav_msgs/Odometry"
  const char* md5sum;      // the ROS type hash
  const char* definition;  // full message definition text
};

class BagWriter {
 public:
  // Opens `path` for writing with uncompressed chunks of about `chunk_kb`: written as
  // ActivePathFor(path) and renamed to `path` by Close. Null and *error set when the file cannot
  // be created. No exception of rosbag's ever leaves this class (its destructor included).
  static std::unique_ptr<BagWriter> Open(const std::string& path, int chunk_kb, std::string* error);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Writes one serialized message stamped `time_ns` (since the Unix epoch). False on I/O error.
  bool Write(const std::string& topic, const RosMessageType& type, int64_t time_ns,
             const uint8_t* data, size_t size, std::string* error);
  // Ends the bag (index and header when the disk takes them) and renames it to its final name.
  // After a failed Write the bag keeps what it had written; Close then only renames it.
  bool Close(std::string* error);
  static std::string ActivePathFor(const std::string& path);

 private:
  struct Impl;
  explicit BagWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace toponav::exec::log
