#pragma once
// Where a command's outputs go. The paths are checked before any work is
// done, so a run that cannot write its result fails at once and writes
// nothing; the files are written together at the end.

#include "app/screenshot.h"
#include "core/result.h"

#include <cstdint>
#include <span>
#include <string>

namespace dimple::cli {

// A picture option's value (--out, --screenshot): its extension, in any
// case, names the format: .png, or .jpg / .jpeg. "-" (where allowed) is
// standard output, as PNG. Anything else is a usage error.
struct PictureOutput {
    std::string path;
    app::PictureEncoding encoding;

    bool toStandardOutput() const { return path == "-"; }
    // What an error calls it.
    std::string name() const { return toStandardOutput() ? "standard output" : path; }
};

struct PictureOption {
    const char* name;    // "--out"
    bool standardOutput; // whether "-" is allowed
    int jpegQuality = 0; // --quality; 0: not given (app::kDefaultJpegQuality)
};

// The extension, lower case: "x.JPG" and "x.jpg" are the same kind of file to a person.
std::string lowerExtension(const std::string& path);

// The directory must exist and be writable; an existing path must be a file.
Status checkOutputPath(const std::string& path);

// A file's directory must exist and be writable, and an existing path must be
// a file. --quality is refused for PNG, which it would not change, and "-"
// when standard output is a terminal.
Result<PictureOutput> checkPictureOutput(const std::string& path, const PictureOption& option);

// --save-normal-map: a .png (any case), its directory checked as a
// picture's. Nothing else: JPEG's loss would bend the normals the edits made.
Status checkNormalMapOutput(const std::string& path);
// --save-gltf: a .glb (any case), its directory checked as a picture's.
Status checkMirrorGltfOutput(const std::string& path);

// The picture and, when mapPath is not empty, the normal map it was drawn
// with: both files are written with writeFilesAtomic, or neither; a picture
// for standard output is sent only once the files are in place.
Status writeOutputs(const PictureOutput& picture, std::span<const std::uint8_t> pictureBytes,
                    const std::string& mapPath, std::span<const std::uint8_t> mapBytes);

} // namespace dimple::cli
