#include "video/clip_writer.h"

#include "video/encoded_file.h"
#include "video/gif_writer.h"

extern "C" {
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string_view>

namespace dimple::video {

namespace {

struct ContainerInfo {
    Container container;
    const char* extension;
    const char* muxer;
    const char* defaultCodec;
    const char* takes; // what to suggest instead of a codec it cannot hold
};

constexpr ContainerInfo kContainers[] = {
    {Container::Mp4, ".mp4", "mp4", "libx264", "libx264, libx265 or libaom-av1"},
    {Container::WebM, ".webm", "webm", "libvpx-vp9", "libvpx-vp9, libvpx or libaom-av1"},
    {Container::Gif, ".gif", "gif", "gif", "gif"},
};

const ContainerInfo& infoOf(Container c) {
    return *std::find_if(std::begin(kContainers), std::end(kContainers),
                         [c](const ContainerInfo& i) { return i.container == c; });
}

// The encoders whose quality is a CRF, and its range in each.
struct CrfRange {
    std::string_view codec;
    int max;
    int defaultCrf;      // -1: the encoder's own default is a CRF already
    bool needsNoBitrate; // libvpx and libaom read a CRF as a cap unless the bitrate is 0
};
constexpr CrfRange kCrfCodecs[] = {
    {"libx264", 51, -1, false},
    {"libx264rgb", 51, -1, false},
    {"libx265", 51, -1, false},
    // Their own default is 256 kb/s, which smears a 1280x720 clip; these are
    // the constant qualities Google's and AOM's guides start from.
    {"libvpx-vp9", 63, 31, true},
    {"libaom-av1", 63, 30, true},
    {"libvpx", 63, 10, false},
};

const CrfRange* crfRangeOf(std::string_view codec) {
    const auto found = std::find_if(std::begin(kCrfCodecs), std::end(kCrfCodecs),
                                    [codec](const CrfRange& r) { return r.codec == codec; });
    return found == std::end(kCrfCodecs) ? nullptr : found;
}

// For a window recording: the fastest settings each encoder has, and no
// frames held back to look ahead (they would be memory the bound must count).
void addRealTimeOptions(std::string_view codec, EncoderSetup& setup) {
    if (codec == "libx264" || codec == "libx264rgb" || codec == "libx265") {
        setup.options.emplace_back("preset", "veryfast");
        setup.options.emplace_back("tune", "zerolatency");
    } else if (codec == "libvpx-vp9" || codec == "libvpx") {
        setup.options.emplace_back("deadline", "realtime");
        setup.options.emplace_back("cpu-used", "8");
    } else if (codec == "libaom-av1") {
        setup.options.emplace_back("usage", "realtime");
        setup.options.emplace_back("cpu-used", "10");
    }
}

Status addQuality(const ClipSettings& settings, const AVCodec& codec, EncoderSetup& setup) {
    const CrfRange* range = crfRangeOf(codec.name);
    if (!range) {
        if (settings.crf < 0) return Ok{};
        return Error{fmt::format("{}: --crf is for libx264, libx265, libvpx, libvpx-vp9 and libaom-av1, not {}",
                                 settings.path, codec.name)};
    }
    if (settings.crf > range->max)
        return Error{fmt::format("{}: --crf {} is out of range for {} [0..{}]", settings.path, settings.crf, codec.name,
                                 range->max)};
    const int crf = settings.crf >= 0 ? settings.crf : range->defaultCrf;
    if (crf >= 0) setup.options.emplace_back("crf", std::to_string(crf));
    if (range->needsNoBitrate) setup.options.emplace_back("b", "0");
    return Ok{};
}

Result<const AVCodec*> chooseCodec(const ClipSettings& settings, const ContainerInfo& info) {
    const std::string name = settings.codec.empty() ? info.defaultCodec : settings.codec;
    const AVCodec* codec = avcodec_find_encoder_by_name(name.c_str());
    if (!codec || codec->type != AVMEDIA_TYPE_VIDEO)
        return Error{fmt::format("{}: --video-codec {}: this FFmpeg has no such video encoder; a {} takes {}",
                                 settings.path, name, info.extension, info.takes)};
    // FFmpeg's own table of what each container can hold.
    if (avformat_query_codec(av_guess_format(info.muxer, nullptr, nullptr), codec->id, FF_COMPLIANCE_NORMAL) != 1)
        return Error{fmt::format("{}: a {} cannot hold {} ({}); it takes {}", settings.path, info.extension, name,
                                 avcodec_get_name(codec->id), info.takes)};
    return codec;
}

// 4:2:0 where the encoder takes it: what players expect of H.264 and VP9.
AVPixelFormat pixelFormatFor(const AVCodec& codec) {
    if (!codec.pix_fmts) return AV_PIX_FMT_YUV420P;
    for (const AVPixelFormat* f = codec.pix_fmts; *f != AV_PIX_FMT_NONE; ++f)
        if (*f == AV_PIX_FMT_YUV420P) return *f;
    return codec.pix_fmts[0];
}

struct SwsDelete {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};

class VideoWriter final : public ClipWriter {
public:
    VideoWriter(glm::ivec2 size, std::unique_ptr<EncodedFile> file, SwsContext* convert)
        : size_(size), file_(std::move(file)), convert_(convert) {}

    Status add(std::span<const std::uint8_t> rgba, RowOrder rows, std::int64_t slot) override {
        auto frame = file_->frame();
        if (!frame) return frame.error();
        const int rowBytes = size_.x * 4;
        // Bottom-first rows are read upwards, from the last row, by a negative stride.
        const std::uint8_t* source =
            rows == RowOrder::TopFirst ? rgba.data() : rgba.data() + std::ptrdiff_t(rowBytes) * (size_.y - 1);
        const int stride = rows == RowOrder::TopFirst ? rowBytes : -rowBytes;
        sws_scale(convert_.get(), &source, &stride, 0, size_.y, (*frame)->data, (*frame)->linesize);
        if (auto sent = file_->send(slot); !sent) return sent;
        ++frames_;
        return Ok{};
    }
    Status finish() override { return file_->finish(); }
    int framesAdded() const override { return frames_; }

private:
    glm::ivec2 size_;
    std::unique_ptr<EncodedFile> file_;
    std::unique_ptr<SwsContext, SwsDelete> convert_;
    int frames_ = 0;
};

Result<std::unique_ptr<ClipWriter>> prepareVideo(const ClipSettings& settings, const ContainerInfo& info) {
    auto codec = chooseCodec(settings, info);
    if (!codec) return codec.error();
    const AVRational rate = av_d2q(settings.fps, 100000);
    EncoderSetup setup{settings.path,           info.muxer, *codec, settings.size, av_inv_q(rate), rate,
                       pixelFormatFor(**codec), {}};
    if (auto quality = addQuality(settings, **codec, setup); !quality) return quality.error();
    if (settings.realTime) addRealTimeOptions((*codec)->name, setup);
    // x265 prints its settings and statistics itself, past FFmpeg's log level.
    if (std::string_view((*codec)->name) == "libx265") setup.options.emplace_back("x265-params", "log-level=none");
    auto file = EncodedFile::prepare(setup);
    if (!file) return file.error();
    SwsContext* convert =
        sws_getContext(settings.size.x, settings.size.y, AV_PIX_FMT_RGBA, settings.size.x, settings.size.y,
                       setup.format, SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
    if (!convert)
        return Error{fmt::format("{}: cannot convert RGBA to {}", settings.path, av_get_pix_fmt_name(setup.format))};
    // The matrix and range the stream is tagged with (encoded_file.cpp).
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(convert, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    return std::unique_ptr<ClipWriter>(std::make_unique<VideoWriter>(settings.size, std::move(file).value(), convert));
}

} // namespace

std::optional<Container> containerOf(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const ContainerInfo& info : kContainers)
        if (extension == info.extension) return info.container;
    return std::nullopt;
}

Result<std::unique_ptr<ClipWriter>> prepareClip(const ClipSettings& settings) {
    const auto container = containerOf(settings.path);
    if (!container) return Error{fmt::format("{}: a clip is a .mp4, .webm or .gif", settings.path)};
    if (*container != Container::Gif) return prepareVideo(settings, infoOf(*container));
    if (!settings.codec.empty() && settings.codec != "gif")
        return Error{fmt::format("{}: a .gif holds only GIF; --video-codec {} is for .mp4 or .webm", settings.path,
                                 settings.codec)};
    if (settings.crf >= 0)
        return Error{fmt::format("{}: --crf is for .mp4 and .webm: a GIF's quality is its 256 colours", settings.path)};
    return prepareGif(settings);
}

} // namespace dimple::video
