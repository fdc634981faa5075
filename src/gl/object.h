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
    static Object create(std::string_view label) {
        Object o;
        o.id_ = Traits::create();
        detail::countCreated();
        if (!label.empty()) glObjectLabel(Traits::labelKind, o.id_, static_cast<GLsizei>(label.size()), label.data());
        return o;
    }
    // Takes ownership of an id made elsewhere (e.g. glCreateShaderProgram-style calls).
    static Object adopt(GLuint id, std::string_view label) {
        Object o;
        o.id_ = id;
        detail::countCreated();
        if (!label.empty()) glObjectLabel(Traits::labelKind, id, static_cast<GLsizei>(label.size()), label.data());
        return o;
    }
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
    GLuint id_ = 0;
};

struct BufferTraits {
    static constexpr GLenum labelKind = GL_BUFFER;
    static GLuint create() {
        GLuint id;
        glCreateBuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static constexpr GLenum labelKind = GL_VERTEX_ARRAY;
    static GLuint create() {
        GLuint id;
        glCreateVertexArrays(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
    static constexpr GLenum labelKind = GL_FRAMEBUFFER;
    static GLuint create() {
        GLuint id;
        glCreateFramebuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct ProgramTraits {
    static constexpr GLenum labelKind = GL_PROGRAM;
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct SamplerTraits {
    static constexpr GLenum labelKind = GL_SAMPLER;
    static GLuint create() {
        GLuint id;
        glCreateSamplers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteSamplers(1, &id); }
};

using Buffer = Object<BufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Program = Object<ProgramTraits>;
using Sampler = Object<SamplerTraits>;

// Textures need their target at creation, so they get a class of their own.
class Texture {
public:
    Texture() = default;
    static Texture create(GLenum target, std::string_view label);
    ~Texture() { reset(); }
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    Texture(Texture&& other) noexcept : id_(std::exchange(other.id_, 0)), target_(other.target_) {}
    Texture& operator=(Texture&& other) noexcept;

    GLuint id() const { return id_; }
    GLenum target() const { return target_; }
    explicit operator bool() const { return id_ != 0; }
    void reset();

private:
    GLuint id_ = 0;
    GLenum target_ = 0;
};

// Queries likewise.
class Query {
public:
    Query() = default;
    static Query create(GLenum target, std::string_view label);
    ~Query() { reset(); }
    Query(const Query&) = delete;
    Query& operator=(const Query&) = delete;
    Query(Query&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Query& operator=(Query&& other) noexcept;

    GLuint id() const { return id_; }
    void reset();

private:
    GLuint id_ = 0;
};

} // namespace dimple::gl
