#pragma once
// Move-only owners of GL objects. An empty object needs no context (Magnum's
// NoCreate), so members can be declared first and built later. Every live
// object is counted, which is how the leak test proves shutdown frees all.

#include <epoxy/gl.h>

#include <string_view>
#include <utility>

namespace dimple::gl {

// Number of GL objects currently owned by wrappers, across all kinds.
int liveObjectCount();

namespace detail {
void countCreated();
void countDeleted();
} // namespace detail

template <typename Traits> class Object {
public:
    Object() = default;
    static Object create(std::string_view label) { return owning(Traits::create(), label); }
    // Textures and queries are made for a target, which they keep for life.
    static Object create(GLenum target, std::string_view label) { return owning(Traits::create(target), label); }
    ~Object() { reset(); }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

    void reset() {
        if (id_ == 0) return;
        Traits::destroy(id_);
        detail::countDeleted();
        id_ = 0;
    }

private:
    static Object owning(GLuint id, std::string_view label) {
        Object o;
        o.id_ = id;
        detail::countCreated();
        if (!label.empty()) glObjectLabel(Traits::labelKind, id, static_cast<GLsizei>(label.size()), label.data());
        return o;
    }

    GLuint id_ = 0;
};

namespace detail {
// The glCreate* calls make n objects at once; the wrappers own one each.
template <typename Make> GLuint createOne(Make&& make) {
    GLuint id = 0;
    make(&id);
    return id;
}
} // namespace detail

struct BufferTraits {
    static constexpr GLenum labelKind = GL_BUFFER;
    static GLuint create() {
        return detail::createOne([](GLuint* id) { glCreateBuffers(1, id); });
    }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static constexpr GLenum labelKind = GL_VERTEX_ARRAY;
    static GLuint create() {
        return detail::createOne([](GLuint* id) { glCreateVertexArrays(1, id); });
    }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
    static constexpr GLenum labelKind = GL_FRAMEBUFFER;
    static GLuint create() {
        return detail::createOne([](GLuint* id) { glCreateFramebuffers(1, id); });
    }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct ProgramTraits {
    static constexpr GLenum labelKind = GL_PROGRAM;
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct TextureTraits {
    static constexpr GLenum labelKind = GL_TEXTURE;
    static GLuint create(GLenum target) {
        return detail::createOne([=](GLuint* id) { glCreateTextures(target, 1, id); });
    }
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct QueryTraits {
    static constexpr GLenum labelKind = GL_QUERY;
    static GLuint create(GLenum target) {
        return detail::createOne([=](GLuint* id) { glCreateQueries(target, 1, id); });
    }
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

using Buffer = Object<BufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Program = Object<ProgramTraits>;
using Texture = Object<TextureTraits>;
using Query = Object<QueryTraits>;

} // namespace dimple::gl
