#include "gl/program.h"

#include "gl/shader_sources.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace dimple::gl {

namespace {

GLenum stageOf(std::string_view file) {
    if (file.ends_with(".vert")) return GL_VERTEX_SHADER;
    if (file.ends_with(".frag")) return GL_FRAGMENT_SHADER;
    if (file.ends_with(".geom")) return GL_GEOMETRY_SHADER;
    if (file.ends_with(".comp")) return GL_COMPUTE_SHADER;
    throw std::logic_error(fmt::format("{}: not a shader stage file", file));
}

std::string_view sourceOf(std::string_view file) {
    for (const ShaderSource& s : embeddedShaders())
        if (s.name == file) return s.text;
    throw std::logic_error(fmt::format("{}: no such embedded shader", file));
}

std::string legend() {
    std::string text = "source numbers:";
    const auto& names = shaderFileNames();
    for (std::size_t i = 0; i < names.size(); ++i) text += fmt::format(" {}={}", i, names[i]);
    return text;
}

std::string infoLog(GLuint id, bool isProgram) {
    GLint length = 0;
    isProgram ? glGetProgramiv(id, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    isProgram ? glGetProgramInfoLog(id, length, nullptr, log.data())
              : glGetShaderInfoLog(id, length, nullptr, log.data());
    return log.c_str();
}

} // namespace

Program linkProgram(std::string_view label, std::initializer_list<std::string_view> stageFiles) {
    Program program = Program::create(label);
    std::vector<GLuint> shaders;
    auto cleanup = [&shaders] {
        for (GLuint s : shaders) glDeleteShader(s);
    };
    for (std::string_view file : stageFiles) {
        const GLuint shader = glCreateShader(stageOf(file));
        shaders.push_back(shader);
        const std::string_view text = sourceOf(file);
        const GLchar* ptr = text.data();
        const auto len = static_cast<GLint>(text.size());
        glShaderSource(shader, 1, &ptr, &len);
        glCompileShader(shader);
        GLint ok = GL_FALSE;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            const std::string log = infoLog(shader, false);
            cleanup();
            throw std::runtime_error(fmt::format("{}: shader does not compile ({}):\n{}", file, legend(), log));
        }
        glAttachShader(program.id(), shader);
    }
    glLinkProgram(program.id());
    cleanup();
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok)
        throw std::runtime_error(fmt::format("{}: program does not link:\n{}", label, infoLog(program.id(), true)));
    return program;
}

} // namespace dimple::gl
