#pragma once
// Files of the source tree that tests read: README.md, scenes/, scripts/.

#include <string>

namespace dimple::test {

// The path of `relative` (say "README.md") in the source tree this test was built from.
std::string sourcePath(const std::string& relative);

} // namespace dimple::test
