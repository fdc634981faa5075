// PNG reading and writing: raw stored values come back exactly (no gamma,
// no premultiplication), every kind of bad input is an Error naming the
// source, and a failed save leaves the old file as it was.
//
// Most inputs are built here byte by byte (zlib + crc32), so the reader is
// checked against the PNG format itself, not against our own encoder.

#include "scene/png_image.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <random>

namespace dimple {
namespace {

using test::FileSizeLimit;
using test::readFileBytes;
using test::TempDir;
using Bytes = std::vector<std::uint8_t>;

enum ColorType : std::uint8_t { Grey = 0, Rgb = 2, Palette = 3, GreyAlpha = 4, Rgba = 6 };

void put32(Bytes& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void putChunk(Bytes& out, const char* type, const Bytes& data) {
    put32(out, static_cast<std::uint32_t>(data.size()));
    Bytes typed(type, type + 4);
    typed.insert(typed.end(), data.begin(), data.end());
    out.insert(out.end(), typed.begin(), typed.end());
    put32(out, static_cast<std::uint32_t>(crc32(0, typed.data(), static_cast<uInt>(typed.size()))));
}

struct Chunk {
    const char* type;
    Bytes data;
};

// `scanlines`: each row starts with its filter byte (0 here: none).
Bytes handMadePng(std::uint32_t width, std::uint32_t height, std::uint8_t bitDepth, ColorType colorType,
                  const Bytes& scanlines, const std::vector<Chunk>& beforeIdat = {}, std::uint8_t interlace = 0) {
    Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes ihdr;
    put32(ihdr, width);
    put32(ihdr, height);
    ihdr.insert(ihdr.end(), {bitDepth, colorType, 0, 0, interlace});
    putChunk(png, "IHDR", ihdr);
    for (const Chunk& chunk : beforeIdat) putChunk(png, chunk.type, chunk.data);
    uLongf size = compressBound(static_cast<uLong>(scanlines.size()));
    Bytes idat(size);
    EXPECT_EQ(compress(idat.data(), &size, scanlines.data(), static_cast<uLong>(scanlines.size())), Z_OK);
    idat.resize(size);
    putChunk(png, "IDAT", idat);
    putChunk(png, "IEND", {});
    return png;
}

Bytes be16(std::initializer_list<std::uint16_t> values) {
    Bytes out;
    for (std::uint16_t v : values) out.insert(out.end(), {std::uint8_t(v >> 8), std::uint8_t(v)});
    return out;
}

Bytes operator+(Bytes a, const Bytes& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const Bytes kFilterNone = {0};
// Claims gamma 1/2.2 and sRGB: a reader that applied colour transforms would change the values.
const std::vector<Chunk> kColourChunks = {{"gAMA", {0, 0, 0xb1, 0x8f}}, {"sRGB", {0}}};

long peakMemoryKb() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

Image16 decode(const Bytes& bytes) {
    Result<Image16> image = decodePng(bytes, "test.png");
    EXPECT_TRUE(image.ok()) << image.error().message;
    return image.ok() ? *image : Image16{};
}

std::string decodeError(const Bytes& bytes, const PngLimits& limits = {}) {
    Result<Image16> image = decodePng(bytes, "test.png", limits);
    EXPECT_FALSE(image.ok());
    return image.ok() ? "" : image.error().message;
}

// Every sample different, in no pattern a PNG filter can predict: compresses badly.
Image16 noise(int width, int height, int channels) {
    Image16 image{.width = width, .height = height, .channels = channels, .sourceBitDepth = 16};
    std::mt19937 random(42);
    for (int i = 0; i < width * height * channels; ++i) image.pixels.push_back(std::uint16_t(random()));
    return image;
}

TEST(Png, SixteenBitRgbReadsRawValues) {
    const Bytes rows = kFilterNone + be16({30000, 0x1234, 65535, 0, 1, 30000});
    const Image16 image = decode(handMadePng(2, 1, 16, Rgb, rows, kColourChunks));
    EXPECT_EQ(image.width, 2);
    EXPECT_EQ(image.height, 1);
    EXPECT_EQ(image.channels, 3);
    EXPECT_EQ(image.sourceBitDepth, 16);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{30000, 0x1234, 65535, 0, 1, 30000}));
}

TEST(Png, SixteenBitRgbaIsNotPremultiplied) {
    const Bytes rows = kFilterNone + be16({30000, 40000, 50000, 0}) + kFilterNone + be16({1, 2, 3, 32768});
    const Image16 image = decode(handMadePng(1, 2, 16, Rgba, rows, kColourChunks));
    EXPECT_EQ(image.channels, 4);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{30000, 40000, 50000, 0, 1, 2, 3, 32768}));
}

