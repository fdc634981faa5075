#include "support/decoded_video.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <limits>

namespace dimple::test {

namespace {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

struct Reader {
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVFrame* frame = av_frame_alloc();
    AVPacket* packet = av_packet_alloc();
    SwsContext* toRgb = nullptr;
    ~Reader() {
        sws_freeContext(toRgb);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        avformat_close_input(&format);
    }
};

RgbImage toRgb(Reader& r) {
    const AVFrame& f = *r.frame;
    if (!r.toRgb) {
        r.toRgb = sws_getContext(f.width, f.height, AVPixelFormat(f.format), f.width, f.height, AV_PIX_FMT_RGB24,
                                 SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
        const int matrix = f.colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
        const int* coefficients = sws_getCoefficients(matrix);
        sws_setColorspaceDetails(r.toRgb, coefficients, f.color_range == AVCOL_RANGE_JPEG, coefficients, 1, 0, 1 << 16,
                                 1 << 16);
    }
    RgbImage image{f.width, f.height, std::vector<std::uint8_t>(std::size_t(f.width) * f.height * 3)};
    std::uint8_t* out[] = {image.rgb.data()};
    const int stride[] = {f.width * 3};
    sws_scale(r.toRgb, f.data, f.linesize, 0, f.height, out, stride);
    return image;
}

Status receiveFrames(Reader& r, DecodedVideo& video) {
    for (;;) {
        const int got = avcodec_receive_frame(r.codec, r.frame);
        if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return Ok{};
        if (got < 0) return Error{"decoding: " + avError(got)};
        video.frames.push_back(toRgb(r));
    }
}

} // namespace

Result<DecodedVideo> decodeVideo(const std::string& path) {
    av_log_set_level(AV_LOG_ERROR);
    Reader r;
    if (const int opened = avformat_open_input(&r.format, path.c_str(), nullptr, nullptr); opened < 0)
        return Error{path + ": " + avError(opened)};
    if (const int found = avformat_find_stream_info(r.format, nullptr); found < 0)
        return Error{path + ": " + avError(found)};
    const int index = av_find_best_stream(r.format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) return Error{path + ": no video stream"};
    const AVStream& stream = *r.format->streams[index];
    const AVCodec* decoder = avcodec_find_decoder(stream.codecpar->codec_id);
    if (!decoder) return Error{path + ": no decoder"};
    r.codec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(r.codec, stream.codecpar);
    if (const int opened = avcodec_open2(r.codec, decoder, nullptr); opened < 0)
        return Error{path + ": " + avError(opened)};
    DecodedVideo video;
    video.codec = decoder->name;
    video.width = stream.codecpar->width;
    video.height = stream.codecpar->height;
    video.fps = av_q2d(stream.avg_frame_rate);
    if (r.format->duration != AV_NOPTS_VALUE) video.durationS = double(r.format->duration) / AV_TIME_BASE;
    while (av_read_frame(r.format, r.packet) >= 0) {
        const bool ours = r.packet->stream_index == index;
        const int sent = ours ? avcodec_send_packet(r.codec, r.packet) : 0;
        av_packet_unref(r.packet);
        if (sent < 0) return Error{path + ": " + avError(sent)};
        if (auto got = receiveFrames(r, video); !got) return Error{path + ": " + got.error().message};
    }
    avcodec_send_packet(r.codec, nullptr);
    if (auto got = receiveFrames(r, video); !got) return Error{path + ": " + got.error().message};
    return video;
}

double psnrDb(const RgbImage& a, const RgbImage& b) {
    if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 0.0;
    double squares = 0.0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = double(a.rgb[i]) - double(b.rgb[i]);
        squares += d * d;
    }
    if (squares == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (squares / double(a.rgb.size())));
}

} // namespace dimple::test
