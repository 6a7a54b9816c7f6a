#include "exec/log/bag_reader.h"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <algorithm>
#include <cstring>

#include "exec/input_file.h"

namespace toponav::exec::log {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr size_t kMagicLen = sizeof(kMagic) - 1;
constexpr uint32_t kMaxHeader = 1 << 20;
constexpr uint32_t kMaxChunk = 1 << 28;
constexpr uint8_t kOpMsgData = 0x02;
constexpr uint8_t kOpFileHeader = 0x03;
constexpr uint8_t kOpIndexData = 0x04;
constexpr uint8_t kOpChunk = 0x05;
constexpr uint8_t kOpChunkInfo = 0x06;
constexpr uint8_t kOpConnection = 0x07;

using Fields = std::map<std::string, std::string>;

uint32_t LoadU32(const uint8_t* p) {
  uint32_t v = 0;
  std::memcpy(&v, p, 4);
  return v;
}

// Splits a record header (len-prefixed "name=value" fields). False when malformed.
bool ParseFields(const uint8_t* p, size_t n, Fields* fields) {
  size_t i = 0;
  while (i < n) {
    if (n - i < 4) return false;
    const uint32_t len = LoadU32(p + i);
    i += 4;
    if (len > n - i) return false;
    const auto* begin = reinterpret_cast<const char*>(p + i);
    const char* eq = static_cast<const char*>(std::memchr(begin, '=', len));
    if (eq == nullptr) return false;
    if (!fields->emplace(std::string(begin, eq), std::string(eq + 1, begin + len)).second) {
      return false;  // a field twice
    }
    i += len;
  }
  return true;
}

template <typename T>
bool FieldInt(const Fields& f, const char* name, T* v) {
  auto it = f.find(name);
  if (it == f.end() || it->second.size() != sizeof(T)) return false;
  std::memcpy(v, it->second.data(), sizeof(T));
  return true;
}

bool FieldText(const Fields& f, const char* name, std::string* v) {
  auto it = f.find(name);
  if (it == f.end()) return false;
  *v = it->second;
  return true;
}

int64_t TimeNs(uint64_t raw) {
  return static_cast<int64_t>(raw & 0xffffffffULL) * 1'000'000'000 +
         static_cast<int64_t>(raw >> 32);
}

// Only the keys a connection record may carry; anything else is corruption.
bool ParseConnectionHeader(const uint8_t* p, size_t n, BagConnection* c) {
  Fields f;
  if (!ParseFields(p, n, &f)) return false;
  for (const auto& [key, value] : f) {
    if (key != "topic" && key != "type" && key != "md5sum" && key != "message_definition" &&
        key != "callerid" && key != "latching") {
      return false;
    }
  }
  // The record header carries the topic; rosbag does not repeat it here, others may.
  if (auto it = f.find("topic"); it != f.end() && it->second != c->topic) return false;
  return FieldText(f, "type", &c->datatype) && FieldText(f, "md5sum", &c->md5sum) &&
         c->md5sum.size() == 32 && FieldText(f, "message_definition", &c->definition);
}

}  // namespace

bool BagReader::Fail(uint64_t offset, const std::string& what) {
  status_ =
      Status::Error(path_ + ": corrupt log at byte offset " + std::to_string(offset) + ": " + what);
  done_ = true;
  return false;
}

bool BagReader::CutShort(uint64_t offset, const std::string& what) {
  truncated_ = true;
  status_ = Status::Error(path_ + ": log cut short at byte offset " + std::to_string(offset) +
                          " (" + what + "); every complete chunk before it was read");
  done_ = true;
  return false;
}

