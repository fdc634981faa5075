#pragma once
// PNG files as raw stored sample values: no gamma, sBIT or colour-space
// transforms, because the files dimple reads are data (normal maps), not
// pictures. Bad input of any kind is an Error, never a crash or a print.

#include "core/result.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace dimple {

// An uncompressed tEXt chunk: a keyword of 1 to 79 Latin-1 characters and
// its text. dimple's autosaves name the map they belong to in one.
struct PngText {
    std::string key, text;
    bool operator==(const PngText&) const = default;
};

struct Image16 {
    int width = 0, height = 0, channels = 0; // channels 1..4: grey, grey+alpha, RGB, RGBA
    std::vector<std::uint16_t> pixels{};     // rows top-to-bottom as in the file; 8-bit samples scaled by 257
    int sourceBitDepth = 16;                 // 8 or 16: what the file had (1, 2 and 4 count as 8)
    // Before the image data: read up to kMaxPngTexts of at most
    // kMaxPngTextBytes each, longer ones skipped; all of them written.
    std::vector<PngText> text{};
};

inline constexpr int kMaxPngTexts = 16;
inline constexpr std::size_t kMaxPngTextBytes = 4096;

// Checked against the IHDR before anything is allocated for the pixels.
struct PngLimits {
    int maxDimension = 16384;
    std::uint64_t maxPixels = 64ull << 20;
    std::uint64_t maxFileBytes = 1ull << 30; // readPng only: the whole file is read into memory
};

// Errors read "PATH: what is wrong". Palette and low-bit-depth grey are
// expanded, tRNS becomes an alpha channel; otherwise the file's channels are kept.
Result<Image16> readPng(const std::string& path, const PngLimits& limits = {});
// `source` names the bytes in error messages. Used by readPng and the fuzzer.
Result<Image16> decodePng(std::span<const std::uint8_t> bytes, const std::string& source, const PngLimits& limits = {});

// bitDepth is 8 or 16; at 8 bits each sample is rounded to the nearest of
// the 256 levels, so 8-bit values read by readPng come back exactly.
// Precondition: 1 <= channels <= 4, width and height > 0, pixels sized to match.
// Empty only if libpng fails (out of memory).
std::vector<std::uint8_t> encodePng(const Image16& image, int bitDepth);
// encodePng, for the file at `path`: fails as "PATH: cannot save: <reason>".
Result<std::vector<std::uint8_t>> encodePngFile(const std::string& path, const Image16& image, int bitDepth);
// Encodes, then saves with writeFileAtomic: "PATH: cannot save: <reason>".
Status writePngAtomic(const std::string& path, const Image16& image, int bitDepth);

} // namespace dimple
