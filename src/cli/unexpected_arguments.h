#pragma once
// What an argument the parser could not place was meant to be: an option of
// another command, a misspelt option or a misspelt command. Everything here
// is read from the commands' parsers, so a new option is known without a word.

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace dimple::cli {

// The commands' parsers, the window's (the top level, which holds the others) first.
using Commands = std::span<const CLI::App* const>;

// The usage error for arguments `active` left over, in the order given;
// `firstArgument` is what the command line started with.
std::string explainUnexpected(Commands commands, const CLI::App& active, const std::vector<std::string>& extras,
                              const std::string& firstArgument);

// A window option given before the command that runs instead, which would be
// dropped unseen: the usage error for the first one, if any.
std::optional<std::string> optionBeforeCommand(Commands commands, const CLI::App& active);

} // namespace dimple::cli
