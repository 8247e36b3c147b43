#pragma once

#include <string>
#include <vector>

namespace fp {

// One problem found in an input: where (file, JSON path or line), what is wrong, and what would fix it.
struct Diagnostic {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string file;
    std::string field;   // a JSON pointer such as /obstacles/3/radius_m, or empty
    int line = 0;        // 1-based, 0 when unknown
    std::string message;
    std::string fix;

    bool isError() const { return severity == Severity::Error; }
    std::string toString() const;
};

// A value from the input as a message may quote it: at most maxBytes of it (cut on a UTF-8 character boundary,
// "..." marking the cut), so a 20 KB value does not become a 20 KB message.
std::string shortQuote(const std::string& text, size_t maxBytes = 60);

struct Diagnostics {
    std::vector<Diagnostic> items;

    void error(std::string file, std::string field, std::string message, std::string fix, int line = 0);
    void warning(std::string file, std::string field, std::string message, std::string fix = {}, int line = 0);
    bool hasErrors() const;
    int errorCount() const;
    std::string toString() const;  // one line per item, errors first
};

} // namespace fp
