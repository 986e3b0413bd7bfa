#include "lvdot_ros/msg_layout.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace lvdot::ros1 {

namespace {

struct Builtin {
  const char* name;
  MsgKind kind;
};
// byte and char are ROS's deprecated aliases of int8 and uint8.
constexpr Builtin kBuiltins[] = {
    {"bool", MsgKind::kBool},        {"int8", MsgKind::kInt8},     {"byte", MsgKind::kInt8},
    {"uint8", MsgKind::kUint8},      {"char", MsgKind::kUint8},    {"int16", MsgKind::kInt16},
    {"uint16", MsgKind::kUint16},    {"int32", MsgKind::kInt32},   {"uint32", MsgKind::kUint32},
    {"int64", MsgKind::kInt64},      {"uint64", MsgKind::kUint64}, {"float32", MsgKind::kFloat32},
    {"float64", MsgKind::kFloat64},  {"string", MsgKind::kString}, {"time", MsgKind::kTime},
    {"duration", MsgKind::kDuration}};

// A fixed array this long is damage, not a message (and keeps sizes far from overflow).
constexpr std::uint32_t kMaxFixedLength = 1u << 24;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool isSeparator(const std::string& line) {
  return line.size() >= 3 && line.find_first_not_of('=') == std::string::npos;
}

bool validName(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/';
  });
}

std::string packageOf(const std::string& type) {
  const auto slash = type.find('/');
  return slash == std::string::npos ? "" : type.substr(0, slash);
}

std::string shortName(const std::string& type) {
  const auto slash = type.rfind('/');
  return slash == std::string::npos ? type : type.substr(slash + 1);
}

[[noreturn]] void fail(int line, const std::string& what) {
  throw MsgLayoutError("message definition line " + std::to_string(line) + ": " + what);
}

// "uint8[3]" → base "uint8", fixed array of 3.
void parseArray(std::string& type, MsgField& f, int line) {
  const auto open = type.find('[');
  if (open == std::string::npos) return;
  if (type.back() != ']') fail(line, "malformed array type '" + type + "'");
  const std::string n = type.substr(open + 1, type.size() - open - 2);
  type.resize(open);
  if (n.empty()) {
    f.array = MsgField::Array::kVariable;
    return;
  }
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  if (n.size() > 9 || !std::all_of(n.begin(), n.end(), digit))
    fail(line, "array length '" + n + "' is not a number");
  const unsigned long length = std::stoul(n);
  if (length > kMaxFixedLength) fail(line, "array length " + n + " is too large");
  f.array = MsgField::Array::kFixed;
  f.length = static_cast<std::uint32_t>(length);
}

// One field line ("float32[] data"), comment and constant already ruled out.
MsgField parseField(const std::string& text, int line) {
  std::istringstream in(text);
  std::string type, name, extra;
  in >> type >> name >> extra;
  if (name.empty() || !extra.empty()) fail(line, "expected 'TYPE NAME', got '" + text + "'");
  MsgField f;
  f.name = name;
  parseArray(type, f, line);
  if (!validName(type) || !validName(name) || name.find('/') != std::string::npos)
    fail(line, "invalid field '" + text + "'");
  const auto builtin = std::find_if(std::begin(kBuiltins), std::end(kBuiltins),
                                    [&](const Builtin& b) { return type == b.name; });
  if (builtin != std::end(kBuiltins)) {
    f.kind = builtin->kind;
  } else {
    f.kind = MsgKind::kMessage;
    f.type = type;  // resolved to a full name once every section is known
  }
  return f;
}

// Bytes of field `f` (its elements of `one` byte each) added to `total`; none when either
// is not fixed. Nested fixed arrays could overflow: no message is 2^40 bytes (such a type is
// walked instead).
std::optional<std::size_t> sum(std::optional<std::size_t> total, std::optional<std::size_t> one,
                               const MsgField& f) {
  constexpr std::size_t kHuge = std::size_t{1} << 40;
  if (!total || !one || f.array == MsgField::Array::kVariable) return std::nullopt;
  const std::size_t n = f.array == MsgField::Array::kFixed ? f.length : 1;
  if (n > 0 && *one > kHuge / n) return std::nullopt;
  if (*one * n > kHuge - *total) return std::nullopt;
  return *total + *one * n;
}

}  // namespace

std::size_t builtinSize(MsgKind kind) {
  switch (kind) {
    case MsgKind::kBool:
    case MsgKind::kInt8:
    case MsgKind::kUint8:
      return 1;
    case MsgKind::kInt16:
    case MsgKind::kUint16:
      return 2;
    case MsgKind::kInt32:
    case MsgKind::kUint32:
    case MsgKind::kFloat32:
      return 4;
    case MsgKind::kInt64:
    case MsgKind::kUint64:
    case MsgKind::kFloat64:
    case MsgKind::kTime:
    case MsgKind::kDuration:
      return 8;
    case MsgKind::kString:
    case MsgKind::kMessage:
      return 0;
  }
  return 0;
}

