#include "lvdot_ros/msg_wire.hpp"

#include <limits>

namespace lvdot::ros1 {

void Ros1Message::need(std::size_t offset, std::size_t bytes) const {
  if (offset > size_ || bytes > size_ - offset)
    throw MsgLayoutError("message of " + std::to_string(size_) + " bytes ends before " +
                         std::to_string(bytes) + " bytes at offset " + std::to_string(offset));
}

// One element of `f` (a string, a builtin or a nested message) starting at `pos`.
std::size_t Ros1Message::skipValue(const MsgField& f, std::size_t pos) const {
  if (f.kind == MsgKind::kString) {
    const auto length = load<std::uint32_t>(pos);
    need(pos + 4, length);
    return pos + 4 + length;
  }
  if (f.kind == MsgKind::kMessage) return skipType(*spec_.find(f.type), pos);
  need(pos, builtinSize(f.kind));
  return pos + builtinSize(f.kind);
}

std::size_t Ros1Message::skipType(const MsgType& type, std::size_t pos) const {
  for (const MsgField& f : type.fields) pos = skipField(f, pos, nullptr);
  return pos;
}

// Past field `f` at `pos`, checking that its bytes are there; `span` gets where it lies.
std::size_t Ros1Message::skipField(const MsgField& f, std::size_t pos, MsgSpan* span) const {
  std::uint32_t count = 1;
  if (f.array == MsgField::Array::kVariable) {
    count = load<std::uint32_t>(pos);
    pos += 4;
  } else if (f.array == MsgField::Array::kFixed) {
    count = f.length;
  }
  const std::size_t start = pos;
  // Fixed-size elements in one step: a corrupt count cannot make this loop for long.
  if (const auto size = spec_.elementSize(f)) {
    if (*size > 0 && count > (size_ - std::min(pos, size_)) / *size)
      throw MsgLayoutError("field '" + f.name + "': " + std::to_string(count) + " elements of " +
                           std::to_string(*size) + " bytes do not fit in the " +
                           std::to_string(size_) + "-byte message");
    pos += std::size_t{count} * *size;
  } else {
    // Variable-size elements take at least 4 bytes each, so the loop ends by the data's end.
    for (std::uint32_t i = 0; i < count; ++i) pos = skipValue(f, pos);
  }
  if (span) {
    *span = MsgSpan{&f, start, pos - start, count};
    if (f.kind == MsgKind::kString && f.array == MsgField::Array::kNone)
      *span = MsgSpan{&f, start + 4, pos - start - 4, load<std::uint32_t>(start)};
  }
  return pos;
}

std::optional<MsgSpan> Ros1Message::findIn(const MsgType& type, const std::string& path,
                                           std::size_t pos) const {
  const auto dot = path.find('.');
  const std::string head = path.substr(0, dot);
  for (const MsgField& f : type.fields) {
    if (f.name != head) {
      pos = skipField(f, pos, nullptr);
      continue;
    }
    if (dot != std::string::npos) {
      if (f.kind != MsgKind::kMessage || f.array != MsgField::Array::kNone) return std::nullopt;
      return findIn(*spec_.find(f.type), path.substr(dot + 1), pos);
    }
    MsgSpan span;
    skipField(f, pos, &span);
    return span;
  }
  return std::nullopt;
}

std::optional<MsgSpan> Ros1Message::find(const std::string& path) const {
  return findIn(spec_.main(), path, 0);
}

std::size_t Ros1Message::extent() const {
  return skipType(spec_.main(), 0);
}

std::int64_t Ros1Message::integer(std::size_t offset, MsgKind kind) const {
  switch (kind) {
    case MsgKind::kBool:
    case MsgKind::kUint8:
      return load<std::uint8_t>(offset);
    case MsgKind::kInt8:
      return load<std::int8_t>(offset);
    case MsgKind::kInt16:
      return load<std::int16_t>(offset);
    case MsgKind::kUint16:
      return load<std::uint16_t>(offset);
    case MsgKind::kInt32:
      return load<std::int32_t>(offset);
    case MsgKind::kUint32:
      return load<std::uint32_t>(offset);
    case MsgKind::kInt64:
      return load<std::int64_t>(offset);
    case MsgKind::kUint64: {
      const auto v = load<std::uint64_t>(offset);
      if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        throw MsgLayoutError("uint64 value " + std::to_string(v) + " is out of range");
      return static_cast<std::int64_t>(v);
    }
    case MsgKind::kTime:  // uint32 sec, uint32 nsec
      return std::int64_t{load<std::uint32_t>(offset)} * 1000000000 +
             load<std::uint32_t>(offset + 4);
    case MsgKind::kDuration:  // int32 sec, int32 nsec
      return std::int64_t{load<std::int32_t>(offset)} * 1000000000 + load<std::int32_t>(offset + 4);
    default:
      throw MsgLayoutError(std::string("a ") + toString(kind) + " field is not an integer");
  }
}

double Ros1Message::number(std::size_t offset, MsgKind kind) const {
  if (kind == MsgKind::kFloat32) return load<float>(offset);
  if (kind == MsgKind::kFloat64) return load<double>(offset);
  if (kind == MsgKind::kTime)
    return load<std::uint32_t>(offset) + 1e-9 * load<std::uint32_t>(offset + 4);
  if (kind == MsgKind::kDuration)
    return load<std::int32_t>(offset) + 1e-9 * load<std::int32_t>(offset + 4);
  return static_cast<double>(integer(offset, kind));
}

}  // namespace lvdot::ros1
