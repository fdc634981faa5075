#include "gl/egl_context.h"
#include "gl/keep_loaded.h"

#include <epoxy/egl.h>
#include <fmt/format.h>

#include <array>
#include <vector>

namespace dimple::gl {

namespace {

struct Candidate {
    EGLenum platform;
    void* nativeDisplay;
    const char* name;
};

std::vector<Candidate> candidates() {
    std::vector<Candidate> out;
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string ext = clientExtensions ? clientExtensions : "";
    if (ext.find("EGL_MESA_platform_surfaceless") != std::string::npos)
        out.push_back({EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "surfaceless"});
    if (ext.find("EGL_EXT_platform_device") != std::string::npos) {
        std::array<EGLDeviceEXT, 8> devices{};
        EGLint count = 0;
        if (eglQueryDevicesEXT(static_cast<EGLint>(devices.size()), devices.data(), &count))
            for (EGLint i = 0; i < count; ++i)
                out.push_back({EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], "device"});
    }
    return out;
}

EGLContext makeContext(EGLDisplay display, bool debug) {
    if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_CONTEXT_OPENGL_DEBUG,
                                 debug ? EGL_TRUE : EGL_FALSE,
                                 EGL_NONE};
    // No config: everything renders into framebuffer objects.
    return eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
}

} // namespace

Result<std::unique_ptr<EglContext>> EglContext::create(bool debug) {
    for (const Candidate& c : candidates()) {
        EGLDisplay display = eglGetPlatformDisplayEXT(c.platform, c.nativeDisplay, nullptr);
        if (display == EGL_NO_DISPLAY) continue;
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) continue;
        EGLContext context = makeContext(display, debug);
        if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
            if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
            eglTerminate(display);
            continue;
        }
        keepLoadedLibrariesForLeakReports();
        auto out = std::unique_ptr<EglContext>(new EglContext());
        out->display_ = display;
        out->context_ = context;
        out->platform_ = c.name;
        return out;
    }
    return Error{"no headless OpenGL 4.5 core context: EGL offers neither a surfaceless nor a device platform "
                 "that can make one (is Mesa's libegl1 / libgl1-mesa-dri installed?)"};
}

EglContext::~EglContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

} // namespace dimple::gl
