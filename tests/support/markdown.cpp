#include "support/markdown.h"

#include <fstream>
#include <iterator>

namespace dimple::test {

namespace {

std::vector<std::string_view> lines(std::string_view text) {
    std::vector<std::string_view> out;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        out.push_back(text.substr(0, end));
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    }
    return out;
}

std::string_view trim(std::string_view s) {
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// 0 for a line that is not an ATX heading, else its number of '#'.
std::size_t headingLevel(std::string_view line) {
    const std::size_t hashes = line.find_first_not_of('#');
    if (hashes == 0 || hashes == std::string_view::npos || line[hashes] != ' ') return 0;
    return hashes;
}

} // namespace

std::vector<CodeBlock> codeBlocks(std::string_view markdown) {
    std::vector<CodeBlock> blocks;
    bool inside = false;
    int number = 0;
    std::string section;
    for (std::string_view line : lines(markdown)) {
        ++number;
        if (line.starts_with("```")) {
            inside = !inside;
            if (inside) blocks.push_back({number, std::string(trim(line.substr(3))), {}, section});
        } else if (!inside && headingLevel(line) == 2) {
            section = line.substr(3);
        } else if (inside) {
            blocks.back().text.append(line).append("\n");
        }
    }
    return blocks;
}

std::string section(std::string_view markdown, std::string_view heading) {
    const std::size_t level = headingLevel(heading);
    std::string out;
    bool inside = false, fenced = false;
    for (std::string_view line : lines(markdown)) {
        if (line.starts_with("```")) fenced = !fenced;
        // A '#' line inside a code block is a shell comment, not a heading.
        const std::size_t lineLevel = fenced || line.starts_with("```") ? 0 : headingLevel(line);
        if (inside && lineLevel != 0 && lineLevel <= level) break;
        if (inside) out.append(line).append("\n");
        if (line == heading) inside = true;
    }
    return out;
}

std::vector<std::string> firstCells(std::string_view text) {
    std::vector<std::string> cells;
    for (std::string_view line : lines(text)) {
        if (!line.starts_with("|")) continue;
        const std::string_view cell = trim(line.substr(1, line.find('|', 1) - 1));
        if (cell.find_first_not_of("-: ") == std::string_view::npos) continue;
        cells.emplace_back(cell);
    }
    return cells;
}

void PrintTo(const CodeBlock& block, std::ostream* os) { *os << "README.md:" << block.line; }

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace dimple::test
