#pragma once
// dimple's version: the project's, and where the build came from a git
// checkout, `git describe` at build time. The text lives in one generated
// file (cmake/version.cmake), so a new commit recompiles that file alone.

namespace dimple::cli {

// "0.1 (v0.1-4-g1a2b3c4-dirty)", or "0.1" built from a tree without git.
const char* versionText();

} // namespace dimple::cli
