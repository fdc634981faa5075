#pragma once
// Where render's frames go, chosen by --out and checked before anything is
// drawn: one still (as render has always written it, with
// --save-normal-map's map: both or neither), a numbered picture sequence,
// or a clip (video/clip_writer.h).

#include "cli/command_line.h"
#include "core/result.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace dimple::cli {

class FrameOutput {
public:
    virtual ~FrameOutput() = default;
    // Frame `index` of the run: RGBA8 of the command's size, top row first.
    virtual Status add(std::span<const std::uint8_t> rgba, int index) = 0;
    // After the last frame, or an interrupt: completes the files, and writes
    // the map when mapPath is not empty.
    virtual Status finish(const std::string& mapPath, std::span<const std::uint8_t> mapBytes) = 0;
    // What `frames` frames done left behind, for the line an interrupt prints.
    virtual std::string kept(int frames) const = 0;
};

Result<std::unique_ptr<FrameOutput>> chooseFrameOutput(const RenderCommand& command);

} // namespace dimple::cli