const char* toString(MsgKind kind) {
  for (const Builtin& b : kBuiltins)
    if (b.kind == kind) return b.name;
  return "message";
}

MsgSpec::MsgSpec(const std::string& text, const std::string& type) : main_(type) {
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  MsgType* current = &types_[main_];
  current->name = main_;
  bool expect_name = false;  // after a separator: the "MSG: pkg/Type" line
  while (std::getline(in, raw)) {
    ++line;
    const std::string trimmed = trim(raw);
    if (isSeparator(trimmed)) {
      expect_name = true;
      continue;
    }
    const std::string code = trim(trimmed.substr(0, trimmed.find('#')));
    if (code.empty()) continue;
    if (expect_name) {
      if (code.rfind("MSG:", 0) != 0) fail(line, "expected 'MSG: pkg/Type' after '===='");
      const std::string name = trim(code.substr(4));
      if (!validName(name) || types_.count(name)) fail(line, "bad or repeated type '" + name + "'");
      current = &types_[name];
      current->name = name;
      expect_name = false;
      continue;
    }
    const auto eq = code.find('=');
    if (eq != std::string::npos) continue;  // a constant: no bytes on the wire
    current->fields.push_back(parseField(code, line));
  }
  if (expect_name) fail(line, "the text ends after a '====' separator");
  resolve();
  for (const auto& [name, unused] : types_) sizeOf(name);
}

// Every message field's type to a full name with a section in the text.
void MsgSpec::resolve() {
  for (auto& [name, msg] : types_) {
    for (MsgField& f : msg.fields) {
      if (f.kind != MsgKind::kMessage) continue;
      std::string full = f.type;
      if (full == "Header") full = "std_msgs/Header";
      if (full.find('/') == std::string::npos && !packageOf(name).empty())
        full = packageOf(name) + "/" + full;
      if (!types_.count(full)) {  // a writer that named a type differently: one match only
        std::string match;
        int matches = 0;
        for (const auto& [other, unused] : types_)
          if (!other.empty() && shortName(other) == shortName(full)) match = other, ++matches;
        if (matches != 1)
          throw MsgLayoutError("message definition: no definition of type '" + f.type +
                               "' (field '" + f.name + "' of " +
                               (name.empty() ? "the message" : name) + ")");
        full = match;
      }
      f.type = full;
    }
  }
}

// The fixed size of type `name`, memoised (each type is visited once however often it is
// named); a type met again while its size is being found contains itself.
std::optional<std::size_t> MsgSpec::sizeOf(const std::string& name) {
  const auto known = sizes_.find(name);
  if (known != sizes_.end()) return known->second;
  if (std::find(visiting_.begin(), visiting_.end(), name) != visiting_.end())
    throw MsgLayoutError("message definition: type '" + name + "' contains itself");
  visiting_.push_back(name);
  std::optional<std::size_t> total = 0;
  for (const MsgField& f : types_.at(name).fields) {
    std::optional<std::size_t> one = builtinSize(f.kind);
    if (f.kind == MsgKind::kString) one.reset();
    if (f.kind == MsgKind::kMessage) one = sizeOf(f.type);
    total = sum(total, one, f);
  }
  visiting_.pop_back();
  sizes_[name] = total;
  return total;
}

const MsgType* MsgSpec::find(const std::string& name) const {
  const auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::optional<std::size_t> MsgSpec::elementSize(const MsgField& f) const {
  if (f.kind == MsgKind::kString) return std::nullopt;
  if (f.kind == MsgKind::kMessage) return sizes_.at(f.type);
  return builtinSize(f.kind);
}

std::optional<std::size_t> MsgSpec::fixedSize(const MsgField& f) const {
  return sum(0, elementSize(f), f);
}

std::optional<std::size_t> MsgSpec::fixedSize(const MsgType& type) const {
  return sizes_.at(type.name);
}

std::optional<MsgMember> MsgSpec::member(const MsgType& type, const std::string& path) const {
  const auto dot = path.find('.');
  const std::string head = path.substr(0, dot);
  std::size_t offset = 0;
  for (const MsgField& f : type.fields) {
    if (f.name == head) {
      if (dot == std::string::npos) return MsgMember{offset, &f};
      if (f.kind != MsgKind::kMessage || f.array != MsgField::Array::kNone) return std::nullopt;
      auto inner = member(types_.at(f.type), path.substr(dot + 1));
      if (inner) inner->offset += offset;
      return inner;
    }
    const auto size = fixedSize(f);
    if (!size) return std::nullopt;
    offset += *size;
  }
  return std::nullopt;
}

}  // namespace lvdot::ros1
