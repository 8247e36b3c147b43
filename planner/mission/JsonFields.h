#pragma once

#include "geo/GeoPoint.h"
#include "base/Diagnostic.h"

#include <nlohmann/json.hpp>
#include <initializer_list>
#include <optional>
#include <string>

namespace fp {

// Typed access to a parsed JSON document that never throws: every missing, mistyped or non-finite value
// becomes a Diagnostic naming the file, the JSON pointer and the fix, and the caller gets a default back.
class JsonFields {
public:
    using json = nlohmann::json;

    JsonFields(std::string file, Diagnostics& diags) : file_(std::move(file)), diags_(diags) {}

    static std::string child(const std::string& path, const std::string& key) { return path + "/" + key; }
    static std::string child(const std::string& path, size_t index) { return path + "/" + std::to_string(index); }

    // nullptr when absent (reported if required) or not an object/array as asked.
    const json* object(const json& parent, const std::string& path, const char* key, bool required);
    const json* array(const json& parent, const std::string& path, const char* key, bool required);

    double number(const json& parent, const std::string& path, const char* key, double fallback, bool required,
                  const std::string& fix);
    std::optional<double> optionalNumber(const json& parent, const std::string& path, const char* key, const std::string& fix);
    int integer(const json& parent, const std::string& path, const char* key, int fallback, bool required, const std::string& fix);
    bool boolean(const json& parent, const std::string& path, const char* key, bool fallback);
    std::string string(const json& parent, const std::string& path, const char* key, const std::string& fallback, bool required);

    // A [lat, lon] pair of finite degrees (ranges are checked by validation).
    GeoPoint latLonArray(const json& parent, const std::string& path, const char* key, bool required);
    // A 3-vector of finite numbers.
    bool vector3(const json& value, const std::string& path, double out[3]);

    void warnUnknown(const json& obj, const std::string& path, std::initializer_list<const char*> known);
    void warnUnknown(const json& obj, const std::string& path, const std::vector<const char*>& known);

    void error(const std::string& path, const std::string& message, const std::string& fix) { diags_.error(file_, path, message, fix); }
    const std::string& file() const { return file_; }

private:
    const json* find(const json& parent, const std::string& path, const char* key, bool required, const char* what);
    std::string file_;
    Diagnostics& diags_;
};

// The deepest nesting of arrays and objects a file may have (a mission needs 4; a QGroundControl .plan about 6).
constexpr int kMaxJsonDepth = 64;

// Parses JSON text, reporting a syntax error with its line and column, and refusing nesting deeper than
// kMaxJsonDepth.
std::optional<nlohmann::json> parseJsonText(const std::string& text, const std::string& file, Diagnostics& diags);

} // namespace fp
