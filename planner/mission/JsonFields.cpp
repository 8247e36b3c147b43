#include "mission/JsonFields.h"

#include <algorithm>
#include <cmath>

namespace fp {

namespace {
const char* typeName(const nlohmann::json& v) { return v.type_name(); }
// A value as a message quotes it: bounded (parseJsonText bounds the depth, so dump() cannot recurse far).
std::string quoted(const nlohmann::json& v) { return shortQuote(v.dump()); }
}

const nlohmann::json* JsonFields::find(const json& parent, const std::string& path, const char* key, bool required,
                                       const char* what) {
    if (!parent.is_object()) return nullptr;
    auto it = parent.find(key);
    if (it == parent.end()) {
        if (required) error(child(path, key), std::string("missing ") + what + ".", std::string("add \"") + key + "\".");
        return nullptr;
    }
    return &*it;
}

const nlohmann::json* JsonFields::object(const json& parent, const std::string& path, const char* key, bool required) {
    const json* v = find(parent, path, key, required, "object");
    if (v && !v->is_object()) {
        error(child(path, key), std::string("expected an object, found ") + typeName(*v) + ".", "write it as { ... }.");
        return nullptr;
    }
    return v;
}

const nlohmann::json* JsonFields::array(const json& parent, const std::string& path, const char* key, bool required) {
    const json* v = find(parent, path, key, required, "array");
    if (v && !v->is_array()) {
        error(child(path, key), std::string("expected an array, found ") + typeName(*v) + ".", "write it as [ ... ].");
        return nullptr;
    }
    return v;
}

double JsonFields::number(const json& parent, const std::string& path, const char* key, double fallback, bool required,
                          const std::string& fix) {
    const json* v = find(parent, path, key, required, "number");
    if (!v) return fallback;
    if (!v->is_number()) {
        error(child(path, key), std::string("expected a number, found ") + typeName(*v) + ".", fix);
        return fallback;
    }
    const double d = v->get<double>();
    if (!std::isfinite(d)) {
        error(child(path, key), "the number is not finite.", fix);
        return fallback;
    }
    return d;
}

std::optional<double> JsonFields::optionalNumber(const json& parent, const std::string& path, const char* key,
                                                 const std::string& fix) {
    const json* v = find(parent, path, key, false, "number");
    if (!v || v->is_null()) return std::nullopt;
    return number(parent, path, key, 0.0, true, fix);
}

int JsonFields::integer(const json& parent, const std::string& path, const char* key, int fallback, bool required,
                        const std::string& fix) {
    const json* v = find(parent, path, key, required, "integer");
    if (!v) return fallback;
    if (!v->is_number_integer() && !(v->is_number_float() && std::floor(v->get<double>()) == v->get<double>())) {
        error(child(path, key), std::string("expected a whole number, found ") + (v->is_number() ? quoted(*v) : typeName(*v)) + ".", fix);
        return fallback;
    }
    const double d = v->get<double>();
    if (d < -2e9 || d > 2e9) {
        error(child(path, key), "the number " + quoted(*v) + " is out of range.", fix);
        return fallback;
    }
    return static_cast<int>(d);
}

bool JsonFields::boolean(const json& parent, const std::string& path, const char* key, bool fallback) {
    const json* v = find(parent, path, key, false, "boolean");
    if (!v) return fallback;
    if (!v->is_boolean()) {
        error(child(path, key), std::string("expected true or false, found ") + typeName(*v) + ".", "write true or false.");
        return fallback;
    }
    return v->get<bool>();
}

std::string JsonFields::string(const json& parent, const std::string& path, const char* key, const std::string& fallback,
                               bool required) {
    const json* v = find(parent, path, key, required, "string");
    if (!v) return fallback;
    if (!v->is_string()) {
        error(child(path, key), std::string("expected a string, found ") + typeName(*v) + ".", "write it in double quotes.");
        return fallback;
    }
    return v->get<std::string>();
}

GeoPoint JsonFields::latLonArray(const json& parent, const std::string& path, const char* key, bool required) {
    const json* v = find(parent, path, key, required, "[latitude, longitude] pair");
    const std::string p = child(path, key);
    if (!v) return {};
    if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number()) {
        error(p, "expected [latitude, longitude] in degrees, found " + quoted(*v) + ".", "write two numbers, e.g. [12.2331, 109.1145].");
        return {};
    }
    const double lat = (*v)[0].get<double>(), lon = (*v)[1].get<double>();
    if (!std::isfinite(lat) || !std::isfinite(lon)) {
        error(p, "latitude or longitude is not finite.", "write finite degrees.");
        return {};
    }
    return {lat, lon};
}

