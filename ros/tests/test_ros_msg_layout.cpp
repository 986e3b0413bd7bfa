// Message definitions → types, fixed offsets and ROS1 wire reading: hand-written
// definitions and byte buffers, and damaged ones (short data, corrupt lengths, bad text).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "lvdot_ros/msg_layout.hpp"
#include "lvdot_ros/msg_wire.hpp"

using namespace lvdot::ros1;

namespace {

// A definition in gendeps --cat form with comments, constants, arrays and a nested type
// named without its package.
const char* kDefinition =
    "# A test message.\n"
    "int32 MODE_A=1   # a constant: no bytes\n"
    "string LABEL=a # not a comment in a string constant\n"
    "Header header\n"
    "uint8[3] rsvd    # fixed array\n"
    "string name\n"
    "Sample[] samples # variable array of a fixed-size type\n"
    "float64 tail\n"
    "\n"
    "================================================================================\n"
    "MSG: std_msgs/Header\n"
    "uint32 seq\n"
    "time stamp\n"
    "string frame_id\n"
    "================================================================================\n"
    "MSG: test_pkg/Sample\n"
    "  uint32 t   # indented\n"
    "float32 v\n";

struct Bytes {
  std::vector<std::uint8_t> data;
  template <typename T>
  Bytes& put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    data.insert(data.end(), p, p + sizeof v);
    return *this;
  }
  Bytes& str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    data.insert(data.end(), s.begin(), s.end());
    return *this;
  }
};

// One message of kDefinition: two samples (t = 7, 9; v = 0.5, -1.5), tail 42.25.
Bytes message() {
  Bytes b;
  b.put<std::uint32_t>(3).put<std::uint32_t>(1700000000).put<std::uint32_t>(250000000);
  b.str("lidar_frame");
  b.put<std::uint8_t>(1).put<std::uint8_t>(2).put<std::uint8_t>(3);
  b.str("name!");
  b.put<std::uint32_t>(2);
  b.put<std::uint32_t>(7).put<float>(0.5f).put<std::uint32_t>(9).put<float>(-1.5f);
  b.put<double>(42.25);
  return b;
}

std::string parseError(const std::string& text) {
  try {
    MsgSpec spec(text, "test_pkg/Test");
  } catch (const MsgLayoutError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RosMsgLayout, ParsesFieldsAndSkipsCommentsAndConstants) {
  const MsgSpec spec(kDefinition, "test_pkg/Test");
  const MsgType& main = spec.main();
  ASSERT_EQ(main.fields.size(), 5u);
  EXPECT_EQ(main.fields[0].name, "header");
  EXPECT_EQ(main.fields[0].type, "std_msgs/Header");
  EXPECT_EQ(main.fields[1].array, MsgField::Array::kFixed);
  EXPECT_EQ(main.fields[1].length, 3u);
  EXPECT_EQ(main.fields[2].kind, MsgKind::kString);
  EXPECT_EQ(main.fields[3].type, "test_pkg/Sample");  // the package of the naming type
  EXPECT_EQ(main.fields[3].array, MsgField::Array::kVariable);
  EXPECT_EQ(main.fields[4].kind, MsgKind::kFloat64);
  const MsgType* sample = spec.find("test_pkg/Sample");
  ASSERT_NE(sample, nullptr);
  EXPECT_EQ(spec.fixedSize(*sample), std::optional<std::size_t>(8));
  EXPECT_EQ(spec.fixedSize(main), std::nullopt);  // strings and a variable array
  EXPECT_EQ(spec.fixedSize(main.fields[1]), std::optional<std::size_t>(3));
}

TEST(RosMsgLayout, MemberOffsetsOnlyThroughFixedSizeFields) {
  const MsgSpec spec(kDefinition, "test_pkg/Test");
  const auto stamp = spec.member(spec.main(), "header.stamp");
  ASSERT_TRUE(stamp);
  EXPECT_EQ(stamp->offset, 4u);
  EXPECT_EQ(stamp->field->kind, MsgKind::kTime);
  EXPECT_FALSE(spec.member(spec.main(), "rsvd"));  // after the header's string
  EXPECT_FALSE(spec.member(spec.main(), "header.nothing"));
  const auto v = spec.member(*spec.find("test_pkg/Sample"), "v");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->offset, 4u);
}

TEST(RosMsgLayout, WithoutTheMainTypeAUniqueShortNameResolves) {
  const MsgSpec spec(kDefinition, "");
  EXPECT_EQ(spec.main().fields[3].type, "test_pkg/Sample");
}

TEST(RosMsgLayout, BadDefinitionsAreRejectedByLine) {
  EXPECT_NE(parseError("uint32 a\nfloat32\n").find("line 2"), std::string::npos);
  EXPECT_NE(parseError("uint32 a b c\n").find("line 1"), std::string::npos);
  EXPECT_NE(parseError("uint8[x] a\n").find("not a number"), std::string::npos);
  EXPECT_NE(parseError("uint8[99999999999] a\n").find("line 1"), std::string::npos);
  EXPECT_NE(parseError("uint8[3 a\n").find("line 1"), std::string::npos);
  EXPECT_NE(parseError("Missing m\n").find("no definition of type 'Missing'"), std::string::npos);
  EXPECT_NE(parseError("uint8 a\n=====\nuint8 b\n").find("MSG:"), std::string::npos);
  EXPECT_NE(parseError("uint8 a\n=====\n").find("ends after"), std::string::npos);
  EXPECT_NE(parseError("Loop l\n===\nMSG: test_pkg/Loop\nLoop again\n").find("contains itself"),
            std::string::npos);
  EXPECT_NE(
      parseError("uint8 a\n===\nMSG: x/A\nuint8 a\n===\nMSG: x/A\nuint8 b\n").find("repeated"),
      std::string::npos);
  EXPECT_EQ(parseError(kDefinition), "");
}

