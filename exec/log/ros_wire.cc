#include "exec/log/ros_wire.h"

namespace toponav::exec::log {

bool RosCursor::Bytes(void* out, size_t n) {
  if (n > remaining()) return false;
  if (n > 0) std::memcpy(out, data_ + pos_, n);
  pos_ += n;
  return true;
}
bool RosCursor::U32(uint32_t* v) { return Bytes(v, 4); }
bool RosCursor::U64(uint64_t* v) { return Bytes(v, 8); }
bool RosCursor::I64(int64_t* v) { return Bytes(v, 8); }
bool RosCursor::F64(double* v) { return Bytes(v, 8); }
bool RosCursor::Skip(size_t n) {
  if (n > remaining()) return false;
  pos_ += n;
  return true;
}
bool RosCursor::String(std::string* s) {
  uint32_t n = 0;
  if (!U32(&n) || n > remaining()) return false;
  s->assign(reinterpret_cast<const char*>(data_ + pos_), n);
  pos_ += n;
  return true;
}

}  // namespace toponav::exec::log
