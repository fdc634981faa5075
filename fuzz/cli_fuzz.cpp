// Command lines from arbitrary bytes, split into arguments at NUL or newline:
// every one must come back as a Command or an Error, never a crash.

#include "cli/command_line.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\0' || c == '\n')
            args.emplace_back();
        else
            args.back() += c;
    }
    if (args.back().empty()) args.pop_back();
    (void)dimple::cli::parseCommandLine(args);
    return 0;
}
