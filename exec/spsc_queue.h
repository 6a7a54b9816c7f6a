// A bounded, lock-free queue of byte records between exactly one producer thread and one consumer
// thread (a ring of fixed-size slots allocated at construction). Push never blocks and never
// allocates: a full queue or a record larger than a slot drops the record and counts it. The
// bridge to ROS (exec/app/ros/) uses one in each direction, so that a slow, missing or dead ROS
// master can never hold up a frame.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace toponav::exec {

class SpscByteQueue {
 public:
  struct Header {
    uint32_t tag = 0;      // what the record is (the user's numbering)
    uint32_t size = 0;     // bytes
    int64_t stamp_ns = 0;  // the user's stamp
    int64_t mono_ns = 0;   // when it was pushed (the user's clock; latency figures)
  };

  SpscByteQueue(size_t slots, size_t slot_bytes)
      : slots_(slots < 2 ? 2 : slots),
        slot_bytes_(slot_bytes),
        headers_(slots_),
        data_(slots_ * slot_bytes) {}

  // Producer side.
  bool Push(uint32_t tag, int64_t stamp_ns, int64_t mono_ns, std::span<const uint8_t> bytes) {
    if (bytes.size() > slot_bytes_) {
      dropped_oversize_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    const size_t head = head_.load(std::memory_order_relaxed);
    const size_t next = (head + 1) % slots_;
    if (next == tail_.load(std::memory_order_acquire)) {
      dropped_full_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    headers_[head] = {tag, static_cast<uint32_t>(bytes.size()), stamp_ns, mono_ns};
    if (!bytes.empty()) std::memcpy(&data_[head * slot_bytes_], bytes.data(), bytes.size());
    head_.store(next, std::memory_order_release);
    pushed_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  // Consumer side: the oldest record's header and bytes (into `out`, which must hold a slot);
  // false when the queue is empty.
  bool Pop(Header* header, std::span<uint8_t> out) {
    const size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    *header = headers_[tail];
    const size_t n = header->size <= out.size() ? header->size : out.size();
    if (n > 0) std::memcpy(out.data(), &data_[tail * slot_bytes_], n);
    header->size = static_cast<uint32_t>(n);
    tail_.store((tail + 1) % slots_, std::memory_order_release);
    return true;
  }

  size_t slot_bytes() const { return slot_bytes_; }
  size_t capacity() const { return slots_ - 1; }
  uint64_t pushed() const { return pushed_.load(std::memory_order_relaxed); }
  uint64_t dropped_full() const { return dropped_full_.load(std::memory_order_relaxed); }
  uint64_t dropped_oversize() const { return dropped_oversize_.load(std::memory_order_relaxed); }

 private:
  const size_t slots_;
  const size_t slot_bytes_;
  std::vector<Header> headers_;
  std::vector<uint8_t> data_;
  alignas(64) std::atomic<size_t> head_{0};  // next slot the producer writes
  alignas(64) std::atomic<size_t> tail_{0};  // next slot the consumer reads
  std::atomic<uint64_t> pushed_{0}, dropped_full_{0}, dropped_oversize_{0};
};

}  // namespace toponav::exec
