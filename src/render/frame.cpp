#include "render/frame.h"

namespace dimple::render {

View makeView(glm::vec3 eye, const glm::mat4& view, const glm::mat4& proj, int uniformSlot, int heightPx) {
    const glm::mat4 viewProj = proj * view;
    return {eye, view, proj, viewProj, frustumOf(viewProj), uniformSlot, 0.5f * float(heightPx) * proj[1][1]};
}

ViewBlock viewBlock(const View& v) { return {v.viewProj, glm::inverse(v.viewProj), v.view, glm::vec4(v.eye, 1.0f)}; }

} // namespace dimple::render
