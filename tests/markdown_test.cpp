// The README tests read blocks, sections and tables through these; a block
// they miss would go untested in silence, so the reading is tested itself.

#include "support/markdown.h"

#include <gtest/gtest.h>

namespace dimple::test {
namespace {

constexpr std::string_view kDoc = "# Title\n"
                                  "\n"
                                  "```sh\n"
                                  "# a comment, not a heading\n"
                                  "echo one\n"
                                  "```\n"
                                  "## Keys\n"
                                  "| Key | Does |\n"
                                  "| --- | --- |\n"
                                  "| Space | crater |\n"
                                  "|  Ctrl+Z  | undo |\n"
                                  "```\n"
                                  "no tag\n"
                                  "```\n"
                                  "### Detail\n"
                                  "under Keys still\n"
                                  "## Next\n"
                                  "```json\n"
                                  "{}";

TEST(Markdown, CodeBlocksKeepTheirTagTextAndFenceLine) {
    const std::vector<CodeBlock> blocks = codeBlocks(kDoc);
    ASSERT_EQ(blocks.size(), 3u);
    EXPECT_EQ(blocks[0].line, 3);
    EXPECT_EQ(blocks[0].language, "sh");
    EXPECT_EQ(blocks[0].text, "# a comment, not a heading\necho one\n");
    EXPECT_EQ(blocks[1].line, 12);
    EXPECT_EQ(blocks[1].language, "");
    EXPECT_EQ(blocks[1].text, "no tag\n");
    EXPECT_EQ(blocks[0].section, "");
    EXPECT_EQ(blocks[1].section, "Keys");
    EXPECT_EQ(blocks[2].section, "Next");
    // An unterminated block still counts, so it cannot hide from the tests.
    EXPECT_EQ(blocks[2].language, "json");
    EXPECT_EQ(blocks[2].text, "{}\n");
}

TEST(Markdown, SectionRunsToTheNextHeadingOfItsLevel) {
    const std::string keys = section(kDoc, "## Keys");
    EXPECT_NE(keys.find("| Space |"), std::string::npos);
    EXPECT_NE(keys.find("under Keys still"), std::string::npos);
    EXPECT_EQ(keys.find("Next"), std::string::npos);
    // The shell comment in the first block does not end the title's section.
    EXPECT_NE(section(kDoc, "# Title").find("echo one"), std::string::npos);
    EXPECT_EQ(section(kDoc, "## Missing"), "");
}

TEST(Markdown, FirstCellsSkipTheSeparatorRow) {
    EXPECT_EQ(firstCells(section(kDoc, "## Keys")), (std::vector<std::string>{"Key", "Space", "Ctrl+Z"}));
}

} // namespace
} // namespace dimple::test
