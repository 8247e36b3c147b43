#include "Args.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace fp::cli {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }
} // namespace

bool CommandOptions::takes(const std::string& name) const { return name == "help" || contains(values, name) || contains(flags, name); }

bool Args::has(const std::string& name) const {
    // A command reading an option it does not declare would never see it (the parser refuses it): a bug.
    if (!declared.takes(name)) throw std::logic_error(command + " reads --" + name + ", which it does not declare");
    return options.count(name) > 0;
}

std::optional<std::string> Args::get(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    return options.at(name);
}

std::optional<Args> parseArgs(int argc, char** argv, const std::function<const CommandOptions*(const std::string&)>& optionsOf,
                              std::string* error) {
    Args a;
    if (argc < 2) {
        *error = "no command given";
        return std::nullopt;
    }
    a.command = argv[1];
    const CommandOptions* takes = optionsOf(a.command);
    if (!takes) {
        *error = a.command.rfind("--", 0) == 0 ? "give the command first, then its options" : "unknown command \"" + a.command + "\"";
        return std::nullopt;
    }
    a.declared = *takes;
    std::vector<std::string> refused;
    for (int i = 2; i < argc; ++i) {
        std::string s = argv[i];
        if (s.rfind("--", 0) != 0) {
            a.positional.push_back(s);
            continue;
        }
        std::string name = s.substr(2), value;
        const auto eq = name.find('=');
        const bool inlineValue = eq != std::string::npos;
        if (inlineValue) { value = name.substr(eq + 1); name = name.substr(0, eq); }
        if (!takes->takes(name)) {
            // Its value, if it has one, is not known: the next word is read as a positional argument, which
            // does not matter since the command line is refused.
            if (!contains(refused, "--" + name)) refused.push_back("--" + name);
            continue;
        }
        if (contains(takes->values, name)) {
            if (!inlineValue) {
                if (i + 1 >= argc) {
                    *error = "option --" + name + " needs a value";
                    return std::nullopt;
                }
                value = argv[++i];
            }
        } else if (inlineValue) {
            *error = "--" + name + " takes no value";
            return std::nullopt;
        }
        a.options[name] = value;
    }
    if (!refused.empty()) {
        std::string list, its;
        for (const auto& r : refused) list += (list.empty() ? "" : ", ") + r;
        std::vector<std::string> all = takes->values;
        all.insert(all.end(), takes->flags.begin(), takes->flags.end());
        std::sort(all.begin(), all.end());
        for (const auto& o : all) its += (its.empty() ? "" : ", ") + ("--" + o);
        *error = a.command + " does not take " + list + " (" + a.command + "'s options: " + (its.empty() ? "none" : its) + ")";
        return std::nullopt;
    }
    return a;
}

std::optional<long long> parseInteger(const std::string& option, const std::string& text, long long min, long long max,
                                      std::string* error) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v < min || v > max) {
        *error = "--" + option + " takes a whole number from " + std::to_string(min) + " to " + std::to_string(max) + ", not \"" + text + "\"";
        return std::nullopt;
    }
    return v;
}

} // namespace fp::cli
