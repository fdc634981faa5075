#pragma once
// JSON text to a document, for the scene reader: every syntax error, a key
// written twice among them, comes back as "SOURCE:LINE:COL: reason".

#include "core/result.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace dimple {

// The text's nesting is checked on the raw bytes before parsing, because
// destroying a very deep JSON value recurses and can overflow the stack.
Result<nlohmann::json> readJsonDocument(std::string_view text, const std::string& source, int maxNesting);

// JSON paths as the messages write them: "ball.radius", "objects[2]".
std::string jsonChild(const std::string& path, std::string_view key);
std::string jsonElement(const std::string& path, std::size_t index);

} // namespace dimple
