#include "cli/output_path.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <unistd.h>
#include <vector>

namespace dimple::cli {

namespace {

std::optional<app::PictureFormat> formatOf(const std::string& path) {
    const std::string extension = lowerExtension(path);
    if (extension == ".png") return app::PictureFormat::Png;
    if (extension == ".jpg" || extension == ".jpeg") return app::PictureFormat::Jpeg;
    return std::nullopt;
}

Status writeStandardOutput(std::span<const std::uint8_t> bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
        return Error{fmt::format("standard output: cannot write: {}", std::strerror(errno))};
    return Ok{};
}

} // namespace

std::string lowerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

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

Result<PictureOutput> checkPictureOutput(const std::string& path, const PictureOption& option) {
    PictureOutput out{path, {}};
    if (option.standardOutput && out.toStandardOutput()) {
        // PNG bytes on a terminal are noise, and can leave it in a strange state.
        if (::isatty(STDOUT_FILENO))
            return Error{fmt::format("{} -: standard output is a terminal; send it to a file or a pipe", option.name)};
    } else {
        if (auto writable = checkOutputPath(path); !writable) return writable.error();
        const auto format = formatOf(path);
        if (!format)
            return Error{fmt::format("{}: {} takes a .png, .jpg or .jpeg name{}", path, option.name,
                                     option.standardOutput ? ", or - for PNG on standard output" : "")};
        out.encoding.format = *format;
    }
    if (option.jpegQuality > 0) {
        if (out.encoding.format != app::PictureFormat::Jpeg)
            return Error{
                fmt::format("--quality is for JPEG (.jpg, .jpeg); {} is PNG, which it would not change", out.name())};
        out.encoding.jpegQuality = option.jpegQuality;
    }
    return out;
}

Status checkNormalMapOutput(const std::string& path) {
    if (auto writable = checkOutputPath(path); !writable) return writable;
    if (lowerExtension(path) != ".png")
        return Error{fmt::format("{}: --save-normal-map takes a .png name: a normal map is saved as 16-bit PNG only, "
                                 "since a lossy format would bend the dented normals",
                                 path)};
    return Ok{};
}

Status checkMirrorGltfOutput(const std::string& path) {
    if (auto writable = checkOutputPath(path); !writable) return writable;
    if (lowerExtension(path) != ".glb")
        return Error{fmt::format("{}: --save-gltf takes a .glb name: the mirror is written as one glTF binary", path)};
    return Ok{};
}

Status writeOutputs(const PictureOutput& picture, std::span<const std::uint8_t> pictureBytes,
                    const std::string& mapPath, std::span<const std::uint8_t> mapBytes) {
    std::vector<FileBytes> files;
    if (!picture.toStandardOutput()) files.push_back({picture.path, pictureBytes});
    if (!mapPath.empty()) files.push_back({mapPath, mapBytes});
    // Both or neither: a picture that cannot be written must not leave the
    // map it was rendered with saved over the one that was there.
    if (auto saved = writeFilesAtomic(files); !saved) return saved;
    // Last: whoever reads the pipe gets a picture only from a run that
    // wrote everything else it was asked to.
    if (picture.toStandardOutput()) return writeStandardOutput(pictureBytes);
    return Ok{};
}

} // namespace dimple::cli
