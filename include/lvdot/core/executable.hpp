#pragma once
// Where the running program is: lvdot finds its model and plugin beside it, from any cwd.
#include <string>

namespace lvdot {

// The running program's path (/proc/self/exe, symlinks resolved); "" where unknown.
std::string executablePath();

}  // namespace lvdot