TEST(Png, EightBitRgbIsScaledBy257) {
    const Bytes rows = {0, 200, 0, 255, 0, 1, 128, 127};
    const Image16 image = decode(handMadePng(2, 1, 8, Rgb, rows, kColourChunks));
    EXPECT_EQ(image.sourceBitDepth, 8);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{200 * 257, 0, 65535, 0, 257, 128 * 257}));
}

TEST(Png, EightBitRgbaIsNotPremultiplied) {
    const Bytes rows = {0, 200, 100, 50, 0, 10, 20, 30, 255};
    const Image16 image = decode(handMadePng(2, 1, 8, Rgba, rows, kColourChunks));
    EXPECT_EQ(image.channels, 4);
    EXPECT_EQ(image.pixels,
              (std::vector<std::uint16_t>{200 * 257, 100 * 257, 50 * 257, 0, 10 * 257, 20 * 257, 30 * 257, 65535}));
}

TEST(Png, GreyKeepsOneChannel) {
    const Image16 image = decode(handMadePng(3, 1, 8, Grey, {0, 0, 200, 255}));
    EXPECT_EQ(image.channels, 1);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, 200 * 257, 65535}));
}

TEST(Png, LowBitGreyWidensToFullRange) {
    // 1-bit, 8 pixels in one byte: 1 0 1 1 0 0 0 1.
    const Image16 image = decode(handMadePng(8, 1, 1, Grey, {0, 0b10110001}));
    EXPECT_EQ(image.channels, 1);
    EXPECT_EQ(image.sourceBitDepth, 8);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{65535, 0, 65535, 65535, 0, 0, 0, 65535}));
}

TEST(Png, GreyAlphaKeepsTwoChannels) {
    const Image16 image = decode(handMadePng(1, 1, 16, GreyAlpha, kFilterNone + be16({30000, 7})));
    EXPECT_EQ(image.channels, 2);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{30000, 7}));
}

TEST(Png, GreyWithTransparentColourGainsAlpha) {
    const Image16 image = decode(handMadePng(2, 1, 8, Grey, {0, 9, 10}, {{"tRNS", {0, 9}}}));
    EXPECT_EQ(image.channels, 2);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{9 * 257, 0, 10 * 257, 65535}));
}

TEST(Png, PaletteExpandsToRgb) {
    const Bytes palette = {10, 20, 30, 200, 100, 0};
    const Image16 image = decode(handMadePng(3, 1, 8, Palette, {0, 1, 0, 1}, {{"PLTE", palette}}));
    EXPECT_EQ(image.channels, 3);
    EXPECT_EQ(image.sourceBitDepth, 8);
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{200 * 257, 100 * 257, 0, 10 * 257, 20 * 257, 30 * 257,
                                                        200 * 257, 100 * 257, 0}));
}

TEST(Png, PaletteWithTransparencyExpandsToRgba) {
    const Bytes palette = {10, 20, 30, 200, 100, 0};
    const Image16 image =
        decode(handMadePng(2, 1, 4, Palette, {0, 0x01}, {{"PLTE", palette}, {"tRNS", {128}}})); // 4-bit indices 0, 1
    EXPECT_EQ(image.channels, 4);
    EXPECT_EQ(image.pixels,
              (std::vector<std::uint16_t>{10 * 257, 20 * 257, 30 * 257, 128 * 257, 200 * 257, 100 * 257, 0, 65535}));
}

