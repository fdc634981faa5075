#include "scene/png_image.h"

#include "core/atomic_file.h"
#include "core/read_file.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstdio>
#include <cstring>

// Why the classic libpng API and not the simplified png_image one: the
// simplified API's 16-bit (PNG_FORMAT_FLAG_LINEAR) output converts sRGB and
// gAMA-tagged data to linear light and premultiplies colour by alpha. For a
// normal map, whose alpha is a height, both would corrupt the stored values.
//
// The classic API reports errors by longjmp. The rule that keeps this safe:
// a function that calls setjmp creates no object with a destructor, and
// libpng only ever jumps back into such a function. Buffers are allocated
// by the C++ caller before, and inspected after, and the png structs are
// destroyed by an RAII guard in a frame above the setjmp.

namespace dimple {
namespace {

struct PngErrors {
    char message[256];
};

void onError(png_structp png, png_const_charp message) {
    auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::snprintf(errors->message, sizeof errors->message, "%s", message);
    png_longjmp(png, 1);
}

// Warnings (a bad ancillary CRC, a dubious ICC profile) do not stop a read,
// and library code never prints.
void onWarning(png_structp, png_const_charp) {}

struct MemoryReader {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t offset;
};

void readFromMemory(png_structp png, png_bytep out, std::size_t length) {
    auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
    if (length > reader->size - reader->offset) png_error(png, "file ends early");
    std::memcpy(out, reader->data + reader->offset, length);
    reader->offset += length;
}

struct ReadStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~ReadStructs() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct Layout {
    png_uint_32 width, height;
    int channels, bitDepth, sourceBitDepth;
    std::size_t rowBytes;
};

// setjmp frame: no C++ objects.
bool readLayout(png_structp png, png_infop info, Layout* layout) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    // No gamma, sBIT or background transforms: the stored values are the data.
    png_set_expand(png); // palette -> RGB, grey below 8 bits -> 8, tRNS -> alpha
    const int sourceBitDepth = png_get_bit_depth(png, info);
    if (sourceBitDepth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    layout->width = png_get_image_width(png, info);
    layout->height = png_get_image_height(png, info);
    layout->channels = png_get_channels(png, info);
    layout->bitDepth = png_get_bit_depth(png, info);
    layout->sourceBitDepth = sourceBitDepth == 16 ? 16 : 8;
    layout->rowBytes = png_get_rowbytes(png, info);
    return true;
}

// setjmp frame: no C++ objects.
bool readRows(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, nullptr); // checks the rest of the stream, so a cut-off file is an error
    return true;
}

std::uint32_t bigEndian32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

// From the raw IHDR, before libpng runs: the declared size alone decides,
// whatever follows it (a file may claim 10^6 x 10^6 pixels and then end).
std::string sizeProblem(std::span<const std::uint8_t> bytes, const PngLimits& limits) {
    if (bytes.size() < 24 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) return {}; // libpng will object
    const std::uint64_t width = bigEndian32(bytes.data() + 16), height = bigEndian32(bytes.data() + 20);
    const std::string size = "image is " + std::to_string(width) + "x" + std::to_string(height) + " pixels";
    const auto maxDimension = static_cast<std::uint64_t>(std::max(limits.maxDimension, 0));
    if (width > maxDimension || height > maxDimension)
        return size + "; the largest allowed is " + std::to_string(maxDimension) + " on a side";
    if (width * height > limits.maxPixels)
        return size + "; the largest allowed is " + std::to_string(limits.maxPixels) + " pixels";
    return {};
}

// The tEXt chunks before the first IDAT, walked in the bytes already read,
// so nothing is allocated for what a chunk merely declares. A chunk whose
// length runs past the file ends the walk (libpng then reports the file); an
// oversized or keyless tEXt, or one whose CRC is wrong, is skipped.
std::vector<PngText> textChunks(std::span<const std::uint8_t> bytes) {
    std::vector<PngText> texts;
    std::size_t at = 8; // after the signature
    while (at + 12 <= bytes.size() && texts.size() < std::size_t(kMaxPngTexts)) {
        const std::uint32_t length = bigEndian32(bytes.data() + at);
        const std::uint8_t* type = bytes.data() + at + 4;
        if (length > bytes.size() - at - 12) break;
        const std::uint8_t* data = type + 4;
        if (std::memcmp(type, "IDAT", 4) == 0) break;
        // Only a tEXt's CRC matters here; libpng checks the others.
        const auto crcHolds = [&] {
            return static_cast<std::uint32_t>(crc32(crc32(0, Z_NULL, 0), type, uInt(4 + length))) ==
                   bigEndian32(data + length);
        };
        if (std::memcmp(type, "tEXt", 4) == 0 && length <= kMaxPngTextBytes + 80 && crcHolds()) {
            const auto* end = data + length;
            const auto* nul = std::find(data, end, std::uint8_t{0});
            const std::size_t keyLength = std::size_t(nul - data);
            if (nul != end && keyLength >= 1 && keyLength <= 79 && std::size_t(end - nul - 1) <= kMaxPngTextBytes)
                texts.push_back({std::string(data, nul), std::string(nul + 1, end)});
        }
        at += 12 + std::size_t(length);
    }
    return texts;
}

Error problem(const std::string& source, const std::string& what) { return Error{source + ": " + what}; }

} // namespace

