#include "render/renderer.h"

#include "bindings.h"
#include "core/cube_size.h"
#include "core/hash.h"
#include "gl/fenced_time.h"
#include "scene/mirror_mesh.h"

#include <glm/gtc/matrix_transform.hpp>

#include <stdexcept>

namespace dimple::render {

namespace {

// The mirror's mesh serves picking, projectiles and the crater stamp; the
// pass draws the exact sphere. Its facets lie within 0.24% of the radius
// inside the sphere, and a UV quad is 10x10 texels of a 1024-wide map.
constexpr int kMirrorSegments = 96;
constexpr int kMirrorRings = 48;

SceneBlock sceneBlock(const Scene& scene) {
    SceneBlock b;
    b.skyTop = glm::vec4(scene.sky.top, 1.0f);
    b.skyBottom = glm::vec4(scene.sky.bottom, 1.0f);
    b.ambient = glm::vec4(scene.ambient, 0.0f, 0.0f, 0.0f);
    return b;
}

} // namespace

View cameraView(const CameraPose& camera, glm::ivec2 size, glm::vec2 jitterPx) {
    const float aspect = float(size.x) / float(std::max(size.y, 1));
    const glm::vec2 jitterNdc = 2.0f * jitterPx / glm::vec2(glm::max(size, glm::ivec2(1)));
    const glm::mat4 proj = glm::translate(glm::mat4(1.0f), glm::vec3(jitterNdc, 0.0f)) *
                           perspectiveInfinite(glm::radians(camera.fovYDeg), aspect, kMainNearPlane);
    return makeView(camera.position, lookAlong(camera.position, camera.forward), proj, 0, size.y);
}

Renderer::Mirror::Mirror(int cubeSize, const NormalMapImage& normalMap, const MirrorDesc* body)
    : mesh(body && body->mesh ? body->mesh->mesh : makeUvSphere(kMirrorSegments, kMirrorRings)), bvh(mesh),
      normalMap(normalMap), capture(std::make_unique<CubeCapture>(cubeSize)) {
    if (body && body->mesh) surface.emplace(mesh, "mirror mesh");
}

Renderer::Renderer(const RendererOptions& options, std::span<const NormalMapImage> normalMaps,
                   std::span<const MirrorDesc> bodies)
    : views_("view uniforms", ScenePass::kMaxViews), sceneUniforms_(gl::Buffer::create("scene uniforms")),
      autoCubeSize_(options.cubeSize <= 0),
      mirrorPass_(options.mirrorSearchScale), queries_{gl::Query::create(GL_TIME_ELAPSED, "capture time"),
                                                       gl::Query::create(GL_TIME_ELAPSED, "main time"),
                                                       gl::Query::create(GL_TIME_ELAPSED, "mirror time"),
                                                       gl::Query::create(GL_TIME_ELAPSED, "present time")} {
    // Bilinear taps across a face edge must read the neighbouring face, or
    // every cube seam shows in the mirror.
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glNamedBufferStorage(sceneUniforms_.id(), sizeof(SceneBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
    mirrors_.reserve(normalMaps.size());
    for (std::size_t m = 0; m < normalMaps.size(); ++m)
        mirrors_.emplace_back(options.cubeSize > 0 ? options.cubeSize : kMinAutoCubeSize, normalMaps[m],
                              m < bodies.size() ? &bodies[m] : nullptr);
}

MirrorParams Renderer::mirrorParams(const MirrorDesc& mirror) {
    MirrorParams m;
    m.model = mirrorModel(mirror);
    m.captureCenter = mirror.center;
    m.radius = mirror.radius;
    m.reflectance = mirror.reflectance;
    m.tint = mirror.tint;
    return m;
}

std::vector<MirrorBody> Renderer::mirrorBodies(const Scene& scene) const {
    std::vector<MirrorBody> bodies;
    for (std::size_t m = 0; m < mirrors_.size(); ++m)
        bodies.push_back({mirrors_[m].bvh, mirrorModel(scene.mirrors.at(m))});
    return bodies;
}

void Renderer::invalidateCapture() {
    for (Mirror& mirror : mirrors_) mirror.tracker.invalidate();
}

void Renderer::setCubeSize(int size) {
    autoCubeSize_ = size <= 0;
    for (Mirror& mirror : mirrors_)
        if (size > 0 && size != mirror.capture->size()) replaceCapture(mirror, size, mirror.capture->mipmapped());
}

void Renderer::replaceCapture(Mirror& mirror, int size, bool mipmapped) {
    mirror.capture = std::make_unique<CubeCapture>(size, mipmapped);
    ++mirror.environmentRevision;
    // A new cube holds nothing yet. The tracker would see the size change at
    // the next capture, but not a size that went and came back in between
    // (auto sizing while the normals view skips the capture).
    mirror.tracker.invalidate();
}

void Renderer::chooseCubeSize(Mirror& mirror, const MirrorDesc& desc, const FrameContext& frame) {
    if (frame.footprintReflections != mirror.capture->mipmapped())
        replaceCapture(mirror, mirror.capture->size(), frame.footprintReflections);
    if (!autoCubeSize_) return;
    const float radiusPx = projectedRadiusPx(frame.camera.position, desc.center, desc.radius,
                                             glm::radians(frame.camera.fovYDeg), frame.size.y);
    const int size = autoCubeSize(radiusPx, mirror.capture->size());
    if (size != mirror.capture->size()) replaceCapture(mirror, size, frame.footprintReflections);
}

void Renderer::ensureMainTarget(int width, int height) {
    if (mainSize_ == glm::ivec2(width, height)) return;
    mainSize_ = {width, height};
    mainColor_ = gl::Texture::create(GL_TEXTURE_2D, "main colour");
    mainDepth_ = gl::Texture::create(GL_TEXTURE_2D, "main depth");
    glTextureStorage2D(mainColor_.id(), 1, kMainColorFormat, width, height);
    glTextureStorage2D(mainDepth_.id(), 1, kMainDepthFormat, width, height);
    mainFramebuffer_ = gl::Framebuffer::create("main");
    glNamedFramebufferTexture(mainFramebuffer_.id(), GL_COLOR_ATTACHMENT0, mainColor_.id(), 0);
    glNamedFramebufferTexture(mainFramebuffer_.id(), GL_DEPTH_ATTACHMENT, mainDepth_.id(), 0);
    if (glCheckNamedFramebufferStatus(mainFramebuffer_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("main framebuffer is incomplete");
}

namespace {
double& passTime(PassTimes& times, int pass) {
    double PassTimes::*const kSlots[] = {&PassTimes::capture, &PassTimes::main, &PassTimes::mirror,
                                         &PassTimes::present};
    return times.*kSlots[pass];
}
} // namespace

template <typename F> void Renderer::timed(Pass pass, F&& draw) {
    const bool query = timing_ == Timing::Queries;
    queried_[pass] = query;
    const auto queried = [&] {
        if (query) glBeginQuery(GL_TIME_ELAPSED, queries_[pass].id());
        draw();
        if (query) glEndQuery(GL_TIME_ELAPSED);
    };
    if (timing_ == Timing::Finish)
        passTime(stats_.ms, pass) = gl::fencedMs(queried);
    else
        queried();
}

// After the frame: waits for the GPU, once, rather than after each pass.
void Renderer::readQueries() {
    for (int pass = 0; pass < kPasses; ++pass) {
        if (!queried_[pass]) continue;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(queries_[pass].id(), GL_QUERY_RESULT, &ns);
        passTime(stats_.ms, pass) = double(ns) * 1e-6;
    }
}

// The faces of the mirror's cube that changed, if any.
void Renderer::capture(Mirror& m, const MirrorParams& mirror, std::uint64_t sceneHash) {
    const CaptureSetup setup{mirror.captureCenter, CubeCapture::nearPlane(mirror.radius), m.capture->size(), sceneHash};
    if (recaptureEverything_) m.tracker.invalidate();
    const int stale = m.tracker.staleFaces(setup, scene_.tracked());
    if (stale == 0) return;
    timed(kCapture, [&] {
        m.capture->draw(mirror.captureCenter, mirror.radius, stale, m.tracker.staleTexels(), scene_, views_, stats_);
    });
    ++m.environmentRevision;
}

// The mirror's surface, or its pixels of last frame when nothing it shows changed.
void Renderer::drawMirror(Mirror& m, const MirrorParams& mirror, const FrameContext& frame, const View& camera,
                          const ViewBlock& cameraBlock) {
    const MirrorInputs inputs{cameraBlock, mirrorBlock(mirror, frame.reflections, frame.mirrorView), frame.size,
                              m.environmentRevision, m.normalMap.revision()};
    // A supersampled frame's samples each see the scene from their own
    // subpixel offset: keeping one would only cost a copy, since the next
    // sample, shifted, can never use it.
    const bool jittered = frame.jitterPx != glm::vec2(0.0f);
    const bool reused = !jittered && m.reuse.restore(inputs, mainColor_.id(), mainDepth_.id());
    stats_.mirrorReused = stats_.mirrorReused && reused;
    if (reused) return;
    bool drawn = true;
    if (m.surface)
        mirrorMeshPass_.draw(camera, views_, inputs.mirror, *m.surface, m.mesh.indices.size(), m.capture->texture(),
                             m.capture->distanceTexture(), m.normalMap.texture(), stats_);
    else
        drawn = mirrorPass_.draw(camera, views_, inputs.mirror, m.capture->texture(), m.capture->distanceTexture(),
                                 m.normalMap.texture(), mainFramebuffer_.id(), frame.size, stats_);
    if (jittered) return;
    const PixelRect rect =
        drawn ? pixelBounds(camera.viewProj, {mirror.captureCenter, mirror.radius}, frame.size) : PixelRect{};
    m.reuse.keep(inputs, rect, mainColor_.id(), mainDepth_.id());
}

void Renderer::render(const FrameContext& frame, const RenderTarget& target) {
    stats_ = {};
    queried_.fill(false);
    const Scene& scene = frame.scene;
    for (std::size_t m = 0; m < mirrors_.size(); ++m) chooseCubeSize(mirrors_[m], scene.mirrors.at(m), frame);
    stats_.cubeSize = mirrors_.front().capture->size();
    const SceneBlock block = sceneBlock(scene);
    glNamedBufferSubData(sceneUniforms_.id(), 0, sizeof(block), &block);
    glBindBufferBase(GL_UNIFORM_BUFFER, UBO_SCENE, sceneUniforms_.id());
    scene_.update(scene, frame.timeS, frame.transientObjects, frame.transientIds);

    const bool shaded = frame.mirrorView == MirrorView::Shaded;
    if (frame.drawBall && shaded)
        for (std::size_t m = 0; m < mirrors_.size(); ++m)
            capture(mirrors_[m], mirrorParams(scene.mirrors[m]), hashBytes(&block, sizeof(block), scene_.lightsLook()));

    ensureMainTarget(frame.size.x, frame.size.y);
    const View camera = cameraView(frame.camera, frame.size, frame.jitterPx);
    const ViewBlock cameraBlock = viewBlock(camera);
    views_.write(camera.uniformSlot, cameraBlock);
    glBindFramebuffer(GL_FRAMEBUFFER, mainFramebuffer_.id());
    // Every pass into the main target writes linear light; the target stores sRGB codes.
    glEnable(GL_FRAMEBUFFER_SRGB);
    glViewport(0, 0, frame.size.x, frame.size.y);
    glDisable(GL_SCISSOR_TEST);
    const GLfloat black[4] = {0, 0, 0, 0};
    static constexpr GLfloat kFarDepth = 1.0f;
    glClearNamedFramebufferfv(mainFramebuffer_.id(), GL_COLOR, 0, black);
    glClearNamedFramebufferfv(mainFramebuffer_.id(), GL_DEPTH, 0, &kFarDepth);
    // The mirrors first: the depth they leave rejects every scene fragment
    // behind them before shading, so their pixels are shaded once.
    if (frame.drawBall)
        timed(kMirror, [&] {
            stats_.mirrorReused = true;
            for (std::size_t m = 0; m < mirrors_.size(); ++m)
                drawMirror(mirrors_[m], mirrorParams(scene.mirrors[m]), frame, camera, cameraBlock);
        });
    // The normals view shows the mirror alone, on black.
    if (shaded) timed(kMain, [&] { stats_.triangles = scene_.draw(camera, views_, stats_); });
    timed(kPresent, [&] { present_.draw(mainFramebuffer_.id(), target.framebuffer, target.width, target.height); });
    ++stats_.drawCalls;
    readQueries();
}

} // namespace dimple::render
