// Typed latest-value mailboxes owned by the executive (design.md, "The executive").
//
// A channel holds the last published value with its stamp and a sequence number (0 = never
// published). Exactly one task writes a channel; any number read it. The executive runs tasks one
// at a time in table order, so a reader sees everything published by tasks earlier in the same
// frame and, for tasks later in the table, the value of the previous frame. Publishing copies the
// value into storage allocated at wiring time: no heap allocation after start as long as T itself
// does not allocate (messages are fixed-size structs).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "exec/hash.h"
#include "exec/status.h"
#include "exec/time.h"

namespace toponav::exec {

class ChannelBase {
 public:
  ChannelBase(std::string name, const std::type_info& type)
      : name_(std::move(name)), type_(&type) {}
  virtual ~ChannelBase() = default;
  ChannelBase(const ChannelBase&) = delete;
  ChannelBase& operator=(const ChannelBase&) = delete;

  const std::string& name() const { return name_; }
  const std::type_info& type() const { return *type_; }
  uint64_t seq() const { return seq_; }
  Duration stamp() const { return stamp_; }

  // Hash of sequence number, stamp and value; recorded every frame and checked on replay.
  virtual uint64_t Hash() const = 0;

 protected:
  uint64_t seq_ = 0;
  Duration stamp_{0};

 private:
  std::string name_;
  const std::type_info* type_;
};

template <Hashable T>
class Channel final : public ChannelBase {
 public:
  explicit Channel(std::string name) : ChannelBase(std::move(name), typeid(T)) {}

  void Publish(const T& value, Duration stamp) {
    value_ = value;
    stamp_ = stamp;
    ++seq_;
  }
  const T& value() const { return value_; }

  // Cached per sequence number: a channel published at 10 Hz is hashed 10 times a second, not
  // at the 50 Hz frame rate.
  uint64_t Hash() const override {
    if (hashed_seq_ == seq_ && seq_ != 0) return hash_;
    Hasher h;
    h.Add(seq_);
    h.Add(static_cast<int64_t>(stamp_.count()));
    value_.HashInto(h);
    hash_ = h.digest();
    hashed_seq_ = seq_;
    return hash_;
  }

 private:
  T value_{};
  mutable uint64_t hash_ = 0;
  mutable uint64_t hashed_seq_ = 0;
};

// A task's handle to read a channel.
template <typename T>
class Reader {
 public:
  Reader() = default;
  explicit Reader(const Channel<T>* channel) : channel_(channel) {}

  bool has_value() const { return channel_ != nullptr && channel_->seq() > 0; }
  const T& value() const { return channel_->value(); }
  uint64_t seq() const { return channel_ == nullptr ? 0 : channel_->seq(); }
  Duration stamp() const { return channel_->stamp(); }
  // True when the channel has a value stamped no more than max_age before now.
  bool IsFresh(Duration now, Duration max_age) const {
    return has_value() && now - channel_->stamp() <= max_age;
  }

 private:
  const Channel<T>* channel_ = nullptr;
};

// A task's handle to publish on a channel.
template <typename T>
class Writer {
 public:
  Writer() = default;
  explicit Writer(Channel<T>* channel) : channel_(channel) {}
  void Publish(const T& value, Duration stamp) { channel_->Publish(value, stamp); }

 private:
  Channel<T>* channel_ = nullptr;
};

// Where tasks declare their channels at wiring time. The executive checks the wiring at start:
// every channel read has exactly one writer, and every use of a name agrees on its type.
class ChannelBus {
 public:
  struct Endpoints {
    std::string producer;  // empty when nobody writes the channel
    std::vector<std::string> consumers;
  };

  // Attributes the following Provide/Subscribe calls to `task`.
  void BeginTask(std::string_view task) { current_task_ = task; }

  template <Hashable T>
  Writer<T> Provide(const std::string& name) {
    Channel<T>* channel = Lookup<T>(name);
    Endpoints& ends = endpoints_[name];
    if (!ends.producer.empty()) {
      errors_.push_back("channel '" + name + "' has two writers: '" + ends.producer + "' and '" +
                        current_task_ + "'");
    } else {
      ends.producer = current_task_;
    }
    return Writer<T>(channel);
  }

  template <Hashable T>
  Reader<T> Subscribe(const std::string& name) {
    Channel<T>* channel = Lookup<T>(name);
    endpoints_[name].consumers.push_back(current_task_);
    return Reader<T>(channel);
  }

  // A read handle for something that is not a task (telemetry, tests), after wiring. Empty
  // (has_value() false) when no channel of that name and type exists. Not counted as a reader.
  template <Hashable T>
  Reader<T> Peek(const std::string& name) const {
    auto it = channels_.find(name);
    if (it == channels_.end() || it->second->type() != typeid(T)) return Reader<T>();
    return Reader<T>(static_cast<const Channel<T>*>(it->second.get()));
  }

  // All wiring errors found so far (missing writers, duplicate writers, type clashes).
  Status Validate() const;

  // Channels in a fixed order (by name), the order of the per-frame hash vector.
  const std::vector<ChannelBase*>& channels() const { return ordered_; }
  const Endpoints& endpoints(const std::string& name) const { return endpoints_.at(name); }

 private:
  template <Hashable T>
  Channel<T>* Lookup(const std::string& name) {
    auto it = channels_.find(name);
    if (it == channels_.end()) {
      auto owned = std::make_unique<Channel<T>>(name);
      Channel<T>* raw = owned.get();
      channels_.emplace(name, std::move(owned));
      Reorder();
      return raw;
    }
    if (it->second->type() != typeid(T)) {
      errors_.push_back("channel '" + name + "' used with two types by '" + current_task_ + "'");
      orphans_.push_back(std::make_unique<Channel<T>>(name));
      return static_cast<Channel<T>*>(orphans_.back().get());
    }
    return static_cast<Channel<T>*>(it->second.get());
  }
  void Reorder();

  std::string current_task_;
  std::map<std::string, std::unique_ptr<ChannelBase>> channels_;
  std::map<std::string, Endpoints> endpoints_;
  std::vector<std::unique_ptr<ChannelBase>> orphans_;
  std::vector<ChannelBase*> ordered_;
  std::vector<std::string> errors_;
};

}  // namespace toponav::exec