bool JsonFields::vector3(const json& value, const std::string& path, double out[3]) {
    if (!value.is_array() || value.size() != 3) {
        error(path, "expected [right, forward, up] metres, found " + quoted(value) + ".", "write three numbers, e.g. [0, 2, 0].");
        return false;
    }
    for (int i = 0; i < 3; ++i) {
        if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
            error(child(path, size_t(i)), "expected a finite number, found " + quoted(value[i]) + ".", "write metres as a number.");
            return false;
        }
        out[i] = value[i].get<double>();
    }
    return true;
}

void JsonFields::warnUnknown(const json& obj, const std::string& path, std::initializer_list<const char*> known) {
    warnUnknown(obj, path, std::vector<const char*>(known));
}

void JsonFields::warnUnknown(const json& obj, const std::string& path, const std::vector<const char*>& known) {
    if (!obj.is_object()) return;
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok) diags_.warning(file_, child(path, shortQuote(it.key())), "unknown field \"" + shortQuote(it.key()) + "\" is ignored.",
                                "check its spelling against docs/mission-format.md, or remove it.");
    }
}

namespace {
// Where arrays and objects first nest deeper than kMaxJsonDepth (0: nowhere). Scanned before parsing because a
// value nested 100,000 deep parses (nlohmann's parser keeps its own stack) but overflows the call stack of
// anything that walks it recursively (dump(), comparisons). Strings are skipped, brackets in them do not count.
size_t tooDeepAt(const std::string& text) {
    int depth = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) return i + 1;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return 0;
}
} // namespace

std::optional<nlohmann::json> parseJsonText(const std::string& text, const std::string& file, Diagnostics& diags) {
    if (const size_t at = tooDeepAt(text)) {
        const int line = 1 + int(std::count(text.begin(), text.begin() + long(at - 1), '\n'));
        diags.error(file, "", "arrays and objects nest more than " + std::to_string(kMaxJsonDepth) + " deep at line " +
                                  std::to_string(line) + "; no field of this format nests more than a few levels.",
                    "check the brackets there: a value was pasted or generated inside itself.", line);
        return std::nullopt;
    }
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // Turn the byte offset into a line and column, which is what an editor shows.
        const size_t at = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        int line = 1, col = 1;
        for (size_t i = 0; i < at; ++i) {
            if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
        }
        std::string what = e.what();
        const auto pos = what.find("syntax error");
        diags.error(file, "", "not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " +
                                  shortQuote(pos == std::string::npos ? what : what.substr(pos), 200),
                    "correct the JSON syntax there (a missing comma, quote or bracket is the usual cause).", line);
        return std::nullopt;
    } catch (const nlohmann::json::exception& e) {
        // Out-of-range numbers (1e400) carry no position: find the offending token to name its line.
        std::string what = e.what();
        int line = 0;
        const auto q1 = what.find('\''), q2 = what.rfind('\'');
        if (q1 != std::string::npos && q2 > q1) {
            const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
            if (at != std::string::npos) line = 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
        }
        diags.error(file, "", std::string("a value cannot be read") + (line ? " at line " + std::to_string(line) : "") + ": " + shortQuote(what, 200),
                    "write numbers within the range of a double (about 1e308), without NaN or Infinity.", line);
        return std::nullopt;
    }
}

} // namespace fp
