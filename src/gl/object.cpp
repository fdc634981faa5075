#include "gl/object.h"

#include <atomic>

namespace dimple::gl {

namespace {
std::atomic<int> live{0};
}

int liveObjectCount() { return live.load(); }

namespace detail {
void countCreated() { ++live; }
void countDeleted() { --live; }
} // namespace detail

Texture Texture::create(GLenum target, std::string_view label) {
    Texture t;
    glCreateTextures(target, 1, &t.id_);
    t.target_ = target;
    detail::countCreated();
    if (!label.empty()) glObjectLabel(GL_TEXTURE, t.id_, static_cast<GLsizei>(label.size()), label.data());
    return t;
}

Texture& Texture::operator=(Texture&& other) noexcept {
    if (this != &other) {
        reset();
        id_ = std::exchange(other.id_, 0);
        target_ = other.target_;
    }
    return *this;
}

void Texture::reset() {
    if (id_ == 0) return;
    glDeleteTextures(1, &id_);
    detail::countDeleted();
    id_ = 0;
}

Query Query::create(GLenum target, std::string_view label) {
    Query q;
    glCreateQueries(target, 1, &q.id_);
    detail::countCreated();
    if (!label.empty()) glObjectLabel(GL_QUERY, q.id_, static_cast<GLsizei>(label.size()), label.data());
    return q;
}

Query& Query::operator=(Query&& other) noexcept {
    if (this != &other) {
        reset();
        id_ = std::exchange(other.id_, 0);
    }
    return *this;
}

void Query::reset() {
    if (id_ == 0) return;
    glDeleteQueries(1, &id_);
    detail::countDeleted();
    id_ = 0;
}

} // namespace dimple::gl