Result<Image16> decodePng(std::span<const std::uint8_t> bytes, const std::string& source, const PngLimits& limits) {
    if (bytes.empty()) return problem(source, "empty file");
    if (png_sig_cmp(bytes.data(), 0, std::min<std::size_t>(bytes.size(), 8)) != 0)
        return problem(source, "not a PNG file");
    if (const std::string tooBig = sizeProblem(bytes, limits); !tooBig.empty()) return problem(source, tooBig);

    PngErrors errors{};
    MemoryReader reader{bytes.data(), bytes.size(), 0};
    ReadStructs structs;
    structs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
    if (structs.png) structs.info = png_create_info_struct(structs.png);
    if (!structs.info) return problem(source, "out of memory reading PNG");
    png_set_read_fn(structs.png, &reader, readFromMemory);
    // Our limits, checked above, decide; libpng's own default is 10^6.
    const auto maxDimension = static_cast<png_uint_32>(std::clamp(limits.maxDimension, 1, 0x7fffffff));
    png_set_user_limits(structs.png, maxDimension, maxDimension);
    // Skip every ancillary chunk but tRNS: none of them changes raw values,
    // and libpng allocates (and clears) whatever size an sCAL or text chunk
    // declares, so a 250-byte file could cost 2 GB and seconds of memset.
    // tEXt chunks are read by textChunks() instead, from the bytes in hand.
    png_set_keep_unknown_chunks(structs.png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);

    const std::string corrupt = "truncated or corrupt PNG: ";
    Layout layout{};
    if (!readLayout(structs.png, structs.info, &layout)) return problem(source, corrupt + errors.message);
    const std::size_t samples = std::size_t{layout.width} * layout.height * layout.channels;
    const std::size_t packedRow = std::size_t{layout.width} * layout.channels * (layout.bitDepth / 8);
    if (layout.channels < 1 || layout.channels > 4 || layout.rowBytes != packedRow)
        return problem(source, "unsupported PNG layout"); // cannot happen after png_set_expand

    Image16 image;
    image.text = textChunks(bytes);
    image.width = static_cast<int>(layout.width);
    image.height = static_cast<int>(layout.height);
    image.channels = layout.channels;
    image.sourceBitDepth = layout.sourceBitDepth;
    image.pixels.resize(samples);
    // libpng writes straight into the pixel storage; 8-bit rows are packed
    // into its first half and widened in place afterwards.
    auto* storage = reinterpret_cast<png_bytep>(image.pixels.data());
    std::vector<png_bytep> rows(layout.height);
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = storage + y * packedRow;
    if (!readRows(structs.png, rows.data())) return problem(source, corrupt + errors.message);

    if (layout.bitDepth == 8) {
        // Backwards, so that each byte is read before the widening overwrites it.
        for (std::size_t i = samples; i-- > 0;) image.pixels[i] = static_cast<std::uint16_t>(storage[i] * 257);
    }
    return image;
}

Result<Image16> readPng(const std::string& path, const PngLimits& limits) {
    Result<std::vector<std::uint8_t>> bytes = readWholeFile(path, limits.maxFileBytes);
    if (!bytes) return bytes.error();
    return decodePng(*bytes, path, limits);
}

