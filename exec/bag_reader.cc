#include "exec/bag_reader.h"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cstring>

namespace toponav::exec {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr size_t kMagicLen = sizeof(kMagic) - 1;
constexpr uint32_t kMaxHeader = 1 << 20;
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
    (*fields)[std::string(begin, eq)] = std::string(eq + 1, begin + len);
    i += len;
  }
  return true;
}

bool FieldU8(const Fields& f, const char* name, uint8_t* v) {
  auto it = f.find(name);
  if (it == f.end() || it->second.size() != 1) return false;
  *v = static_cast<uint8_t>(it->second[0]);
  return true;
}

template <typename T>
bool FieldInt(const Fields& f, const char* name, T* v) {
  auto it = f.find(name);
  if (it == f.end() || it->second.size() != sizeof(T)) return false;
  std::memcpy(v, it->second.data(), sizeof(T));
  return true;
}

}  // namespace

bool BagReader::Fail(uint64_t offset, const std::string& what) {
  status_ = Status::Error(path_ + ": corrupt log at byte offset " + std::to_string(offset) + ": " +
                          what);
  done_ = true;
  return false;
}

Status BagReader::Open(const std::string& path) {
  path_ = path;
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
  // The file header record, padded to 4096 bytes by rosbag.
  uint32_t header_len = 0;
  if (!file_.read(reinterpret_cast<char*>(&header_len), 4) || header_len > kMaxHeader) {
    return Status::Error(path + ": bad file header at byte offset " + std::to_string(pos_));
  }
  std::vector<uint8_t> header(header_len);
  uint32_t data_len = 0;
  Fields fields;
  uint8_t op = 0;
  if (!file_.read(reinterpret_cast<char*>(header.data()), header_len) ||
      !file_.read(reinterpret_cast<char*>(&data_len), 4) ||
      !ParseFields(header.data(), header.size(), &fields) || !FieldU8(fields, "op", &op) ||
      op != kOpFileHeader || !FieldInt(fields, "index_pos", &index_pos_) ||
      !FieldInt(fields, "chunk_count", &chunk_count_)) {
    return Status::Error(path + ": bad file header at byte offset " + std::to_string(pos_));
  }
  pos_ += 8ULL + header_len + data_len;
  if (pos_ > file_size_) {
    truncated_ = true;
    return Status::Error(path + ": log cut short inside its file header (byte offset " +
                         std::to_string(file_size_) + ")");
  }
  if (index_pos_ == 0 || index_pos_ > file_size_) truncated_ = true;  // never closed
  return Status::Ok();
}

// Reads the record at pos_ into chunk_ when it is a chunk; skips index records.
bool BagReader::LoadNextChunk() {
  while (true) {
    if (index_pos_ != 0 && pos_ == index_pos_) return ReadIndexSection();
    if (pos_ == file_size_) {
      if (truncated_) {
        status_ = Status::Error(path_ + ": log cut short at byte offset " +
                                std::to_string(file_size_) +
                                " (no index: the recording did not finish); read every complete "
                                "chunk");
      }
      done_ = true;
      return false;
    }
    const uint64_t at = pos_;
    uint32_t header_len = 0;
    file_.seekg(static_cast<std::streamoff>(pos_));
    if (file_size_ - pos_ < 4 || !file_.read(reinterpret_cast<char*>(&header_len), 4)) {
      truncated_ = true;
      return Fail(at, "record cut short");
    }
    if (header_len > kMaxHeader || header_len > file_size_ - pos_ - 4) {
      return Fail(at, "record header length " + std::to_string(header_len) + " out of range");
    }
    std::vector<uint8_t> header(header_len);
    uint32_t data_len = 0;
    file_.read(reinterpret_cast<char*>(header.data()), header_len);
    if (file_size_ - pos_ - 4 - header_len < 4 ||
        !file_.read(reinterpret_cast<char*>(&data_len), 4)) {
      truncated_ = true;
      return Fail(at, "record cut short");
    }
    Fields fields;
    uint8_t op = 0;
    if (!ParseFields(header.data(), header.size(), &fields) || !FieldU8(fields, "op", &op)) {
      return Fail(at, "malformed record header");
    }
    const uint64_t data_at = pos_ + 8 + header_len;
    if (op == kOpChunk && data_len == 0 && data_at < file_size_) {
      // rosbag writes a chunk's sizes when the chunk closes: zero means the writer died here.
      truncated_ = true;
      status_ = Status::Error(path_ + ": log cut short: chunk at byte offset " +
                              std::to_string(at) + " never completed; read every complete chunk");
      done_ = true;
      return false;
    }
    if (data_len > file_size_ - data_at) {
      truncated_ = true;
      status_ = Status::Error(path_ + ": log cut short: record at byte offset " +
                              std::to_string(at) + " needs " + std::to_string(data_len) +
                              " bytes, the file has " + std::to_string(file_size_ - data_at));
      done_ = true;
      return false;
    }
    pos_ = data_at + data_len;
    if (op == kOpIndexData) continue;
    if (op != kOpChunk) return Fail(at, "unexpected record op " + std::to_string(op));
    std::string compression;
    uint32_t size = 0;
    if (auto it = fields.find("compression"); it != fields.end()) compression = it->second;
    if (!FieldInt(fields, "size", &size)) return Fail(at, "chunk without size");
    std::vector<uint8_t> raw(data_len);
    file_.read(reinterpret_cast<char*>(raw.data()), data_len);
    if (!file_) return Fail(at, "read error");
    if (compression == "none") {
      if (size != data_len) return Fail(at, "chunk size mismatch");
      chunk_ = std::move(raw);
    } else if (compression == "bz2") {
      chunk_.resize(size);
      unsigned int out_len = size;
      if (BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(chunk_.data()), &out_len,
                                     reinterpret_cast<char*>(raw.data()), data_len, 0, 0) !=
              BZ_OK ||
          out_len != size) {
        return Fail(at, "bz2 chunk does not decompress");
      }
    } else if (compression == "lz4") {
      chunk_.resize(size);
      unsigned int out_len = size;
      if (roslz4_buffToBuffDecompress(reinterpret_cast<char*>(raw.data()), data_len,
                                      reinterpret_cast<char*>(chunk_.data()), &out_len) != 0 ||
          out_len != size) {
        return Fail(at, "lz4 chunk does not decompress");
      }
    } else {
      return Fail(at, "unknown chunk compression '" + compression + "'");
    }
    chunk_offsets_.insert(at);
    chunk_offset_ = at;
    chunk_cursor_ = 0;
    return true;
  }
}

