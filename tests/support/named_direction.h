#pragma once
// A direction from the ball's centre with a name, for tests parameterised
// over places on the ball (the equator, the poles, the seam): the name is
// what ctest and gtest print.

#include <glm/glm.hpp>

#include <ostream>

namespace dimple::test {

struct NamedDirection {
    const char* name;
    glm::vec3 direction;
};

inline void PrintTo(const NamedDirection& d, std::ostream* os) { *os << d.name; }

} // namespace dimple::test