TEST(RosMsgLayout, WireFieldsFoundByPath) {
  const MsgSpec spec(kDefinition, "test_pkg/Test");
  const Bytes b = message();
  const Ros1Message m(spec, b.data.data(), b.data.size());
  EXPECT_EQ(m.extent(), b.data.size());
  const auto stamp = m.find("header.stamp");
  ASSERT_TRUE(stamp);
  EXPECT_EQ(m.integer(stamp->offset, MsgKind::kTime), 1700000000250000000);
  const auto frame = m.find("header.frame_id");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->count, 11u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data.data() + frame->offset), frame->count),
            "lidar_frame");
  const auto rsvd = m.find("rsvd");
  ASSERT_TRUE(rsvd);
  EXPECT_EQ(rsvd->count, 3u);
  EXPECT_EQ(m.integer(rsvd->offset + 2, MsgKind::kUint8), 3);
  const auto samples = m.find("samples");
  ASSERT_TRUE(samples);
  EXPECT_EQ(samples->count, 2u);
  EXPECT_EQ(samples->bytes, 16u);
  EXPECT_EQ(m.integer(samples->offset + 8, MsgKind::kUint32), 9);
  EXPECT_EQ(m.number(samples->offset + 12, MsgKind::kFloat32), -1.5);
  const auto tail = m.find("tail");
  ASSERT_TRUE(tail);
  EXPECT_EQ(m.number(tail->offset, MsgKind::kFloat64), 42.25);
  EXPECT_FALSE(m.find("nothing"));
  EXPECT_FALSE(m.find("samples.v"));  // paths do not go into arrays
  EXPECT_THROW(m.integer(tail->offset, MsgKind::kFloat64), MsgLayoutError);
}

TEST(RosMsgLayout, EveryTruncationIsAnErrorNotACrash) {
  const MsgSpec spec(kDefinition, "test_pkg/Test");
  const Bytes b = message();
  for (std::size_t size = 0; size < b.data.size(); ++size) {
    const std::vector<std::uint8_t> cut(b.data.begin(), b.data.begin() + size);
    const Ros1Message m(spec, cut.data(), cut.size());
    EXPECT_THROW(m.find("tail"), MsgLayoutError) << size << " bytes";
    EXPECT_THROW(m.extent(), MsgLayoutError) << size << " bytes";
  }
}

TEST(RosMsgLayout, CorruptLengthsAreCheckedAgainstTheData) {
  const MsgSpec spec(kDefinition, "test_pkg/Test");
  Bytes b = message();
  const std::size_t count_at = 4 + 8 + 4 + 11 + 3 + 4 + 5;  // the samples' count
  std::uint32_t huge = 0x7fffffff;
  std::memcpy(b.data.data() + count_at, &huge, 4);
  const Ros1Message m(spec, b.data.data(), b.data.size());
  EXPECT_NO_THROW(m.find("rsvd"));  // fields before the damage still read
  try {
    m.find("samples");
    ADD_FAILURE() << "no error";
  } catch (const MsgLayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("'samples'"), std::string::npos) << e.what();
  }
  Bytes s = message();
  std::memcpy(s.data.data() + 12, &huge, 4);  // the frame_id's length
  EXPECT_THROW(Ros1Message(spec, s.data.data(), s.data.size()).find("rsvd"), MsgLayoutError);
}

TEST(RosMsgLayout, VariableArraysOfStringsAreWalked) {
  const MsgSpec spec("string[] names\nuint16 after\n", "p/T");
  Bytes b;
  b.put<std::uint32_t>(2).str("ab").str("");
  b.put<std::uint16_t>(513);
  const Ros1Message m(spec, b.data.data(), b.data.size());
  const auto after = m.find("after");
  ASSERT_TRUE(after);
  EXPECT_EQ(m.integer(after->offset, MsgKind::kUint16), 513);
  b.data[0] = 200;  // 200 strings claimed, 2 there
  EXPECT_THROW(Ros1Message(spec, b.data.data(), b.data.size()).find("after"), MsgLayoutError);
}

TEST(RosMsgLayout, SharedTypesAreSizedOnceAndEveryCycleIsFound) {
  // 30 levels of two fields of the next type: 2^30 paths, one size per type.
  std::string text = "p/L1 a\np/L1 b\n";
  for (int i = 1; i < 30; ++i)
    text += "===\nMSG: p/L" + std::to_string(i) + "\np/L" + std::to_string(i + 1) + " a\np/L" +
            std::to_string(i + 1) + " b\n";
  text += "===\nMSG: p/L30\nuint8 v\n";
  const MsgSpec spec(text, "p/Top");
  EXPECT_EQ(spec.fixedSize(spec.main()), std::optional<std::size_t>(std::size_t{1} << 30));
  // A cycle no field of the main type reaches is still damage.
  EXPECT_NE(
      parseError("uint8 a\n===\nMSG: p/X\np/Y y\n===\nMSG: p/Y\np/X x\n").find("contains itself"),
      std::string::npos);
}
