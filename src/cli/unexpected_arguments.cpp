#include "cli/unexpected_arguments.h"

#include "core/spelling.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <string_view>

namespace dimple::cli {

namespace {

std::string commandName(const CLI::App& command) {
    return command.get_parent() == nullptr ? "the window" : command.get_name();
}

// "the window", "the window and bench", "the window, render and bench".
std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    return out;
}

std::vector<std::string> ownersOf(Commands commands, const std::string& option) {
    std::vector<std::string> owners;
    for (const CLI::App* command : commands)
        if (command->get_option_no_throw(option)) owners.push_back(commandName(*command));
    return owners;
}

std::string wrongCommand(Commands commands, const std::string& option, const CLI::App& active) {
    return fmt::format("{} is an option of {}, not {}", option, joined(ownersOf(commands, option)),
                       commandName(active));
}

std::vector<std::string> optionNames(const CLI::App& command) {
    std::vector<std::string> names;
    for (const CLI::Option* option : command.get_options())
        for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    return names;
}

std::optional<std::string> nearest(const std::string& typed, const std::vector<std::string>& names) {
    const std::vector<std::string_view> views(names.begin(), names.end());
    const auto near = closestMatch(typed, views);
    return near ? std::optional<std::string>(*near) : std::nullopt;
}

} // namespace

std::string explainUnexpected(Commands commands, const CLI::App& active, const std::vector<std::string>& extras,
                              const std::string& firstArgument) {
    std::vector<std::string> commandNames;
    for (const CLI::App* command : commands.subspan(1)) commandNames.push_back(command->get_name());
    const std::vector<std::string> options = optionNames(active);

    std::vector<std::pair<std::string, std::string>> guesses; // what was typed, what it is near
    // A misspelt command comes first: the options after it were meant for it.
    if (extras.front() == firstArgument && !firstArgument.starts_with('-'))
        if (const auto near = nearest(firstArgument, commandNames)) guesses.emplace_back(firstArgument, *near);
    for (const std::string& arg : extras) {
        if (!arg.starts_with("--")) continue;
        const std::string name = arg.substr(0, arg.find('='));
        if (guesses.empty() && !ownersOf(commands, name).empty() && !active.get_option_no_throw(name))
            return wrongCommand(commands, name, active);
        if (const auto near = nearest(name, options)) guesses.emplace_back(name, *near);
    }
    std::string given;
    for (const std::string& a : extras) given += (given.empty() ? "" : " ") + a;
    if (guesses.empty()) return "not expected: " + given + " (an unknown option, or a value no option takes)";
    std::string meant;
    for (const auto& [typed, near] : guesses)
        meant += (meant.empty() ? "" : ", ") + (guesses.size() == 1 ? near : fmt::format("{} for {}", near, typed));
    return fmt::format("not expected: {} (did you mean {}?)", given, meant);
}

std::optional<std::string> optionBeforeCommand(Commands commands, const CLI::App& active) {
    const CLI::App& window = *commands.front();
    if (&active == &window) return std::nullopt;
    for (const CLI::Option* option : window.get_options()) {
        if (option->count() == 0 || option->get_lnames().empty()) continue;
        const std::string name = "--" + option->get_lnames().front();
        if (active.get_option_no_throw(name))
            return fmt::format("{} goes after {}: before it, it is the window's", name, commandName(active));
        return wrongCommand(commands, name, active);
    }
    return std::nullopt;
}

} // namespace dimple::cli