Status BagReader::Open(const std::string& path) {
  path_ = path;
  if (Status s = CheckInputFile(path, "log"); !s.ok()) return s;
  file_.open(path, std::ios::binary);
  if (!file_) return Status::Error(path + ": cannot open log");
  file_.seekg(0, std::ios::end);
  file_size_ = static_cast<uint64_t>(file_.tellg());
  file_.seekg(0);
  char magic[kMagicLen] = {};
  if (!file_.read(magic, kMagicLen) || std::memcmp(magic, kMagic, kMagicLen) != 0) {
    return Status::Error(path + ": not a ROS bag v2.0 (bad magic at byte offset 0)");
  }
  pos_ = kMagicLen;
  Record header;
  bool at_end = false;
  if (!ReadRecord(&header, &at_end)) {
    return status_.ok() ? Status::Error(path + ": log cut short inside its file header") : status_;
  }
  if (header.op != kOpFileHeader || !FieldInt(header.fields, "index_pos", &index_pos_) ||
      !FieldInt(header.fields, "conn_count", &conn_count_) ||
      !FieldInt(header.fields, "chunk_count", &chunk_count_) || header.fields.size() != 4) {
    return Status::Error(path + ": bad file header at byte offset " + std::to_string(kMagicLen));
  }
  if (std::any_of(header.data.begin(), header.data.end(), [](uint8_t b) { return b != ' '; })) {
    return Status::Error(path + ": corrupt file header padding at byte offset " +
                         std::to_string(kMagicLen));
  }
  // index_pos == 0: the writer never closed the bag (crash or power loss).
  if (index_pos_ == 0 || index_pos_ > file_size_) truncated_ = true;
  status_ = Status::Ok();
  return Status::Ok();
}

bool BagReader::ReadRecord(Record* r, bool* at_end) {
  *at_end = false;
  r->offset = pos_;
  r->fields.clear();
  if (pos_ == file_size_) {
    *at_end = true;
    return false;
  }
  const uint64_t at = pos_;
  uint32_t header_len = 0;
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(pos_));
  if (file_size_ - pos_ < 4 || !file_.read(reinterpret_cast<char*>(&header_len), 4)) {
    return CutShort(at, "record header cut short");
  }
  if (header_len > kMaxHeader) {
    return Fail(at, "record header length " + std::to_string(header_len) + " out of range");
  }
  if (header_len > file_size_ - pos_ - 4) return CutShort(at, "record header cut short");
  std::vector<uint8_t> header(header_len);
  file_.read(reinterpret_cast<char*>(header.data()), header_len);
  uint32_t data_len = 0;
  if (file_size_ - pos_ - 4 - header_len < 4 ||
      !file_.read(reinterpret_cast<char*>(&data_len), 4)) {
    return CutShort(at, "record cut short");
  }
  if (!ParseFields(header.data(), header.size(), &r->fields)) {
    return Fail(at, "malformed record header");
  }
  auto op = r->fields.find("op");
  if (op == r->fields.end() || op->second.size() != 1) return Fail(at, "record without op");
  r->op = static_cast<uint8_t>(op->second[0]);
  const uint64_t data_at = pos_ + 8 + header_len;
  if (r->op == kOpChunk && data_len == 0 && data_at < file_size_) {
    // rosbag writes a chunk's sizes when the chunk closes: zero means the writer died here.
    return CutShort(at, "this chunk never completed");
  }
  if (data_len > kMaxChunk) return Fail(at, "record data length out of range");
  if (data_len > file_size_ - data_at) return CutShort(at, "record data cut short");
  r->data.resize(data_len);
  file_.read(reinterpret_cast<char*>(r->data.data()), data_len);
  if (!file_) return Fail(at, "read error");
  pos_ = data_at + data_len;
  return true;
}

