// Compiled as C++17: see bag_writer.h.
#include "exec/log/bag_writer.h"

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>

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

struct BagWriter::Impl {
  rosbag::Bag bag;
};

BagWriter::BagWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BagWriter::~BagWriter() {
  std::string ignored;
  Close(&ignored);
}

std::unique_ptr<BagWriter> BagWriter::Open(const std::string& path, int chunk_kb,
                                           std::string* error) {
  auto impl = std::make_unique<Impl>();
  try {
    impl->bag.open(path, rosbag::bagmode::Write);
    impl->bag.setCompression(rosbag::compression::Uncompressed);
    impl->bag.setChunkThreshold(static_cast<uint32_t>(chunk_kb < 1 ? 1 : chunk_kb) * 1024U);
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
  return std::unique_ptr<BagWriter>(new BagWriter(std::move(impl)));
}

bool BagWriter::Write(const std::string& topic, const RosMessageType& type, int64_t time_ns,
                      const uint8_t* data, size_t size, std::string* error) {
  if (!impl_->bag.isOpen()) {
    *error = "log is closed";
    return false;
  }
  try {
    const ros::Time stamp(static_cast<uint32_t>(time_ns / 1000000000),
                          static_cast<uint32_t>(time_ns % 1000000000));
    impl_->bag.write(topic, stamp, Serialized{&type, data, static_cast<uint32_t>(size)});
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

bool BagWriter::Close(std::string* error) {
  try {
    if (impl_ && impl_->bag.isOpen()) impl_->bag.close();
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

}  // namespace toponav::exec::log
