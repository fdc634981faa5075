#include "cli/command_line.h"
#include "cli/headless.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    using namespace dimple;
    const std::vector<std::string> args(argv + 1, argv + argc);
    auto parsed = cli::parseCommandLine(args);
    if (!parsed) return cli::fail(parsed.error());
    try {
        return std::visit(
            [](const auto& command) -> int {
                using T = std::decay_t<decltype(command)>;
                if constexpr (std::is_same_v<T, cli::HelpText>) {
                    std::fputs(command.text.c_str(), stdout);
                    return 0;
                } else if constexpr (std::is_same_v<T, cli::RenderCommand>) {
                    return cli::runRender(command);
                } else if constexpr (std::is_same_v<T, cli::BenchCommand>) {
                    return cli::runBench(command);
                } else {
                    return cli::runWindow(command);
                }
            },
            *parsed);
    } catch (const std::exception& e) {
        // The program's own failures (a shader the driver rejects, say): not
        // the user's doing, so not status 2.
        std::fprintf(stderr, "dimple: internal error: %s\n", e.what());
        return 1;
    }
}