bool BagReader::ParseChunk(const Record& chunk, const std::vector<uint8_t>& bytes) {
  const uint64_t at = chunk.offset;
  ChunkSummary summary;
  summary.offset = at;
  chunk_messages_.clear();
  size_t i = 0;
  while (i < bytes.size()) {
    const uint8_t* p = bytes.data() + i;
    const size_t left = bytes.size() - i;
    if (left < 4) return Fail(at, "record inside chunk cut short");
    const uint32_t header_len = LoadU32(p);
    if (header_len > left - 4 || left - 4 - header_len < 4) return Fail(at, "bad inner record");
    const uint32_t data_len = LoadU32(p + 4 + header_len);
    if (data_len > left - 8 - header_len) return Fail(at, "inner record data out of range");
    Fields fields;
    uint32_t conn = 0;
    if (!ParseFields(p + 4, header_len, &fields) || !FieldInt(fields, "conn", &conn)) {
      return Fail(at, "malformed inner record header");
    }
    uint8_t op = 0;
    if (!FieldInt(fields, "op", &op)) return Fail(at, "inner record without op");
    const uint8_t* data = p + 8 + header_len;
    if (op == kOpConnection) {
      BagConnection c;
      if (fields.size() != 3 || !FieldText(fields, "topic", &c.topic) ||
          !ParseConnectionHeader(data, data_len, &c)) {
        return Fail(at, "bad connection record");
      }
      auto [it, fresh] = connections_.emplace(conn, c);
      if (!fresh && !(it->second == c)) return Fail(at, "connection redefined");
    } else if (op == kOpMsgData) {
      uint64_t time = 0;
      if (fields.size() != 3 || !FieldInt(fields, "time", &time) || connections_.count(conn) == 0) {
        return Fail(at, "bad message record");
      }
      if ((time >> 32) >= 1'000'000'000ULL) return Fail(at, "message time out of range");
      const auto inner = static_cast<uint32_t>(i);
      chunk_messages_[inner] = {conn, time};
      const bool first = summary.counts.empty();
      ++summary.counts[conn];
      if (first || TimeNs(time) < TimeNs(summary.start_time)) summary.start_time = time;
      if (first || TimeNs(time) > TimeNs(summary.end_time)) summary.end_time = time;
      pending_.push_back({conn, time, inner, std::vector<uint8_t>(data, data + data_len)});
    } else {
      return Fail(at, "unexpected record op " + std::to_string(op) + " inside a chunk");
    }
    i += 8ULL + header_len + data_len;
  }
  chunks_.push_back(summary);
  return true;
}

bool BagReader::CheckIndexData(const Record& r, std::map<uint32_t, uint32_t>* indexed) {
  uint32_t ver = 0, conn = 0, count = 0;
  if (r.fields.size() != 4 || !FieldInt(r.fields, "ver", &ver) || ver != 1 ||
      !FieldInt(r.fields, "conn", &conn) || !FieldInt(r.fields, "count", &count) ||
      r.data.size() != static_cast<size_t>(count) * 12 || indexed->count(conn) != 0) {
    return Fail(r.offset, "bad index record");
  }
  for (uint32_t k = 0; k < count; ++k) {
    uint64_t time = 0;
    uint32_t offset = 0;
    std::memcpy(&time, r.data.data() + 12 * k, 8);
    std::memcpy(&offset, r.data.data() + 12 * k + 8, 4);
    auto it = chunk_messages_.find(offset);
    if (it == chunk_messages_.end() || it->second.first != conn || it->second.second != time) {
      return Fail(r.offset, "index entry matches no message of the chunk");
    }
  }
  (*indexed)[conn] = count;
  return true;
}

bool BagReader::LoadNextChunk() {
  Record r;
  bool at_end = false;
  if (index_pos_ != 0 && pos_ == index_pos_) return ReadIndexSection();
  if (!ReadRecord(&r, &at_end)) {
    if (at_end) CutShort(pos_, "the file ends before its index: the recording did not finish");
    return false;
  }
  if (r.op != kOpChunk) return Fail(r.offset, "expected a chunk, found op " + std::to_string(r.op));
  std::string compression;
  uint32_t size = 0;
  if (r.fields.size() != 3 || !FieldText(r.fields, "compression", &compression) ||
      !FieldInt(r.fields, "size", &size) || size > kMaxChunk) {
    return Fail(r.offset, "bad chunk header");
  }
  std::vector<uint8_t> bytes;
  if (compression == "none") {
    if (size != r.data.size()) return Fail(r.offset, "chunk size mismatch");
    bytes = std::move(r.data);
  } else if (compression == "bz2") {
    bytes.resize(size);
    unsigned int out_len = size;
    if (BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(bytes.data()), &out_len,
                                   reinterpret_cast<char*>(r.data.data()),
                                   static_cast<unsigned int>(r.data.size()), 0, 0) != BZ_OK ||
        out_len != size) {
      return Fail(r.offset, "bz2 chunk does not decompress");
    }
  } else if (compression == "lz4") {
    bytes.resize(size);
    unsigned int out_len = size;
    if (roslz4_buffToBuffDecompress(reinterpret_cast<char*>(r.data.data()),
                                    static_cast<unsigned int>(r.data.size()),
                                    reinterpret_cast<char*>(bytes.data()), &out_len) != 0 ||
        out_len != size) {
      return Fail(r.offset, "lz4 chunk does not decompress");
    }
  } else {
    return Fail(r.offset, "unknown chunk compression '" + compression + "'");
  }
  chunk_offset_ = r.offset;
  if (!ParseChunk(r, bytes)) return false;
  // The index records that follow the chunk must list exactly its messages.
  std::map<uint32_t, uint32_t> indexed;
  while (pos_ < file_size_ && !(index_pos_ != 0 && pos_ == index_pos_)) {
    const uint64_t before = pos_;
    Record idx;
    if (!ReadRecord(&idx, &at_end)) return !pending_.empty() || status_.ok();
    if (idx.op != kOpIndexData) {
      pos_ = before;  // the next chunk
      break;
    }
    if (!CheckIndexData(idx, &indexed)) return false;
  }
  if (indexed != chunks_.back().counts && status_.ok()) {
    if (pos_ == file_size_ && index_pos_ == 0) {
      CutShort(pos_, "the last chunk's index is missing");
      done_ = false;  // still deliver the complete chunk's messages
      return true;
    }
    return Fail(chunk_offset_, "chunk's index does not match its messages");
  }
  return true;
}

