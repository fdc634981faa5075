#include "support/source_tree.h"

namespace dimple::test {

std::string sourcePath(const std::string& relative) { return std::string(DIMPLE_SOURCE_DIR) + "/" + relative; }

} // namespace dimple::test