TEST(Png, InterlacedIsDeinterlaced) {
    // Adam7 on 2x2: pass 1 holds (0,0), pass 6 holds (1,0), pass 7 holds row 1.
    const Bytes passes = {0, 11, 0, 22, 0, 33, 44};
    const Image16 image = decode(handMadePng(2, 2, 8, Grey, passes, {}, 1));
    EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{11 * 257, 22 * 257, 33 * 257, 44 * 257}));
}

struct RoundTripCase {
    int channels;
    int bitDepth;
};

class PngRoundTrip : public testing::TestWithParam<RoundTripCase> {};

TEST_P(PngRoundTrip, EncodeThenDecodeGivesTheSamples) {
    const auto [channels, bitDepth] = GetParam();
    Image16 image = noise(7, 5, channels);
    if (bitDepth == 8)
        for (std::uint16_t& v : image.pixels) v = std::uint16_t(v / 257 * 257);
    const Image16 back = decode(encodePng(image, bitDepth));
    EXPECT_EQ(back.width, 7);
    EXPECT_EQ(back.height, 5);
    EXPECT_EQ(back.channels, channels);
    EXPECT_EQ(back.sourceBitDepth, bitDepth);
    EXPECT_EQ(back.pixels, image.pixels);
}

INSTANTIATE_TEST_SUITE_P(AllLayouts, PngRoundTrip,
                         testing::Values(RoundTripCase{1, 8}, RoundTripCase{2, 8}, RoundTripCase{3, 8},
                                         RoundTripCase{4, 8}, RoundTripCase{1, 16}, RoundTripCase{2, 16},
                                         RoundTripCase{3, 16}, RoundTripCase{4, 16}));

TEST(Png, TextChunksRoundTrip) {
    Image16 image = noise(3, 2, 4);
    image.text = {{"dimple base map", "512x256 00ff"}, {"Comment", std::string(kMaxPngTextBytes, 'x')}};
    EXPECT_EQ(decode(encodePng(image, 16)).text, image.text);
}

// Read from the bytes in hand, never from what a chunk declares: too long,
// without a key or with a bad CRC, it is not read, and the image still is.
TEST(Png, TextChunksThatAreOddAreSkipped) {
    const auto text = [](const std::string& body) { return Bytes(body.begin(), body.end()); };
    const Bytes scanlines = {0, 1, 2};
    const Bytes good = handMadePng(2, 1, 8, Grey, scanlines, {{"tEXt", text(std::string("key") + '\0' + "value")}});
    EXPECT_EQ(decode(good).text, (std::vector<PngText>{{"key", "value"}}));
    const Bytes tooLong = handMadePng(
        2, 1, 8, Grey, scanlines, {{"tEXt", text(std::string("key") + '\0' + std::string(kMaxPngTextBytes + 1, 'x'))}});
    EXPECT_TRUE(decode(tooLong).text.empty());
    const Bytes noKey = handMadePng(2, 1, 8, Grey, scanlines, {{"tEXt", text(std::string(1, '\0') + "value")}});
    EXPECT_TRUE(decode(noKey).text.empty());
    const Bytes noNul = handMadePng(2, 1, 8, Grey, scanlines, {{"tEXt", text("keyvalue")}});
    EXPECT_TRUE(decode(noNul).text.empty());
    Bytes badCrc = good;
    badCrc[8 + 25 + 8] ^= 1; // the key's first letter, after IHDR and the chunk's length and type
    const Image16 image = decode(badCrc);
    EXPECT_TRUE(image.text.empty());
    EXPECT_EQ(image.pixels, decode(good).pixels);
}

