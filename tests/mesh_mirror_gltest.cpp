// A glTF mesh as the mirror, drawn and dented: a sphere mesh looks like the
// analytic ball, and a crater pressed into a curved mesh reads back as the
// same symmetric bowl, across the UV seam between two islands too. The
// meshes are made here (support/mirror_shapes.h).

#include "gl/gl_fixture.h"
#include "render/crater_stamp.h"
#include "scene/mirror_mesh.h"
#include "sim/crater_profile.h"
#include "sim/picking.h"
#include "support/accuracy_scenes.h"
#include "support/mirror_shapes.h"
#include "support/reference_tracer.h"
#include "support/temp_dir.h"

namespace dimple::test {
namespace {

class MeshMirrorTest : public GlTest {
protected:
    // The scene's ball replaced by the file's only mesh, placed at `position`.
    MirrorDesc meshBall(const MirrorDesc& sphere, const Mesh& mesh, glm::vec3 position, bool tangents = true) {
        GltfBuilder b;
        b.addRootNode({{"mesh", addMirrorMesh(b, mesh, {.texcoords = true, .tangents = tangents})}});
        b.write(dir.file("mirror.glb"), true);
        MirrorDesc ball = sphere;
        ball.meshSource.emplace();
        ball.meshSource->path = dir.file("mirror.glb");
        ball.meshSource->position = position;
        const Status loaded = loadMirrorBody(ball);
        EXPECT_TRUE(loaded.ok()) << loaded.error().message;
        return ball;
    }

