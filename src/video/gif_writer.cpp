#include "video/gif_writer.h"

#include "video/encoded_file.h"
#include "video/palette.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace dimple::video {

namespace {

struct CloseFile {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

class GifWriter final : public ClipWriter {
public:
    GifWriter(const ClipSettings& settings, std::unique_ptr<EncodedFile> file)
        : settings_(settings), file_(std::move(file)), frameBytes_(std::size_t(settings.size.x) * settings.size.y * 4) {
    }

    Status add(std::span<const std::uint8_t> rgba, RowOrder rows, std::int64_t slot) override {
        // Spooled, not held: a long GIF would otherwise hold every frame in memory.
        if (!spool_) spool_.reset(std::tmpfile());
        if (!spool_) return spoolError();
        const std::size_t rowBytes = std::size_t(settings_.size.x) * 4;
        for (int y = 0; y < settings_.size.y; ++y) {
            const int from = rows == RowOrder::TopFirst ? y : settings_.size.y - 1 - y;
            if (std::fwrite(rgba.data() + rowBytes * std::size_t(from), 1, rowBytes, spool_.get()) != rowBytes)
                return spoolError();
        }
        histogram_.add(rgba);
        slots_.push_back(slot);
        return Ok{};
    }

    Status finish() override {
        if (slots_.empty()) return file_->finish();
        if (std::fflush(spool_.get()) != 0 || std::fseek(spool_.get(), 0, SEEK_SET) != 0) return spoolError();
        const Palette palette = histogram_.medianCut(256);
        PaletteMap map(palette);
        std::vector<std::uint8_t> rgba(frameBytes_);
        for (const std::int64_t slot : slots_) {
            if (std::fread(rgba.data(), 1, rgba.size(), spool_.get()) != rgba.size()) return spoolError();
            auto frame = file_->frame();
            if (!frame) return frame.error();
            indexed(**frame, rgba, palette, map);
            if (auto sent = file_->send(std::llround(double(slot) * 100.0 / settings_.fps)); !sent) return sent;
        }
        return file_->finish();
    }

    int framesAdded() const override { return int(slots_.size()); }

private:
    void indexed(AVFrame& frame, const std::vector<std::uint8_t>& rgba, const Palette& palette, PaletteMap& map) const {
        for (int y = 0; y < settings_.size.y; ++y) {
            std::uint8_t* row = frame.data[0] + std::ptrdiff_t(y) * frame.linesize[0];
            const std::uint8_t* from = rgba.data() + std::size_t(y) * std::size_t(settings_.size.x) * 4;
            for (int x = 0; x < settings_.size.x; ++x, from += 4) row[x] = map.index({from[0], from[1], from[2]});
        }
        // FFmpeg's PAL8: 256 native-endian 0xAARRGGBB words.
        auto* entries = reinterpret_cast<std::uint32_t*>(frame.data[1]);
        for (std::size_t i = 0; i < 256; ++i) {
            const glm::u8vec3 c = i < palette.size() ? palette[i] : glm::u8vec3(0);
            entries[i] = 0xFF000000u | std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b;
        }
    }

    Error spoolError() const {
        return Error{
            fmt::format("{}: cannot keep its frames in a temporary file: {}", settings_.path, std::strerror(errno))};
    }

    ClipSettings settings_;
    std::unique_ptr<EncodedFile> file_;
    std::size_t frameBytes_;
    std::unique_ptr<std::FILE, CloseFile> spool_;
    ColourHistogram histogram_;
    std::vector<std::int64_t> slots_;
};

} // namespace

Result<std::unique_ptr<ClipWriter>> prepareGif(const ClipSettings& settings) {
    if (settings.fps > kMaxGifFps)
        return Error{fmt::format("{}: a GIF plays at most {} fps (its delays are whole hundredths of a second, and "
                                 "browsers slow shorter ones); {} asked",
                                 settings.path, kMaxGifFps, settings.fps)};
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_GIF);
    if (!codec) return Error{fmt::format("{}: this FFmpeg has no GIF encoder", settings.path)};
    auto file = EncodedFile::prepare(
        {settings.path, "gif", codec, settings.size, {1, 100}, av_d2q(settings.fps, 100000), AV_PIX_FMT_PAL8, {}});
    if (!file) return file.error();
    return std::unique_ptr<ClipWriter>(std::make_unique<GifWriter>(settings, std::move(file).value()));
}

} // namespace dimple::video
