#pragma once
// "Did you mean": the known word nearest to a misspelt one, for the scene's
// keys and the command line's options alike.

#include <optional>
#include <span>
#include <string_view>

namespace dimple {

// Edits (insert, delete, substitute, swap two neighbours) that turn a into b.
// A swap counts once: "raduis" is one slip from "radius", not two.
std::size_t editDistance(std::string_view a, std::string_view b);

// The known word nearest to `typed`, when it is near enough to be what the
// person meant; the first of equally near ones.
std::optional<std::string_view> closestMatch(std::string_view typed, std::span<const std::string_view> known);

} // namespace dimple
