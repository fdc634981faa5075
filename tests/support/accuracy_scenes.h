#pragma once
// Scenes that judge the mirror's reflections against the reference tracer:
// unlit objects (so every pixel is exactly one palette colour), a constant
// sky and a perfect flat mirror, with objects placed where the centre
// approximation goes wrong: within a radius or two of the ball, around it,
// above and below it, walls all round, and views that graze the ball.

#include "scene/scene.h"

#include <ostream>
#include <string>
#include <vector>

namespace dimple::test {

struct AccuracyScene {
    std::string name;
    Scene scene;
    // Objects near enough that the centre approximation visibly misplaces
    // them; false for the control scene whose objects are all far away.
    bool nearObjectsMatter = true;
};

std::vector<AccuracyScene> accuracyScenes();

// Names a data-table row in GoogleTest's messages rather than dumping its bytes.
inline void PrintTo(const AccuracyScene& s, std::ostream* os) { *os << s.name; }

} // namespace dimple::test