    TempDir dir;
};

std::vector<std::uint8_t> nonBlack(const RgbImage& image) {
    std::vector<std::uint8_t> mask(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < mask.size(); ++i)
        mask[i] = image.rgb[3 * i] + image.rgb[3 * i + 1] + image.rgb[3 * i + 2] > 0 ? 1 : 0;
    return mask;
}

TEST_F(MeshMirrorTest, AUvSphereMeshRendersAsTheAnalyticBall) {
    const Scene sphereScene = demoScene();
    Scene meshScene = sphereScene;
    const MirrorDesc& ball = sphereScene.mirrors[0];
    meshScene.mirrors[0] = meshBall(ball, uvSphere(ball.radius, 192, 96), ball.center);
    // The capture centre and reach are the sphere's: the box of a sphere is centred on it.
    ASSERT_NEAR(glm::distance(meshScene.mirrors[0].center, ball.center), 0.0f, 1e-5f);
    ASSERT_NEAR(meshScene.mirrors[0].radius, ball.radius, 1e-5f);

    for (const render::MirrorView view : {render::MirrorView::Normals, render::MirrorView::Shaded}) {
        SCOPED_TRACE(view == render::MirrorView::Normals ? "normals" : "shaded");
        FrameRequest request;
        request.view = view;
        const RgbImage analytic = renderFrame(sphereScene, request);
        render::Renderer renderer({request.cubeSize}, flatNormalMap(64, 64), meshScene.mirrors[0]);
        const RgbImage mesh = renderFrame(renderer, meshScene, request);
        FrameRequest normals = request;
        normals.view = render::MirrorView::Normals;
        const std::vector<std::uint8_t> ballPixels = nonBlack(renderFrame(sphereScene, normals));
        // A 192 x 96 mesh's chords lie within 1.4e-4 radii of the sphere and
        // its interpolated normals within 0.01 degrees of the exact ones;
        // the outline's pixels (2 px eroded away) may fall either side. The
        // normals view then agrees to a level of 255 everywhere (measured:
        // all pixels). Shaded, the reflection's hard edges (the checker, the
        // boxes), seen from points that moved that little, shift by part of
        // a pixel: measured, 99.5% of the ball within 6 levels, 99.9% within 16.
        const MatchStats match = closeMatch(analytic, mesh, ballPixels, 2, view == render::MirrorView::Normals ? 1 : 6);
        EXPECT_GT(match.pixels, 1500) << "the ball is about 50 pixels across";
        EXPECT_GT(match.share(), view == render::MirrorView::Normals ? 0.999 : 0.99);
    }
}

TEST_F(MeshMirrorTest, OnARoundedBoxCorrectedReflectionsBeatTheCentreAgainstTheTracer) {
    // The accuracy suite's near boxes around a rounded box instead of the
    // ball: flat faces reflect near objects far from where the centre puts them.
    Scene scene = accuracyScenes().front().scene;
    const MirrorDesc sphere = scene.mirrors[0];
    scene.mirrors[0] = meshBall(sphere, roundedBox(glm::vec3(1.6f), 0.4f, 16), sphere.center, false);
    FrameRequest request;
    request.size = {320, 240};
    const ReferenceFrame ref = traceReference(scene, request.size.x, request.size.y, 0.0);
    render::Renderer renderer({request.cubeSize}, flatNormalMap(64, 64), scene.mirrors[0]);
    request.reflections = ReflectionMode::Corrected;
    const RgbImage corrected = renderFrame(renderer, scene, request);
    request.reflections = ReflectionMode::Centre;
    const RgbImage centre = renderFrame(renderer, scene, request);
    const auto palette = scenePalette(scene);
    // 2 px of silhouette band, as the sphere's accuracy tests leave.
    const MatchStats c = snappedMatch(corrected, ref.image, ref.ballMask, palette, 2);
    const MatchStats z = snappedMatch(centre, ref.image, ref.ballMask, palette, 2);
    // Measured on llvmpipe: corrected 0.975, centre 0.707 of 9176 pixels.
    // Corrected is held to 0.96, a point under the sphere's 0.97 for the
    // facets (16 steps a face), whose normals the tracer interpolates as the
    // pass does but whose silhouettes are polygons; the centre must stay at
    // least 0.15 behind, half the gap measured, since that gap is what
    // tracing from the surface point buys on a mirror that is not a sphere.
    EXPECT_GT(c.pixels, 5000);
    EXPECT_GE(c.share(), 0.96);
    EXPECT_LT(z.share(), c.share() - 0.15);
}

// Texel -> the surface point, frame and island under its centre, rasterised
// from the mesh's UV triangles on the CPU.
struct SurfaceTexel {
    bool covered = false;
    glm::vec3 position, normal;
    glm::vec4 tangent;
    int island = -1;
};

std::vector<SurfaceTexel> surfaceTexels(const Mesh& mesh, int width, int height, int trianglesPerIsland) {
    std::vector<SurfaceTexel> texels(std::size_t(width) * std::size_t(height));
    for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
        const Vertex* v[3];
        for (int k = 0; k < 3; ++k) v[k] = &mesh.vertices[mesh.indices[3 * t + std::size_t(k)]];
        const glm::vec2 p0 = v[0]->uv * glm::vec2(width, height), p1 = v[1]->uv * glm::vec2(width, height),
                        p2 = v[2]->uv * glm::vec2(width, height);
        const float area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
        const glm::ivec2 lo = glm::floor(glm::min(p0, glm::min(p1, p2))),
                         hi = glm::ceil(glm::max(p0, glm::max(p1, p2)));
        for (int y = std::max(lo.y, 0); y < std::min(hi.y, height); ++y)
            for (int x = std::max(lo.x, 0); x < std::min(hi.x, width); ++x) {
                const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
                const float b1 = ((c.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (c.y - p0.y)) / area;
                const float b2 = ((p1.x - p0.x) * (c.y - p0.y) - (c.x - p0.x) * (p1.y - p0.y)) / area;
                if (b1 < 0.0f || b2 < 0.0f || b1 + b2 > 1.0f) continue;
                const float b0 = 1.0f - b1 - b2;
                SurfaceTexel& s = texels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
                s = {true, b0 * v[0]->position + b1 * v[1]->position + b2 * v[2]->position,
                     b0 * v[0]->normal + b1 * v[1]->normal + b2 * v[2]->normal,
                     b0 * v[0]->tangent + b1 * v[1]->tangent + b2 * v[2]->tangent, int(t) / trianglesPerIsland};
            }
    }
    return texels;
}

// The texel's dented normal in object space, read in the frame
// tangent_frame.glsl builds from the interpolated vertex frame.
glm::vec3 dentedNormal(const NormalMapImage& map, const SurfaceTexel& s, int x, int y) {
    const glm::vec3 n = glm::normalize(s.normal);
    const glm::vec3 t = glm::normalize(glm::vec3(s.tangent) - n * glm::dot(n, glm::vec3(s.tangent)));
    const glm::vec3 b = (s.tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(n, t);
    const glm::vec3 mapped = map.texels[std::size_t(y) * std::size_t(map.width) + std::size_t(x)];
    return glm::normalize(glm::mat3(t, b, n) * mapped);
}

TEST_F(MeshMirrorTest, ACraterOnACurvedMeshAcrossAUvSeamIsOneSymmetricBowl) {
    // A rounded box whose rounding (0.35 m) holds the whole crater (0.15 m):
    // the crater sits on the curved edge between the +X and +Z faces, which
    // are separate islands of the atlas, with generated tangents.
    constexpr int kSteps = 24, kMap = 1024;
    const Mesh box = roundedBox(glm::vec3(1.0f), 0.35f, kSteps);
    Scene scene = demoScene();
    scene.mirrors[0] = meshBall(scene.mirrors[0], box, glm::vec3(0.0f), false);
    render::Renderer renderer({16}, flatNormalMap(kMap, kMap), scene.mirrors[0]);
    const Mesh& mesh = renderer.mirrorBvh(0).mesh();
    const auto hit = pickFromCentre(renderer.mirrorBvh(0), glm::vec3(1.0f, 0.0f, 1.0f), mirrorModel(scene.mirrors[0]));
    ASSERT_TRUE(hit);
    constexpr float kRadius = 0.15f, kDepth = 0.02f;
    render::CraterStamp stamp(renderer.mirrorBvh(0));
    stamp.press(renderer.normalMap(0), craterAt(*hit, kRadius, kDepth, 1.0f));
    const NormalMapImage map = renderer.normalMap(0).download();

    const std::vector<SurfaceTexel> texels = surfaceTexels(mesh, kMap, kMap, 2 * kSteps * kSteps);
    struct Seen {
        glm::vec3 position, normal;
        int island;
    };
    std::vector<Seen> nearSeam;
    int bowl[6] = {};
    for (int y = 0; y < kMap; ++y)
        for (int x = 0; x < kMap; ++x) {
            const SurfaceTexel& s = texels[std::size_t(y) * kMap + std::size_t(x)];
            if (!s.covered) continue;
            const float d = glm::distance(s.position, hit->position);
            if (d > kRadius) continue;
            const glm::vec3 geometric = glm::normalize(s.normal);
            const glm::vec3 n = dentedNormal(map, s, x, y);
            const glm::vec3 lean = n - geometric * glm::dot(n, geometric);
            const glm::vec3 toCentre = hit->position - s.position;
            const glm::vec3 inward = toCentre - geometric * glm::dot(toCentre, geometric);
            // Symmetric: the lean depends on the distance alone, the same
            // whichever island holds the texel. Half floats, chords for
            // surface distances and the facets' curvature: 0.02 of slope, as
            // on the sphere (crater_stamp_gltest).
            const float tilt = glm::length(lean) / glm::dot(n, geometric);
            EXPECT_NEAR(tilt, std::abs(craterSlope(d, kRadius, kDepth)), 0.02f) << x << "," << y;
            if (d > 0.01f && d < 0.08f) {
                EXPECT_GT(glm::dot(lean, inward), 0.0f) << "leans to the centre " << x << "," << y;
            }
            ++bowl[s.island];
            if (std::abs(s.position.x - s.position.z) < 0.01f) nearSeam.push_back({s.position, n, s.island});
        }
    // Faces are islands 0 (+X) and 4 (+Z) in roundedBox's order.
    EXPECT_GT(bowl[0], 1000);
    EXPECT_GT(bowl[4], 1000);
    // Continuous: texels of the two islands that land within 3 mm of each
    // other on the surface (a texel is about 2 mm) have dented normals as
    // close as two such texels of one island have (within 10%, for which
    // pairs the two sets happen to hold): the seam adds nothing. A crater
    // that stopped at the seam would leave its 10-degree slopes between them.
    const auto worstAngleDeg = [&nearSeam](bool acrossSeam, int& pairs) {
        float worst = 0.0f;
        for (const Seen& a : nearSeam)
            for (const Seen& b : nearSeam) {
                if (&a == &b || (a.island != b.island) != acrossSeam) continue;
                if (glm::distance(a.position, b.position) > 0.003f) continue;
                worst = std::max(worst, glm::degrees(std::acos(std::min(1.0f, glm::dot(a.normal, b.normal)))));
                ++pairs;
            }
        return worst;
    };
    int pairs = 0, withinPairs = 0;
    const float across = worstAngleDeg(true, pairs), within = worstAngleDeg(false, withinPairs);
    EXPECT_LE(across, 1.1f * within);
    EXPECT_GT(pairs, 100);
    EXPECT_GT(withinPairs, 100);
}

} // namespace
} // namespace dimple::test
