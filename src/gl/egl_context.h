#pragma once
// A GL 4.5 core context with no window and no X server, through EGL. Mesa's
// surfaceless platform serves llvmpipe; the device platform serves NVIDIA.

#include "core/result.h"

#include <memory>
#include <string>

namespace dimple::gl {

class EglContext {
public:
    static Result<std::unique_ptr<EglContext>> create(bool debug);
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    const std::string& platform() const { return platform_; }

private:
    EglContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string platform_;
};

} // namespace dimple::gl
