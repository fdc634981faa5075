#include "video/encoded_file.h"

extern "C" {
#include <libavutil/opt.h>
}

#include <fmt/format.h>

#include <cstdio>
#include <mutex>
#include <string_view>

namespace dimple::video {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

namespace {

// FFmpeg's encoders print their settings and statistics on stderr, where
// dimple promises one line per error; every failure comes back as a value.
void silenceLibraryLog() {
    static std::once_flag once;
    std::call_once(once, [] { av_log_set_level(AV_LOG_QUIET); });
}

} // namespace

Result<std::unique_ptr<EncodedFile>> EncodedFile::prepare(const EncoderSetup& setup) {
    silenceLibraryLog();
    std::unique_ptr<EncodedFile> file(new EncodedFile(setup));
    const AVOutputFormat* muxer = av_guess_format(setup.muxer, nullptr, nullptr);
    if (!muxer) return Error{fmt::format("{}: this FFmpeg has no {} muxer", setup.path, setup.muxer)};
    file->codec_.reset(avcodec_alloc_context3(setup.codec));
    AVCodecContext& c = *file->codec_;
    c.width = setup.size.x;
    c.height = setup.size.y;
    c.time_base = setup.timeBase;
    c.framerate = setup.frameRate;
    c.pix_fmt = setup.format;
    c.sample_aspect_ratio = {1, 1};
    if (setup.format != AV_PIX_FMT_PAL8) {
        // What the RGB -> YUV conversion uses (video_writer.cpp): tagged, so
        // that players convert back with the same matrix and range.
        c.colorspace = AVCOL_SPC_BT709;
        c.color_primaries = AVCOL_PRI_BT709;
        c.color_trc = AVCOL_TRC_IEC61966_2_1; // the frames are sRGB-encoded
        c.color_range = AVCOL_RANGE_MPEG;
    }
    if (muxer->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    // x264 and x265 refuse an odd size in 4:2:0 (VP9 and AV1 take it), and
    // leave what they had allocated behind when they do: asked here instead.
    const std::string_view name = setup.codec->name;
    const bool odd = setup.format == AV_PIX_FMT_YUV420P && (setup.size.x % 2 != 0 || setup.size.y % 2 != 0);
    const auto cannot = [&](const std::string& why) {
        return Error{fmt::format("{}: {} cannot encode {}x{} at {}/{} fps: {}", setup.path, setup.codec->name,
                                 setup.size.x, setup.size.y, setup.frameRate.num, setup.frameRate.den, why)};
    };
    constexpr const char* kEvenSizes = "its 4:2:0 colour needs an even width and height";
    if (odd && (name == "libx264" || name == "libx265")) return cannot(kEvenSizes);
    AVDictionary* options = nullptr;
    for (const auto& [key, value] : setup.options) av_dict_set(&options, key.c_str(), value.c_str(), 0);
    const int opened = avcodec_open2(&c, setup.codec, &options);
    const AVDictionaryEntry* unused = av_dict_get(options, "", nullptr, AV_DICT_IGNORE_SUFFIX);
    const std::string unusedKey = unused ? unused->key : "";
    av_dict_free(&options);
    // An odd size is the usual cause, which the library's own words do not name.
    if (opened < 0) return cannot(odd ? kEvenSizes : avError(opened));
    // An option the encoder ignored would be a setting silently not applied.
    if (!unusedKey.empty())
        return Error{fmt::format("{}: {} takes no option {}", setup.path, setup.codec->name, unusedKey)};
    file->frame_.reset(av_frame_alloc());
    file->frame_->format = setup.format;
    file->frame_->width = setup.size.x;
    file->frame_->height = setup.size.y;
    file->packet_.reset(av_packet_alloc());
    if (const int got = av_frame_get_buffer(file->frame_.get(), 0); got < 0)
        return Error{
            fmt::format("{}: no memory for a {}x{} frame: {}", setup.path, setup.size.x, setup.size.y, avError(got))};
    return file;
}

EncodedFile::~EncodedFile() {
    if (!finished_) closeAndRemove();
}

Result<AVFrame*> EncodedFile::frame() {
    // The encoder may still hold the last frame's buffers, looking ahead.
    if (const int writable = av_frame_make_writable(frame_.get()); writable < 0)
        return Error{fmt::format("{}: no memory for a frame: {}", setup_.path, avError(writable))};
    return frame_.get();
}

Status EncodedFile::openFile() {
    if (const int made = avformat_alloc_output_context2(&format_, nullptr, setup_.muxer, setup_.path.c_str()); made < 0)
        return Error{fmt::format("{}: cannot start a {} file: {}", setup_.path, setup_.muxer, avError(made))};
    stream_ = avformat_new_stream(format_, nullptr);
    if (!stream_) return failed("cannot add its video stream", AVERROR(ENOMEM));
    avcodec_parameters_from_context(stream_->codecpar, codec_.get());
    // Apple's players open H.265 in an MP4 only under this tag, the one the spec prefers.
    if (setup_.codec->id == AV_CODEC_ID_HEVC && std::string_view(setup_.muxer) == "mp4")
        stream_->codecpar->codec_tag = MKTAG('h', 'v', 'c', '1');
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = setup_.frameRate;
    opened_ = true;
    if (const int io = avio_open(&format_->pb, setup_.path.c_str(), AVIO_FLAG_WRITE); io < 0)
        return failed("cannot create it", io);
    if (const int header = avformat_write_header(format_, nullptr); header < 0)
        return failed("cannot write its header", header);
    return Ok{};
}

Status EncodedFile::send(std::int64_t pts) {
    if (!opened_)
        if (auto ok = openFile(); !ok) return ok;
    frame_->pts = pts;
    if (const int sent = avcodec_send_frame(codec_.get(), frame_.get()); sent < 0)
        return failed("cannot encode a frame", sent);
    return writePackets();
}

Status EncodedFile::writePackets() {
    for (;;) {
        const int got = avcodec_receive_packet(codec_.get(), packet_.get());
        if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return Ok{};
        if (got < 0) return failed("cannot encode a frame", got);
        av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
        packet_->stream_index = stream_->index;
        // A full disk shows here, once the muxer's buffer is flushed.
        if (const int written = av_interleaved_write_frame(format_, packet_.get()); written < 0)
            return failed("cannot write", written);
    }
}

Status EncodedFile::finish() {
    if (finished_) return Ok{};
    if (!opened_) {
        finished_ = true;
        return Ok{};
    }
    if (const int flushed = avcodec_send_frame(codec_.get(), nullptr); flushed < 0)
        return failed("cannot finish encoding", flushed);
    if (auto drained = writePackets(); !drained) return drained;
    if (const int trailer = av_write_trailer(format_); trailer < 0) return failed("cannot write its index", trailer);
    if (const int closed = avio_closep(&format_->pb); closed < 0) return failed("cannot write", closed);
    avformat_free_context(format_);
    format_ = nullptr;
    finished_ = true;
    return Ok{};
}

Error EncodedFile::failed(const std::string& what, int code) {
    closeAndRemove();
    finished_ = true;
    return Error{fmt::format("{}: {}: {}; the partial file was removed", setup_.path, what, avError(code))};
}

void EncodedFile::closeAndRemove() {
    if (!format_) return;
    if (format_->pb) avio_closep(&format_->pb);
    avformat_free_context(format_);
    format_ = nullptr;
    if (opened_) std::remove(setup_.path.c_str());
}

} // namespace dimple::video
