// Scene JSON from arbitrary bytes: every input must come back as a Scene or
// an Error, never a crash, a hang or a sanitizer report.

#include "scene/scene_json.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // A source with a directory, so relative normal-map paths get resolved too.
    (void)dimple::parseScene(text, "fuzz/scene.json");
    return 0;
}