// The index after the last chunk: connection and chunk-info records. Checked for consistency
// with the chunks actually read, so a flipped byte there is reported too.
bool BagReader::ReadIndexSection() {
  uint32_t infos = 0;
  while (pos_ < file_size_) {
    const uint64_t at = pos_;
    uint32_t header_len = 0;
    uint32_t data_len = 0;
    file_.seekg(static_cast<std::streamoff>(pos_));
    if (file_size_ - pos_ < 8 || !file_.read(reinterpret_cast<char*>(&header_len), 4) ||
        header_len > kMaxHeader || header_len > file_size_ - pos_ - 8) {
      return Fail(at, "bad index record");
    }
    std::vector<uint8_t> header(header_len);
    file_.read(reinterpret_cast<char*>(header.data()), header_len);
    file_.read(reinterpret_cast<char*>(&data_len), 4);
    Fields fields;
    uint8_t op = 0;
    if (!file_ || !ParseFields(header.data(), header.size(), &fields) ||
        !FieldU8(fields, "op", &op) || data_len > file_size_ - pos_ - 8 - header_len) {
      return Fail(at, "bad index record");
    }
    if (op == kOpChunkInfo) {
      uint64_t chunk_pos = 0;
      if (!FieldInt(fields, "chunk_pos", &chunk_pos) || chunk_offsets_.count(chunk_pos) == 0) {
        return Fail(at, "chunk info points at no chunk");
      }
      ++infos;
    } else if (op != kOpConnection) {
      return Fail(at, "unexpected record op " + std::to_string(op) + " in the index");
    }
    pos_ += 8ULL + header_len + data_len;
  }
  if (infos != chunk_count_ || infos != chunk_offsets_.size()) {
    return Fail(index_pos_, "index lists " + std::to_string(infos) + " chunks, header says " +
                                std::to_string(chunk_count_) + ", file holds " +
                                std::to_string(chunk_offsets_.size()));
  }
  done_ = true;
  return false;
}

bool BagReader::ParseInnerRecord(BagMessage* out) {
  const size_t n = chunk_.size();
  while (chunk_cursor_ < n) {
    const uint64_t at = chunk_offset_;
    const uint8_t* p = chunk_.data() + chunk_cursor_;
    const size_t left = n - chunk_cursor_;
    if (left < 4) return Fail(at, "record inside chunk cut short");
    const uint32_t header_len = LoadU32(p);
    if (header_len > left - 4 || left - 4 - header_len < 4) return Fail(at, "bad inner record");
    const uint32_t data_len = LoadU32(p + 4 + header_len);
    if (data_len > left - 8 - header_len) return Fail(at, "inner record data out of range");
    Fields fields;
    uint8_t op = 0;
    if (!ParseFields(p + 4, header_len, &fields) || !FieldU8(fields, "op", &op)) {
      return Fail(at, "malformed inner record header");
    }
    const uint8_t* data = p + 8 + header_len;
    chunk_cursor_ += 8ULL + header_len + data_len;
    uint32_t conn = 0;
    if (!FieldInt(fields, "conn", &conn)) return Fail(at, "record without connection id");
    if (op == kOpConnection) {
      Fields conn_fields;
      if (!ParseFields(data, data_len, &conn_fields)) return Fail(at, "bad connection header");
      connections_[conn] = {fields["topic"], conn_fields["type"]};
      continue;
    }
    if (op != kOpMsgData) return Fail(at, "unexpected record op " + std::to_string(op));
    auto it = connections_.find(conn);
    uint64_t stamp = 0;
    if (it == connections_.end()) return Fail(at, "message on unknown connection");
    if (!FieldInt(fields, "time", &stamp)) return Fail(at, "message without time");
    out->topic = it->second.topic;
    out->datatype = it->second.datatype;
    out->time_ns = static_cast<int64_t>(stamp & 0xffffffffULL) * 1'000'000'000 +
                   static_cast<int64_t>(stamp >> 32);
    out->data.assign(data, data + data_len);
    out->offset = at;
    return true;
  }
  return false;
}

bool BagReader::Next(BagMessage* out) {
  while (!done_) {
    if (ParseInnerRecord(out)) return true;
    if (done_) return false;
    if (!LoadNextChunk()) return false;
  }
  return false;
}

}  // namespace toponav::exec
