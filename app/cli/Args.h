#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fp::cli {

// What one command takes: its options that have a value and its flags (every command also takes --help).
struct CommandOptions {
    std::vector<std::string> values;
    std::vector<std::string> flags;
    bool takes(const std::string& name) const;
};

// A command line: the command, its positional arguments, and "--name value" options; a flag maps to "".
struct Args {
    std::string command;
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    CommandOptions declared;  // what the command takes: asking for anything else is a bug (std::logic_error)

    bool has(const std::string& name) const;
    std::optional<std::string> get(const std::string& name) const;
};

// Parses argv: the command first, then its positional arguments and options in any order. optionsOf(command)
// says what a command takes (nullptr: no such command). Every option the command does not take is refused at
// once, named with the command and what it takes; so is a missing value, or a value given to a flag. nullopt and
// why on error.
std::optional<Args> parseArgs(int argc, char** argv, const std::function<const CommandOptions*(const std::string&)>& optionsOf,
                              std::string* error);

// Whole numbers with a range; says which option is wrong.
std::optional<long long> parseInteger(const std::string& option, const std::string& text, long long min, long long max,
                                      std::string* error);

} // namespace fp::cli
