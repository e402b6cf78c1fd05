#include "rrt_replanner/world/package_share.h"

#include <dlfcn.h>

#include <filesystem>

namespace rrt_replanner {
namespace {

// An object of this library: dladdr names the file it was loaded from.
const int kLibraryAnchor = 0;

}  // namespace

std::string packageShareDirectory() {
  Dl_info library{};
  if (dladdr(&kLibraryAnchor, &library) == 0 || library.dli_fname == nullptr) {
    // dladdr fails only for an address in no loaded object; the loaders' errors name this path.
    return RRT_REPLANNER_LIB_TO_SHARE;
  }
  const std::filesystem::path lib_dir = std::filesystem::absolute(library.dli_fname).parent_path();
  return (lib_dir / RRT_REPLANNER_LIB_TO_SHARE).lexically_normal().string();
}

}  // namespace rrt_replanner
