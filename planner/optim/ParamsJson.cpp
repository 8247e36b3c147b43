#include "optim/ParamsJson.h"

#include "base/Diagnostic.h"

#include <nlohmann/json.hpp>
#include <cmath>

namespace fp {

bool wholeNumber(double v) { return std::isfinite(v) && std::floor(v) == v; }

bool readParams(const std::string& text, const std::vector<NumberParam>& numbers, const std::vector<ChoiceParam>& choices,
                const std::string& algorithm, std::string* error, std::string* preset) {
    auto fail = [&](const std::string& m) {
        if (error) *error = m;
        return false;
    };
    const nlohmann::json j = nlohmann::json::parse(text.empty() ? "{}" : text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return fail(algorithm + " parameters must be a JSON object");
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& k = it.key();
        if (k == "preset" && preset) {
            if (!it->is_string()) return fail("preset must be a string (got " + shortQuote(it->dump()) + ")");
            *preset = it->get<std::string>();
            continue;
        }
        bool known = false;
        for (const auto& n : numbers)
            if (k == n.key) {
                known = true;
                if (!it->is_number()) return fail(shortQuote(k) + " must be a number (got " + shortQuote(it->dump()) + ")");
                *n.field = it->get<double>();
            }
        for (const auto& c : choices)
            if (k == c.key) {
                known = true;
                int found = -1;
                for (size_t i = 0; i < c.names.size(); ++i)
                    if (it->is_string() && *it == c.names[i]) found = int(i);
                if (found < 0) {
                    std::string list;
                    for (const char* n : c.names) list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
                    return fail(shortQuote(k) + " must be one of " + list + " (got " + shortQuote(it->dump()) + ")");
                }
                *c.field = found;
            }
        if (!known) {
            // Name what it does know, so a typo is fixed without the documentation at hand.
            std::string list;
            for (const auto& n : numbers) list += (list.empty() ? "" : ", ") + std::string(n.key);
            for (const auto& c : choices) list += (list.empty() ? "" : ", ") + std::string(c.key);
            if (preset) list += (list.empty() ? "" : ", ") + std::string("preset");
            return fail("unknown " + algorithm + " parameter \"" + shortQuote(k) + "\"" +
                        (list.empty() ? std::string(" (it takes none)") : " (known: " + list + ")"));
        }
    }
    return true;
}

} // namespace fp
