#include <filesystem>

#include "bag_source.hpp"
#include "db3_source.hpp"
#include "folder_source.hpp"
#include "mcap_source.hpp"

namespace lvdot::ros1::detail {

std::unique_ptr<MessageSource> openMessageSource(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::make_unique<FolderSource>(path);
  // A rosbag2 folder named by its metadata.yaml, as `ros2 bag info` users may.
  if (std::filesystem::path(path).filename() == "metadata.yaml")
    return std::make_unique<FolderSource>(std::filesystem::path(path).parent_path().string());
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".mcap") return std::make_unique<McapSource>(path);
  if (ext == ".db3") return std::make_unique<Db3Source>(path);
  return std::make_unique<BagSource>(path);
}

}  // namespace lvdot::ros1::detail
