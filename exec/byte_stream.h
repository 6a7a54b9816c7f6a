// A byte stream to or from a device: a serial port, a pseudo-terminal, the in-memory pipe between
// a simulated device and its driver, or a log being replayed. HAL backends read and write through
// this interface so that the executive can record every byte a driver received and feed the same
// bytes back on replay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace toponav::exec {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Copies up to out.size() available bytes into `out` without blocking; returns the count.
  virtual size_t Read(std::span<uint8_t> out) = 0;
  // Queues bytes for the device; returns false when the device is gone.
  virtual bool Write(std::span<const uint8_t> bytes) = 0;
  // Changes whenever the stream reconnects to its device (a serial port reopened after an
  // unplug), so a driver with a session state (the URG's SCIP handshake) can start over at once.
  virtual uint64_t connection_id() const { return 0; }
};

// Drains what `port` has into `parser` (anything with Push(span) and dropped_bytes()), at most
// `max_reads` reads of `buffer`, so a flooding device cannot hold up the frame; returns the
// parser's count of bytes dropped on a full buffer, for the driver's health.
template <typename Parser>
uint64_t ReadInto(ByteStream* port, std::span<uint8_t> buffer, int max_reads, Parser* parser) {
  for (int i = 0; i < max_reads; ++i) {
    const size_t n = port->Read(buffer);
    if (n == 0) break;
    parser->Push(buffer.first(n));
  }
  return parser->dropped_bytes();
}

// A bounded FIFO of bytes with a fixed capacity allocated at construction (no allocation when
// used). Writes past the capacity drop the excess, as a UART's buffer would.
class BytePipe {
 public:
  explicit BytePipe(size_t capacity) : buffer_(capacity) {}
  size_t Push(std::span<const uint8_t> bytes);
  size_t Pop(std::span<uint8_t> out);
  size_t size() const { return size_; }
  size_t dropped() const { return dropped_; }

 private:
  std::vector<uint8_t> buffer_;
  size_t head_ = 0;
  size_t size_ = 0;
  size_t dropped_ = 0;
};

// The two ends of a simulated serial link: the driver reads what the device pushed into `rx` and
// writes commands into `tx`.
class PipeStream final : public ByteStream {
 public:
  PipeStream(BytePipe* rx, BytePipe* tx) : rx_(rx), tx_(tx) {}
  size_t Read(std::span<uint8_t> out) override { return rx_->Pop(out); }
  bool Write(std::span<const uint8_t> bytes) override {
    if (tx_ != nullptr) tx_->Push(bytes);
    return true;
  }

 private:
  BytePipe* rx_;
  BytePipe* tx_;
};

}  // namespace toponav::exec
