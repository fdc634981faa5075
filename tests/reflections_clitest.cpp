// `dimple bench` measures both reflection modes, so their costs can be
// compared in one run: it takes --reflections and says which mode it ran.

#include "support/child_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace dimple::test {
namespace {

class BenchReflections : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchReflections, ReportsTheModeAndTheMirrorPass) {
    const ProcessResult r =
        runProcess({DIMPLE_BIN, "bench", "--reflections", GetParam(), "--frames", "2", "--size", "64x36"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(out.is_object()) << r.out;
    EXPECT_EQ(out.value("reflections", std::string{}), GetParam());
    ASSERT_TRUE(out.contains("mirror_ms") && out["mirror_ms"].is_number());
    EXPECT_GT(out["mirror_ms"].get<double>(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Modes, BenchReflections, ::testing::Values("centre", "corrected"),
                         [](const auto& info) { return info.param; });

} // namespace
} // namespace dimple::test
