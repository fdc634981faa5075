#pragma once
// Reading README.md the way the tests that hold it to the program need: its
// fenced code blocks with the line each starts on, a section's text, and the
// first cells of a table's rows.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace dimple::test {

struct CodeBlock {
    int line = 0;         // of the opening fence, counted from 1, as an editor shows it
    std::string language; // the tag after the fence; empty when there is none
    std::string text;     // the lines between the fences, each ending in '\n'
    std::string section;  // the title of the "## " heading above it; empty above the first
};

// How a test names a block in its listing: README.md:LINE.
void PrintTo(const CodeBlock& block, std::ostream* os);

// Every ``` fenced block, in order. A fence left open runs to the end.
std::vector<CodeBlock> codeBlocks(std::string_view markdown);

// The lines under the heading line `heading` ("## Controls"), up to the next
// heading of the same level or above; empty when there is no such heading.
std::string section(std::string_view markdown, std::string_view heading);

// The first cell of every table row in `text`, trimmed, less the header's
// separator row ("| --- |").
std::vector<std::string> firstCells(std::string_view text);

// The whole file as text; empty when it cannot be read.
std::string readText(const std::string& path);

} // namespace dimple::test
