#include "lvdot/media/codecs.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "lvdot/core/executable.hpp"

// Null unless the program links lvdot_media_codecs: then its built-in codecs are used.
#pragma weak lvdot_media_codecs_v1

namespace lvdot::media {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginFile = "liblvdot_media.so";
constexpr const char* kEntryPoint = "lvdot_media_codecs_v1";

using EntryPoint = const Codecs* (*)();

// The shared object this code is linked into when it is not the executable (the Python
// module): "" otherwise.
std::string libraryPath() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&libraryPath), &info) == 0 || info.dli_fname == nullptr)
    return "";
  const fs::path object = info.dli_fname;
  std::error_code ec;
  if (!object.is_absolute() || fs::equivalent(object, executablePath(), ec)) return "";
  return object.string();
}

const Codecs* loadPlugin() {
  std::string tried;
  for (const std::string& path : pluginCandidates(executablePath(), libraryPath())) {
    // RTLD_LOCAL: the plugin's hundreds of libraries stay out of the program's symbol lookup.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      tried += "\n  " + (why != nullptr ? std::string(why) : path + ": cannot be loaded");
      continue;
    }
    const auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, kEntryPoint));
    if (entry == nullptr) {
      tried += "\n  " + path + ": no " + kEntryPoint + " (a plugin of another lvdot version?)";
      dlclose(handle);
      continue;
    }
    return entry();  // the handle stays open for the process's lifetime
  }
  throw PluginError(std::string("cannot load lvdot's image and video codecs (") + kPluginFile +
                    ", OpenCV's imgcodecs and videoio); looked at:" + tried +
                    "\n  (rebuild or reinstall lvdot, or set LVDOT_MEDIA_PLUGIN to the file)");
}

const Codecs* load() {
  if (lvdot_media_codecs_v1 != nullptr) return lvdot_media_codecs_v1();
  return loadPlugin();
}

}  // namespace

std::vector<std::string> pluginCandidates(const std::string& exe, const std::string& library) {
  const char* env = std::getenv("LVDOT_MEDIA_PLUGIN");
  if (env != nullptr && *env != '\0') return {env};
  std::vector<std::string> out;
  // Beside the module that holds this code (the Python package), in the build tree and
  // installed.
  if (!library.empty())
    out.push_back((fs::path(library).parent_path() / kPluginFile).lexically_normal().string());
  // Beside the executable in the build tree; <prefix>/lib/lvdot once installed.
  if (!exe.empty()) {
    const fs::path bin = fs::path(exe).parent_path();
    out.push_back((bin / kPluginFile).lexically_normal().string());
    out.push_back((bin / ".." / LVDOT_MEDIA_INSTALL_DIR / kPluginFile).lexically_normal().string());
  }
  if (out.empty()) out.push_back(kPluginFile);  // the dynamic loader's own search path
  return out;
}

const Codecs& codecs() {
  static const Codecs* const loaded = load();  // a throw leaves it to be tried again
  return *loaded;
}

}  // namespace lvdot::media