bool BagReader::ReadIndexSection() {
  std::map<uint32_t, BagConnection> listed;
  size_t infos = 0;
  while (pos_ < file_size_) {
    Record r;
    bool at_end = false;
    if (!ReadRecord(&r, &at_end)) return false;
    if (r.op == kOpConnection) {
      uint32_t conn = 0;
      BagConnection c;
      if (r.fields.size() != 3 || !FieldInt(r.fields, "conn", &conn) ||
          !FieldText(r.fields, "topic", &c.topic) ||
          !ParseConnectionHeader(r.data.data(), r.data.size(), &c)) {
        return Fail(r.offset, "bad connection record in the index");
      }
      auto it = connections_.find(conn);
      if (it == connections_.end() || !(it->second == c)) {
        return Fail(r.offset, "index connection differs from the chunks'");
      }
      listed[conn] = c;
    } else if (r.op == kOpChunkInfo) {
      uint32_t ver = 0, count = 0;
      uint64_t chunk_pos = 0, start = 0, end = 0;
      if (r.fields.size() != 6 || !FieldInt(r.fields, "ver", &ver) || ver != 1 ||
          !FieldInt(r.fields, "chunk_pos", &chunk_pos) ||
          !FieldInt(r.fields, "start_time", &start) || !FieldInt(r.fields, "end_time", &end) ||
          !FieldInt(r.fields, "count", &count) || r.data.size() != static_cast<size_t>(count) * 8 ||
          infos >= chunks_.size()) {
        return Fail(r.offset, "bad chunk info record");
      }
      const ChunkSummary& c = chunks_[infos];
      std::map<uint32_t, uint32_t> counts;
      for (uint32_t k = 0; k < count; ++k) {
        counts[LoadU32(r.data.data() + 8 * k)] = LoadU32(r.data.data() + 8 * k + 4);
      }
      if (chunk_pos != c.offset || start != c.start_time || end != c.end_time ||
          counts != c.counts) {
        return Fail(r.offset,
                    "chunk info does not match chunk at byte offset " + std::to_string(c.offset));
      }
      ++infos;
    } else {
      return Fail(r.offset, "unexpected record op " + std::to_string(r.op) + " in the index");
    }
  }
  if (infos != chunks_.size() || infos != chunk_count_ || listed.size() != connections_.size() ||
      listed.size() != conn_count_) {
    return Fail(index_pos_, "index lists " + std::to_string(infos) + " chunks and " +
                                std::to_string(listed.size()) + " connections; the file holds " +
                                std::to_string(chunks_.size()) + " and " +
                                std::to_string(connections_.size()));
  }
  done_ = true;
  return false;
}

bool BagReader::Next(BagMessage* out) {
  while (pending_.empty()) {
    if (done_) return false;
    if (!LoadNextChunk() && pending_.empty()) return false;
  }
  Pending& p = pending_.front();
  const BagConnection& c = connections_.at(p.conn);
  out->connection = &c;
  out->topic = c.topic;
  out->time_ns = TimeNs(p.time);
  out->data = std::move(p.data);
  out->offset = chunk_offset_;
  pending_.pop_front();
  return true;
}

}  // namespace toponav::exec::log
