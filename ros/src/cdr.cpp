#include "cdr.hpp"

namespace lvdot::ros1::cdr {

namespace {
constexpr std::size_t kHeader = 4;  // the encapsulation header

bool machineIsLittleEndian() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}
}  // namespace

Reader::Reader(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {
  if (size < kHeader)
    throw Truncated("CDR message of " + std::to_string(size) +
                    " bytes ends inside its encapsulation header");
  if (data[0] != 0 || data[1] > 1)
    throw ConversionError("CDR message with encapsulation 0x" + std::to_string(data[0]) + "/" +
                          std::to_string(data[1]) +
                          ", expected plain CDR (0/0 big endian, 0/1 little endian)");
  const bool little = data[1] == 1;
  swap_ = little != machineIsLittleEndian();
  p_ += kHeader;
  n_ -= kHeader;
}

void Reader::align(std::size_t n) {
  const std::size_t pad = (n - pos_ % n) % n;
  take(pad);
}

const std::uint8_t* Reader::take(std::size_t n) {
  if (n > n_ - pos_)
    throw Truncated("CDR message of " + std::to_string(n_ + kHeader) + " bytes ends at byte " +
                    std::to_string(n_ + kHeader) + ", inside a field of " + std::to_string(n) +
                    " bytes at byte " + std::to_string(pos_ + kHeader));
  const std::uint8_t* p = p_ + pos_;
  pos_ += n;
  return p;
}

std::uint32_t Reader::count(std::size_t min_bytes) {
  std::uint32_t n = 0;
  (*this)(n);
  if (std::uint64_t{n} * min_bytes > n_ - pos_)
    throw Truncated("CDR message of " + std::to_string(n_ + kHeader) + " bytes: a sequence of " +
                    std::to_string(n) + " elements at byte " + std::to_string(pos_ + kHeader) +
                    " runs past its end");
  return n;
}

void Reader::operator()(RosString& s) {
  const std::uint32_t n = count(1);
  const std::uint8_t* p = take(n);
  // The length counts the terminating NUL (a writer may omit the NUL of an empty string).
  const std::size_t chars = n > 0 && p[n - 1] == 0 ? n - 1 : n;
  s.assign(reinterpret_cast<const char*>(p), chars);
}

const std::uint8_t* Reader::bytes(std::size_t& n) {
  n = count(1);
  return take(n);
}

Writer::Writer(bool big_endian) : swap_(big_endian == machineIsLittleEndian()) {
  out_ = {0, static_cast<std::uint8_t>(big_endian ? 0 : 1), 0, 0};
}

void Writer::align(std::size_t n) {
  const std::size_t pos = out_.size() - kHeader;
  out_.resize(out_.size() + (n - pos % n) % n, 0);
}

void Writer::put(const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  out_.insert(out_.end(), b, b + n);
}

void Writer::operator()(const RosString& s) {
  (*this)(static_cast<std::uint32_t>(s.size() + 1));
  put(s.data(), s.size());
  out_.push_back(0);
}

}  // namespace lvdot::ros1::cdr