TEST(Png, EightBitEncodeRoundsToTheNearestLevel) {
    Image16 image{.width = 3,
                  .height = 1,
                  .channels = 1,
                  .pixels = {200 * 257 + 128, 200 * 257 + 129, 65535 - 100},
                  .sourceBitDepth = 16};
    EXPECT_EQ(decode(encodePng(image, 8)).pixels, (std::vector<std::uint16_t>{200 * 257, 201 * 257, 65535}));
}

TEST(Png, EmptyInput) { EXPECT_EQ(decodeError({}), "test.png: empty file"); }

TEST(Png, NotAPng) {
    EXPECT_EQ(decodeError({'G', 'I', 'F', '8', '9', 'a', 0, 0, 0, 0}), "test.png: not a PNG file");
    EXPECT_EQ(decodeError({'x'}), "test.png: not a PNG file");
    // What a text-mode transfer does to the signature.
    EXPECT_EQ(decodeError({0x89, 'P', 'N', 'G', '\n', 0x1a, '\n', 0, 0}), "test.png: not a PNG file");
}

TEST(Png, TruncatedHalfWay) {
    Bytes png = encodePng(noise(64, 64, 4), 16);
    png.resize(png.size() / 2);
    EXPECT_EQ(decodeError(png).rfind("test.png: truncated or corrupt PNG: ", 0), 0u);
}

TEST(Png, EveryPrefixOfAFileIsAnError) {
    const Bytes png = encodePng(noise(5, 3, 3), 8);
    for (std::size_t size = 1; size < png.size(); ++size) {
        const Result<Image16> image = decodePng({png.data(), size}, "test.png");
        ASSERT_FALSE(image.ok()) << "a file cut to " << size << " of " << png.size() << " bytes decoded";
        EXPECT_EQ(image.error().message.rfind("test.png: truncated or corrupt PNG: ", 0), 0u) << image.error().message;
    }
}

TEST(Png, BadImageDataChecksum) {
    Bytes png = handMadePng(2, 1, 8, Rgb, {0, 1, 2, 3, 4, 5, 6});
    png[png.size() - 12 - 1] ^= 0xff; // the IDAT CRC, just before the 12-byte IEND
    EXPECT_EQ(decodeError(png), "test.png: truncated or corrupt PNG: IDAT: CRC error");
}

TEST(Png, HugeDeclaredWidthIsRefusedBeforeReading) {
    // Nothing follows the IHDR: the size alone must decide.
    Bytes png = handMadePng(1000000, 5, 8, Rgb, {});
    png.resize(8 + 25);
    EXPECT_EQ(decodeError(png), "test.png: image is 1000000x5 pixels; the largest allowed is 16384 on a side");
}

TEST(Png, HugeAncillaryChunkIsNotAllocated) {
    // libpng would allocate and clear the ~2 GB an sCAL or tEXt chunk declares:
    // no error, just seconds and gigabytes, so the memory high-water mark tells.
    const long maxRssKb = peakMemoryKb();
    for (const char* type : {"sCAL", "tEXt", "zTXt", "iCCP"}) {
        Bytes png = handMadePng(2, 1, 8, Grey, {0, 1, 2});
        Bytes huge;
        put32(huge, 0x7fff0000);
        huge.insert(huge.end(), type, type + 4);
        huge.insert(huge.end(), 40, 'x');
        png.insert(png.begin() + 8 + 25, huge.begin(), huge.end());
        EXPECT_EQ(decodeError(png), "test.png: truncated or corrupt PNG: file ends early") << type;
    }
    EXPECT_LT(peakMemoryKb() - maxRssKb, 256 * 1024);
}

TEST(Png, DeclaredPixelCountIsLimited) {
    EXPECT_EQ(decodeError(handMadePng(10000, 10000, 8, Grey, {})),
              "test.png: image is 10000x10000 pixels; the largest allowed is 67108864 pixels");
    PngLimits small;
    small.maxDimension = 4;
    EXPECT_EQ(decodeError(handMadePng(5, 1, 8, Grey, {0, 1, 2, 3, 4, 5}), small),
              "test.png: image is 5x1 pixels; the largest allowed is 4 on a side");
}

