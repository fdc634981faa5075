#pragma once
// One encoder feeding one muxer, and the file they write: what the video and
// GIF writers share. Only src/video/ includes this, and FFmpeg with it.

#include "core/result.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dimple::video {

// FFmpeg's error code in words.
std::string avError(int code);

struct AvDelete {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
    void operator()(AVFrame* f) const { av_frame_free(&f); }
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
template <typename T> using AvPtr = std::unique_ptr<T, AvDelete>;

struct EncoderSetup {
    std::string path;
    const char* muxer; // FFmpeg's name for the container: "mp4", "webm", "gif"
    const AVCodec* codec;
    glm::ivec2 size;
    AVRational timeBase; // of a frame's pts
    AVRational frameRate;
    AVPixelFormat format;
    std::vector<std::pair<std::string, std::string>> options; // the codec's private options
};

class EncodedFile {
public:
    // Opens the encoder; the file is created by the first send.
    static Result<std::unique_ptr<EncodedFile>> prepare(const EncoderSetup& setup);
    ~EncodedFile();
    EncodedFile(const EncodedFile&) = delete;
    EncodedFile& operator=(const EncodedFile&) = delete;

    // The picture to fill before each send, in the setup's format and size.
    Result<AVFrame*> frame();
    Status send(std::int64_t pts);
    // Drains the encoder and writes the container's index: the file plays.
    Status finish();

private:
    explicit EncodedFile(const EncoderSetup& setup) : setup_(setup) {}
    Status openFile();
    Status writePackets();
    // Closes and removes the partial file; the error names it and says so.
    Error failed(const std::string& what, int code);
    void closeAndRemove();

    EncoderSetup setup_;
    AvPtr<AVCodecContext> codec_;
    AvPtr<AVFrame> frame_;
    AvPtr<AVPacket> packet_;
    AVFormatContext* format_ = nullptr;
    AVStream* stream_ = nullptr;
    bool opened_ = false, finished_ = false;
};

} // namespace dimple::video
