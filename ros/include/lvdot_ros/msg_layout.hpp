#pragma once
// ROS message definitions (the text a bag stores with each connection, gendeps --cat form)
// parsed into types and fields, and the fixed-size parts' offsets. Wire formats read
// through this (msg_wire.hpp for ROS1); nothing here depends on one.
//
// The text: the main type's fields, then for each dependency a line of '=' and a line
// "MSG: pkg/Type" followed by its fields. '#' starts a comment; "TYPE NAME=VALUE" is a
// constant, not a field. "Header" means std_msgs/Header; a type without a package is taken
// from the package of the message that names it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lvdot::ros1 {

// A definition that cannot be parsed, or a message that does not fit its definition.
class MsgLayoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MsgKind {
  kBool,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64,
  kString,
  kTime,
  kDuration,
  kMessage
};

// Bytes of a fixed-size builtin (time, duration: 8); 0 for string and message.
std::size_t builtinSize(MsgKind kind);
const char* toString(MsgKind kind);

struct MsgField {
  std::string name;
  MsgKind kind = MsgKind::kUint8;
  std::string type;  // the full type name of a kMessage field ("std_msgs/Header")
  enum class Array { kNone, kFixed, kVariable } array = Array::kNone;
  std::uint32_t length = 0;  // elements of a fixed array
};

struct MsgType {
  std::string name;  // "pkg/Type"
  std::vector<MsgField> fields;
};

// Where a member lies inside a value of a type whose members up to it have fixed sizes.
struct MsgMember {
  std::size_t offset = 0;
  const MsgField* field = nullptr;
};

class MsgSpec {
 public:
  // Parses `text`, the definition of `type` ("pkg/Type"; "" when unknown). Throws
  // MsgLayoutError naming the line for a malformed field, an unknown or recursive type.
  MsgSpec(const std::string& text, const std::string& type);

  const MsgType& main() const { return types_.at(main_); }
  // The type named `name` (full name), or nullptr.
  const MsgType* find(const std::string& name) const;
  // Bytes of every value of the type (fields of fixed size only), or none.
  std::optional<std::size_t> fixedSize(const MsgType& type) const;
  std::optional<std::size_t> fixedSize(const MsgField& field) const;    // all its elements
  std::optional<std::size_t> elementSize(const MsgField& field) const;  // one element
  // The member at `path` ("stamp", "header.stamp") inside `type`, when every field before
  // it, at each level, has a fixed size; none when the path names no member or a
  // variable-size field precedes it.
  std::optional<MsgMember> member(const MsgType& type, const std::string& path) const;

 private:
  void resolve();
  std::optional<std::size_t> sizeOf(const std::string& name);

  std::map<std::string, MsgType> types_;
  std::string main_;
  std::map<std::string, std::optional<std::size_t>> sizes_;  // by type name
  std::vector<std::string> visiting_;                        // while sizes_ is filled
};

}  // namespace lvdot::ros1
