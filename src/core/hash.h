#pragma once
// FNV-1a over raw bytes: enough to tell "changed or not" (the capture's
// change tracking) and "the same map or not" (the autosave's base), where
// nobody is trying to collide on purpose. Not a strong hash.

#include <cstddef>
#include <cstdint>

namespace dimple {

std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t seed = 14695981039346656037ull);

} // namespace dimple
