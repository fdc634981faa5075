#include "scene/jpeg_image.h"

#include <cassert>
#include <csetjmp>
#include <cstdio> // jpeglib.h uses FILE and size_t without including their headers
#include <cstring>

#include <jpeglib.h>

#include <jerror.h> // after jpeglib.h, which it needs

// libjpeg reports errors through error_exit, which must not return; it
// longjmps here. The rule that keeps this safe is png_image.cpp's: a function
// that calls setjmp creates no object with a destructor, and libjpeg only
// ever jumps back into such a function. Buffers are allocated by the C++
// caller before, and inspected after, and the libjpeg structs are destroyed
// by an RAII guard in a frame above the setjmp.

namespace dimple {
namespace {

struct JpegErrors {
    jpeg_error_mgr manager; // first: libjpeg hands back a pointer to it
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void onError(j_common_ptr info) {
    auto* errors = reinterpret_cast<JpegErrors*>(info->err);
    (*info->err->format_message)(info, errors->message);
    std::longjmp(errors->jump, 1);
}

// Warnings (a corrupt but readable stream) do not stop the work, and library
// code never prints.
void onMessage(j_common_ptr) {}

jpeg_error_mgr* installErrors(JpegErrors& errors) {
    jpeg_error_mgr* manager = jpeg_std_error(&errors.manager);
    manager->error_exit = onError;
    manager->output_message = onMessage;
    return manager;
}

// Compressed bytes go into a std::vector a chunk at a time. jpeg_mem_dest
// is not used: it mallocs and frees its own buffer, and after an error the
// pointer it hands out may already be freed.
struct VectorDestination {
    jpeg_destination_mgr manager; // first: libjpeg hands back a pointer to it
    std::vector<std::uint8_t>* out;
    std::vector<JOCTET> chunk;
};

VectorDestination& destinationOf(j_compress_ptr info) { return *reinterpret_cast<VectorDestination*>(info->dest); }

void startChunk(j_compress_ptr info) {
    VectorDestination& d = destinationOf(info);
    d.manager.next_output_byte = d.chunk.data();
    d.manager.free_in_buffer = d.chunk.size();
}

// An exception must not unwind through libjpeg's C frames, and a jump out
// of a catch handler would skip the exception's cleanup, hence the flag.
void keep(j_compress_ptr info, std::size_t length) {
    VectorDestination& d = destinationOf(info);
    bool failed = false;
    try {
        d.out->insert(d.out->end(), d.chunk.begin(), d.chunk.begin() + std::ptrdiff_t(length));
    } catch (...) {
        failed = true;
    }
    if (failed) {
        info->err->msg_code = JERR_OUT_OF_MEMORY;
        (*info->err->error_exit)(reinterpret_cast<j_common_ptr>(info));
    }
}

boolean keepFullChunk(j_compress_ptr info) {
    keep(info, destinationOf(info).chunk.size());
    startChunk(info);
    return TRUE;
}

void keepLastChunk(j_compress_ptr info) {
    keep(info, destinationOf(info).chunk.size() - destinationOf(info).manager.free_in_buffer);
}

struct Compressor {
    jpeg_compress_struct info{}; // zeroed, so destroying it before jpeg_create_compress is harmless
    JpegErrors errors{};
    ~Compressor() { jpeg_destroy_compress(&info); }
};

// setjmp frame: no C++ objects.
bool compress(Compressor* c, VectorDestination* destination, const Image16* image, const JSAMPLE* samples,
              int quality) {
    c->info.err = installErrors(c->errors);
    if (setjmp(c->errors.jump)) return false;
    jpeg_create_compress(&c->info);
    c->info.dest = &destination->manager;
    c->info.image_width = static_cast<JDIMENSION>(image->width);
    c->info.image_height = static_cast<JDIMENSION>(image->height);
    c->info.input_components = 3;
    c->info.in_color_space = JCS_RGB;
    jpeg_set_defaults(&c->info);
    jpeg_set_quality(&c->info, quality, TRUE);
    for (int i = 0; i < c->info.num_components; ++i)
        c->info.comp_info[i].h_samp_factor = c->info.comp_info[i].v_samp_factor = 1;
    jpeg_start_compress(&c->info, TRUE);
    const std::size_t rowSamples = std::size_t(image->width) * 3;
    while (c->info.next_scanline < c->info.image_height) {
        auto row = const_cast<JSAMPROW>(samples + c->info.next_scanline * rowSamples);
        jpeg_write_scanlines(&c->info, &row, 1);
    }
    jpeg_finish_compress(&c->info);
    return true;
}

} // namespace

Result<std::vector<std::uint8_t>> encodeJpeg(const std::string& name, const Image16& image, int quality) {
    const bool valid = image.channels == 3 && image.width > 0 && image.height > 0 &&
                       image.pixels.size() == std::size_t(image.width) * image.height * image.channels &&
                       quality >= kMinJpegQuality && quality <= kMaxJpegQuality;
    assert(valid && "encodeJpeg: not RGB, pixels do not match width x height x channels, or bad quality");
    if (!valid) return Error{name + ": cannot save: the picture cannot be encoded as JPEG"};

    std::vector<JSAMPLE> samples(image.pixels.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i] = static_cast<JSAMPLE>((std::uint32_t{image.pixels[i]} * 255 + 32767) / 65535);
    std::vector<std::uint8_t> out;
    VectorDestination destination{{}, &out, std::vector<JOCTET>(std::size_t{1} << 16)};
    destination.manager.init_destination = startChunk;
    destination.manager.empty_output_buffer = keepFullChunk;
    destination.manager.term_destination = keepLastChunk;
    Compressor compressor;
    if (!compress(&compressor, &destination, &image, samples.data(), quality))
        return Error{name + ": cannot save: " + compressor.errors.message};
    return out;
}

namespace {

struct Decompressor {
    jpeg_decompress_struct info{};
    JpegErrors errors{};
    ~Decompressor() { jpeg_destroy_decompress(&info); }
};

// setjmp frame: no C++ objects.
bool readHeader(Decompressor* d, const std::uint8_t* bytes, std::size_t size) {
    d->info.err = installErrors(d->errors);
    if (setjmp(d->errors.jump)) return false;
    jpeg_create_decompress(&d->info);
    jpeg_mem_src(&d->info, bytes, static_cast<unsigned long>(size));
    jpeg_read_header(&d->info, TRUE);
    d->info.out_color_space = JCS_RGB; // libjpeg converts grey and YCbCr alike
    jpeg_calc_output_dimensions(&d->info);
    return true;
}

// setjmp frame: no C++ objects.
bool readRows(Decompressor* d, JSAMPLE* samples) {
    if (setjmp(d->errors.jump)) return false;
    jpeg_start_decompress(&d->info);
    const std::size_t rowSamples = std::size_t(d->info.output_width) * std::size_t(d->info.output_components);
    while (d->info.output_scanline < d->info.output_height) {
        JSAMPROW row = samples + d->info.output_scanline * rowSamples;
        jpeg_read_scanlines(&d->info, &row, 1);
    }
    jpeg_finish_decompress(&d->info);
    return true;
}

} // namespace

Result<Image16> decodeJpeg(std::span<const std::uint8_t> bytes, const std::string& name, std::uint64_t maxPixels) {
    if (bytes.empty()) return Error{name + ": empty file"};
    Decompressor d;
    if (!readHeader(&d, bytes.data(), bytes.size())) return Error{name + ": not a readable JPEG: " + d.errors.message};
    const std::uint64_t pixels = std::uint64_t{d.info.output_width} * d.info.output_height;
    if (pixels > maxPixels)
        return Error{name + ": image is " + std::to_string(d.info.output_width) + "x" +
                     std::to_string(d.info.output_height) + " pixels; the largest allowed is " +
                     std::to_string(maxPixels) + " pixels"};
    std::vector<JSAMPLE> samples(pixels * std::uint64_t(d.info.output_components));
    if (!readRows(&d, samples.data())) return Error{name + ": truncated or corrupt JPEG: " + d.errors.message};
    // libjpeg fills what a cut-off or damaged stream lacks and only warns.
    if (d.errors.manager.num_warnings > 0) return Error{name + ": truncated or corrupt JPEG"};
    Image16 image;
    image.width = static_cast<int>(d.info.output_width);
    image.height = static_cast<int>(d.info.output_height);
    image.channels = d.info.output_components;
    image.sourceBitDepth = 8;
    image.pixels.resize(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) image.pixels[i] = static_cast<std::uint16_t>(samples[i] * 257);
    return image;
}

} // namespace dimple