namespace {

struct MemoryWriter {
    std::vector<std::uint8_t>* out;
};

void writeToMemory(png_structp png, png_bytep data, std::size_t length) {
    auto* writer = static_cast<MemoryWriter*>(png_get_io_ptr(png));
    bool failed = false;
    // An exception must not unwind through libpng's C frames; a jump out of
    // the catch handler would skip the exception's cleanup, hence the flag.
    try {
        writer->out->insert(writer->out->end(), data, data + length);
    } catch (...) {
        failed = true;
    }
    if (failed) png_error(png, "out of memory");
}

void flushNothing(png_structp) {}

struct WriteStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~WriteStructs() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

int colorTypeFor(int channels) {
    switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3: return PNG_COLOR_TYPE_RGB;
    default: return PNG_COLOR_TYPE_RGB_ALPHA;
    }
}

// setjmp frame: no C++ objects.
bool writeRows(png_structp png, png_infop info, const Image16* image, int bitDepth, png_textp texts, int textCount,
               png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, static_cast<png_uint_32>(image->width), static_cast<png_uint_32>(image->height), bitDepth,
                 colorTypeFor(image->channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (textCount > 0) png_set_text(png, info, texts, textCount);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

// PNG stores samples big-endian, whatever the host.
std::vector<std::uint8_t> fileSamples(const Image16& image, int bitDepth) {
    std::vector<std::uint8_t> samples(image.pixels.size() * static_cast<std::size_t>(bitDepth / 8));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const std::uint32_t v = image.pixels[i];
        if (bitDepth == 8) {
            samples[i] = static_cast<std::uint8_t>((v * 255 + 32767) / 65535); // nearest; inverts the *257
        } else {
            samples[2 * i] = static_cast<std::uint8_t>(v >> 8);
            samples[2 * i + 1] = static_cast<std::uint8_t>(v);
        }
    }
    return samples;
}

} // namespace

std::vector<std::uint8_t> encodePng(const Image16& image, int bitDepth) {
    const bool valid = (bitDepth == 8 || bitDepth == 16) && image.channels >= 1 && image.channels <= 4 &&
                       image.width > 0 && image.height > 0 &&
                       image.pixels.size() == std::size_t(image.width) * image.height * image.channels;
    assert(valid && "encodePng: bad bit depth, or pixels do not match width x height x channels");
    if (!valid) return {};

    std::vector<std::uint8_t> samples = fileSamples(image, bitDepth);
    const std::size_t rowBytes = std::size_t(image.width) * image.channels * (bitDepth / 8);
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = samples.data() + y * rowBytes;

    std::vector<std::uint8_t> out;
    MemoryWriter writer{&out};
    PngErrors errors{};
    WriteStructs structs;
    structs.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
    if (structs.png) structs.info = png_create_info_struct(structs.png);
    if (!structs.info) return {};
    png_set_write_fn(structs.png, &writer, writeToMemory, flushNothing);
    // libpng copies them; it only wants non-const pointers.
    std::vector<png_text> texts(image.text.size());
    for (std::size_t i = 0; i < texts.size(); ++i) {
        texts[i].compression = PNG_TEXT_COMPRESSION_NONE;
        texts[i].key = const_cast<char*>(image.text[i].key.c_str());
        texts[i].text = const_cast<char*>(image.text[i].text.c_str());
        texts[i].text_length = image.text[i].text.size();
    }
    if (!writeRows(structs.png, structs.info, &image, bitDepth, texts.data(), int(texts.size()), rows.data()))
        return {};
    return out;
}

Result<std::vector<std::uint8_t>> encodePngFile(const std::string& path, const Image16& image, int bitDepth) {
    std::vector<std::uint8_t> bytes = encodePng(image, bitDepth);
    if (bytes.empty()) return Error{path + ": cannot save: the image cannot be encoded as PNG"};
    return bytes;
}

Status writePngAtomic(const std::string& path, const Image16& image, int bitDepth) {
    const auto bytes = encodePngFile(path, image, bitDepth);
    if (!bytes) return bytes.error();
    return writeFileAtomic(path, *bytes);
}

} // namespace dimple
