#pragma once
// A rosbag2 folder: metadata.yaml (rosbag2_bagfile_information) listing its files
// (relative_file_paths, .db3 or .mcap) in order, read as one source, the files' streams
// merged in StreamOrder (ties between files go to the earlier file).
#include "message_source.hpp"

namespace lvdot::ros1::detail {

class FolderSource : public MessageSource {
 public:
  // Throws BagError naming the folder (or the file) when metadata.yaml is missing or
  // malformed, lists no file, or a file cannot be opened.
  explicit FolderSource(const std::string& path);
  ~FolderSource() override;

  std::vector<RawMessage> first(const std::string& topic, std::size_t max) override;
  void stream(const std::vector<std::string>& topics) override;
  std::optional<RawMessage> next() override;
  std::string where(const RawMessage& raw) const override;

 private:
  std::vector<std::unique_ptr<MessageSource>> files_;
  std::vector<std::optional<RawMessage>> heads_;  // per file, the next message
  std::map<const Connection*, std::size_t> file_of_;
  std::uint64_t taken_ = 0;
  bool streaming_ = false;
};

}  // namespace lvdot::ros1::detail
