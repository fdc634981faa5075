#include "cli/output_path.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace dimple::cli {

Status checkOutputPath(const std::string& path) {
    namespace fs = std::filesystem;
    if (path.empty()) return Error{"output path is empty"};
    const fs::path p(path);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return Error{fmt::format("{}: directory {} does not exist", path, dir.string())};
    if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
        return Error{fmt::format("{}: exists and is not a file", path)};
    if (::access(dir.c_str(), W_OK) != 0)
        return Error{fmt::format("{}: cannot write into {}: {}", path, dir.string(), std::strerror(errno))};
    return Ok{};
}

} // namespace dimple::cli
