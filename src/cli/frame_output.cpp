#include "cli/frame_output.h"

#include "cli/frame_pattern.h"
#include "cli/output_path.h"
#include "core/atomic_file.h"
#include "video/clip_writer.h"

#include <fmt/format.h>

#include <vector>

namespace dimple::cli {

namespace {

Status writeMap(const std::string& mapPath, std::span<const std::uint8_t> mapBytes) {
    if (mapPath.empty()) return Ok{};
    return writeFileAtomic(mapPath, mapBytes);
}

// As render has always written one picture: the picture and the map
// together at the end, or neither.
class StillOutput final : public FrameOutput {
public:
    StillOutput(PictureOutput out, glm::ivec2 size) : out_(std::move(out)), size_(size) {}
    Status add(std::span<const std::uint8_t> rgba, int) override {
        auto encoded = app::encodePicture(out_.name(), rgba, size_.x, size_.y, out_.encoding);
        if (!encoded) return encoded.error();
        bytes_ = std::move(encoded).value();
        return Ok{};
    }
    Status finish(const std::string& mapPath, std::span<const std::uint8_t> mapBytes) override {
        return writeOutputs(out_, bytes_, mapPath, mapBytes);
    }
    std::string kept(int frames) const override { return frames > 0 ? out_.name() + " is written" : ""; }

private:
    PictureOutput out_;
    glm::ivec2 size_;
    std::vector<std::uint8_t> bytes_;
};

// Each frame written whole as it is done (atomically), so an interrupted
// or failed run leaves only complete frames.
class SequenceOutput final : public FrameOutput {
public:
    SequenceOutput(FramePattern pattern, app::PictureEncoding encoding, glm::ivec2 size)
        : pattern_(std::move(pattern)), encoding_(encoding), size_(size) {}
    Status add(std::span<const std::uint8_t> rgba, int index) override {
        const std::string name = pattern_.name(index);
        auto encoded = app::encodePicture(name, rgba, size_.x, size_.y, encoding_);
        if (!encoded) return encoded.error();
        return writeFileAtomic(name, *encoded);
    }
    Status finish(const std::string& mapPath, std::span<const std::uint8_t> mapBytes) override {
        return writeMap(mapPath, mapBytes);
    }
    std::string kept(int frames) const override {
        if (frames == 0) return "";
        if (frames == 1) return pattern_.name(0) + " is written";
        return fmt::format("{} to {} are written", pattern_.name(0), pattern_.name(frames - 1));
    }

private:
    FramePattern pattern_;
    app::PictureEncoding encoding_;
    glm::ivec2 size_;
};

class ClipOutput final : public FrameOutput {
public:
    ClipOutput(std::string path, std::unique_ptr<video::ClipWriter> writer)
        : path_(std::move(path)), writer_(std::move(writer)) {}
    Status add(std::span<const std::uint8_t> rgba, int index) override {
        return writer_->add(rgba, video::RowOrder::TopFirst, index);
    }
    Status finish(const std::string& mapPath, std::span<const std::uint8_t> mapBytes) override {
        if (auto finished = writer_->finish(); !finished) return finished;
        return writeMap(mapPath, mapBytes);
    }
    std::string kept(int frames) const override {
        if (frames == 0) return "";
        return fmt::format("{} holds {} frame{}, and plays", path_, frames, frames == 1 ? "" : "s");
    }

private:
    std::string path_;
    std::unique_ptr<video::ClipWriter> writer_;
};

Result<std::unique_ptr<FrameOutput>> clipOutput(const RenderCommand& command) {
    if (!command.framesGiven)
        return Error{fmt::format("{}: a clip needs --frames N (at --fps, default 30)", command.outPath)};
    if (command.jpegQualityGiven)
        return Error{
            fmt::format("--quality is for JPEG (.jpg, .jpeg); {} is a clip: its quality is --crf", command.outPath)};
    if (auto writable = checkOutputPath(command.outPath); !writable) return writable.error();
    auto writer =
        video::prepareClip({command.outPath, command.scene.size, command.fps, command.videoCodec, command.crf, false});
    if (!writer) return writer.error();
    return std::unique_ptr<FrameOutput>(std::make_unique<ClipOutput>(command.outPath, std::move(writer).value()));
}

Result<std::unique_ptr<FrameOutput>> sequenceOutput(const RenderCommand& command) {
    const std::string extension = lowerExtension(command.outPath);
    if (extension != ".png" && extension != ".jpg" && extension != ".jpeg" && command.outPath != "-")
        return Error{fmt::format("{}: --out with --frames takes a picture sequence (frame-%04d.png, .jpg) or a "
                                 "clip (.mp4, .webm, .gif)",
                                 command.outPath)};
    if (!command.videoCodec.empty() || command.crf >= 0)
        return Error{fmt::format("{}: --video-codec and --crf are for a clip (.mp4, .webm)", command.outPath)};
    auto pattern = parseFramePattern(command.outPath);
    if (!pattern) return pattern.error();
    const int quality = command.jpegQualityGiven ? command.jpegQuality : 0;
    if (!*pattern) {
        if (command.frames > 1)
            return Error{fmt::format("{}: {} frames need a %d in the name to number them, as frame-%04d.png",
                                     command.outPath, command.frames)};
        auto out = checkPictureOutput(command.outPath, {"--out", true, quality});
        if (!out) return out.error();
        return std::unique_ptr<FrameOutput>(std::make_unique<StillOutput>(std::move(out).value(), command.scene.size));
    }
    // The first frame's name stands for all: the same folder, the same extension.
    auto out = checkPictureOutput((*pattern)->name(0), {"--out", false, quality});
    if (!out) return out.error();
    return std::unique_ptr<FrameOutput>(std::make_unique<SequenceOutput>(**pattern, out->encoding, command.scene.size));
}

} // namespace

Result<std::unique_ptr<FrameOutput>> chooseFrameOutput(const RenderCommand& command) {
    if (video::containerOf(command.outPath)) return clipOutput(command);
    if (command.framesGiven) return sequenceOutput(command);
    // One still, exactly as render has always checked it.
    auto out = checkPictureOutput(command.outPath, {"--out", true, command.jpegQualityGiven ? command.jpegQuality : 0});
    if (!out) return out.error();
    return std::unique_ptr<FrameOutput>(std::make_unique<StillOutput>(std::move(out).value(), command.scene.size));
}

} // namespace dimple::cli