TEST(Png, ZeroWidthIsCorrupt) {
    EXPECT_EQ(decodeError(handMadePng(0, 1, 8, Grey, {0})).rfind("test.png: truncated or corrupt PNG: ", 0), 0u);
}

TEST(Png, RandomDamageIsAnErrorOrAnImageNeverACrash) {
    const Bytes good = encodePng(noise(9, 6, 4), 16);
    std::mt19937 random(1234);
    for (int trial = 0; trial < 3000; ++trial) {
        Bytes bad = good;
        const int flips = 1 + trial % 4;
        for (int i = 0; i < flips; ++i) bad[random() % bad.size()] ^= std::uint8_t(1u << (random() % 8));
        const Result<Image16> image = decodePng(bad, "test.png");
        if (image.ok()) {
            EXPECT_EQ(image->pixels.size(), std::size_t(image->width) * image->height * image->channels);
        } else {
            EXPECT_EQ(image.error().message.rfind("test.png: ", 0), 0u);
        }
    }
}

TEST(PngFile, ReadsWhatWasSaved) {
    TempDir dir;
    const Image16 image = noise(6, 4, 3);
    ASSERT_TRUE(writePngAtomic(dir.file("a.png"), image, 16).ok());
    Result<Image16> back = readPng(dir.file("a.png"));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->pixels, image.pixels);
    EXPECT_EQ(readFileBytes(dir.file("a.png")), encodePng(image, 16));
}

TEST(PngFile, ReadErrorsNameThePath) {
    TempDir dir;
    const std::string missing = dir.file("missing.png");
    EXPECT_EQ(readPng(missing).error().message, missing + ": cannot read: No such file or directory");
    EXPECT_EQ(readPng(dir.path()).error().message, dir.path() + ": cannot read: it is a directory");
    ASSERT_TRUE(writePngAtomic(dir.file("a.png"), noise(2, 2, 1), 8).ok());
    std::filesystem::resize_file(dir.file("a.png"), 0);
    EXPECT_EQ(readPng(dir.file("a.png")).error().message, dir.file("a.png") + ": empty file");
}

TEST(PngFile, FileSizeIsLimited) {
    TempDir dir;
    ASSERT_TRUE(writePngAtomic(dir.file("a.png"), noise(64, 64, 4), 16).ok());
    PngLimits limits;
    limits.maxFileBytes = 1000;
    EXPECT_EQ(readPng(dir.file("a.png"), limits).error().message,
              dir.file("a.png") + ": file is larger than the 1000 bytes allowed");
}

TEST(PngFile, SaveIntoMissingDirectoryFailsAndLeavesNothing) {
    TempDir dir;
    const std::string path = dir.file("no/such/dir/a.png");
    const Status saved = writePngAtomic(path, noise(2, 2, 3), 16);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message,
              path + ": cannot save: directory '" + dir.file("no/such/dir") + "' does not exist");
    EXPECT_TRUE(dir.entries().empty());
}

TEST(PngFile, SaveOverADirectoryFails) {
    TempDir dir;
    std::filesystem::create_directory(dir.file("a.png"));
    const Status saved = writePngAtomic(dir.file("a.png"), noise(2, 2, 3), 16);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, dir.file("a.png") + ": cannot save: it is a directory");
    EXPECT_TRUE(std::filesystem::is_directory(dir.file("a.png")));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}

TEST(PngFile, FailedSaveLeavesTheOldFileByteIdentical) {
    TempDir dir;
    const std::string path = dir.file("a.png");
    ASSERT_TRUE(writePngAtomic(path, noise(4, 4, 3), 8).ok());
    const Bytes old = readFileBytes(path);
    Status saved = Ok{};
    {
        // Big enough for the old file, far too small for the new one.
        FileSizeLimit limit(4096);
        saved = writePngAtomic(path, noise(256, 256, 4), 16);
    }
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, path + ": cannot save: File too large");
    EXPECT_EQ(readFileBytes(path), old);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}

} // namespace
} // namespace dimple
