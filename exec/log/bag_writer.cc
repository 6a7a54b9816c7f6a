// Compiled as C++17: see bag_writer.h.
#include "exec/log/bag_writer.h"

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace toponav::exec::log {
namespace {

// A message that is already serialized; its type is carried per instance, as topic_tools'
// ShapeShifter does.
struct Serialized {
  const RosMessageType* type;
  const uint8_t* data;
  uint32_t size;
};

}  // namespace
}  // namespace toponav::exec::log

namespace ros {
namespace message_traits {
template <>
struct MD5Sum<toponav::exec::log::Serialized> {
  static const char* value(const toponav::exec::log::Serialized& m) { return m.type->md5sum; }
};
template <>
struct DataType<toponav::exec::log::Serialized> {
  static const char* value(const toponav::exec::log::Serialized& m) { return m.type->datatype; }
};
template <>
struct Definition<toponav::exec::log::Serialized> {
  static const char* value(const toponav::exec::log::Serialized& m) { return m.type->definition; }
};
}  // namespace message_traits
namespace serialization {
template <>
struct Serializer<toponav::exec::log::Serialized> {
  template <typename Stream>
  static void write(Stream& stream, const toponav::exec::log::Serialized& m) {
    std::memcpy(stream.advance(m.size), m.data, m.size);
  }
  static uint32_t serializedLength(const toponav::exec::log::Serialized& m) { return m.size; }
};
}  // namespace serialization
}  // namespace ros

namespace toponav::exec::log {

// rosbag::Bag's destructor closes the bag and lets an I/O exception out of it (a full disk while
// the index is written), which ends the process. So the bag lives on the heap: once a write or
// the close failed, it is never destroyed, only left to the process's exit (which flushes the
// file's buffer). The file keeps every chunk completed before the failure.
struct BagWriter::Impl {
  std::unique_ptr<rosbag::Bag> bag = std::make_unique<rosbag::Bag>();
  std::string path;         // the final name
  std::string active_path;  // written as this, renamed to `path` by Close
  bool failed = false;

  void Abandon() {
    failed = true;
    (void)bag.release();  // deliberately never destroyed: see above
  }
};

BagWriter::BagWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BagWriter::~BagWriter() {
  std::string ignored;
  Close(&ignored);
}

std::string BagWriter::ActivePathFor(const std::string& path) { return path + ".active"; }

std::unique_ptr<BagWriter> BagWriter::Open(const std::string& path, int chunk_kb,
                                           std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->active_path = ActivePathFor(path);
  try {
    impl->bag->open(impl->active_path, rosbag::bagmode::Write);
    impl->bag->setCompression(rosbag::compression::Uncompressed);
    impl->bag->setChunkThreshold(static_cast<uint32_t>(chunk_kb < 1 ? 1 : chunk_kb) * 1024U);
  } catch (const std::exception& e) {
    *error = e.what();
    impl->Abandon();
    return nullptr;
  }
  return std::unique_ptr<BagWriter>(new BagWriter(std::move(impl)));
}

bool BagWriter::Write(const std::string& topic, const RosMessageType& type, int64_t time_ns,
                      const uint8_t* data, size_t size, std::string* error) {
  if (impl_->failed || !impl_->bag || !impl_->bag->isOpen()) {
    *error = "log is closed";
    return false;
  }
  try {
    const ros::Time stamp(static_cast<uint32_t>(time_ns / 1000000000),
                          static_cast<uint32_t>(time_ns % 1000000000));
    impl_->bag->write(topic, stamp, Serialized{&type, data, static_cast<uint32_t>(size)});
  } catch (const std::exception& e) {
    *error = e.what();
    impl_->Abandon();
    return false;
  }
  return true;
}

bool BagWriter::Close(std::string* error) {
  if (!impl_ || impl_->path.empty()) return true;
  bool ok = !impl_->failed;
  if (ok) {
    try {
      if (impl_->bag->isOpen()) impl_->bag->close();
    } catch (const std::exception& e) {
      *error = e.what();
      impl_->Abandon();
      ok = false;
    }
  }
  // Under its final name once it is over, complete or not: a partial log still replays up to its
  // last complete chunk. A process that dies first leaves NAME.active, as `rosbag record` does.
  if (std::rename(impl_->active_path.c_str(), impl_->path.c_str()) != 0 && ok) {
    *error = impl_->path + ": " + std::strerror(errno);
    ok = false;
  }
  impl_->path.clear();
  return ok;
}

}  // namespace toponav::exec::log
