// PNG decoding from arbitrary bytes: every input must come back as an image
// or an Error, never a crash or a sanitizer report.

#include "scene/png_image.h"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Small limits: a valid header may declare 16384x16384, which would be a
    // legitimate multi-gigabyte allocation and trip -rss_limit_mb, not a bug.
    dimple::PngLimits limits;
    limits.maxDimension = 4096;
    limits.maxPixels = 1u << 20;
    limits.maxFileBytes = 1u << 20;
    (void)dimple::decodePng(std::span(data, size), "fuzz.png", limits);
    return 0;
}
