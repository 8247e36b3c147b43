#include "base/Diagnostic.h"

#include <sstream>

namespace fp {

std::string Diagnostic::toString() const {
    std::ostringstream s;
    s << (file.empty() ? "<input>" : file);
    if (line > 0) s << ":" << line;
    if (!field.empty()) s << ": " << field;
    s << ": " << (isError() ? "error" : "warning") << ": " << message;
    // Messages from other libraries (the JSON parser's) end without a full stop: keep the fix a sentence of its own.
    const bool ended = !message.empty() && (message.back() == '.' || message.back() == '!' || message.back() == '?');
    if (!fix.empty()) s << (ended || message.empty() ? " " : ". ") << "Fix: " << fix;
    return s.str();
}

std::string shortQuote(const std::string& text, size_t maxBytes) {
    if (text.size() <= maxBytes) return text;
    size_t cut = maxBytes > 3 ? maxBytes - 3 : 0;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
    return text.substr(0, cut) + "...";
}

void Diagnostics::error(std::string file, std::string field, std::string message, std::string fix, int line) {
    items.push_back({Diagnostic::Severity::Error, std::move(file), std::move(field), line, std::move(message), std::move(fix)});
}

void Diagnostics::warning(std::string file, std::string field, std::string message, std::string fix, int line) {
    items.push_back({Diagnostic::Severity::Warning, std::move(file), std::move(field), line, std::move(message), std::move(fix)});
}

bool Diagnostics::hasErrors() const { return errorCount() > 0; }

int Diagnostics::errorCount() const {
    int n = 0;
    for (const auto& d : items) n += d.isError() ? 1 : 0;
    return n;
}

std::string Diagnostics::toString() const {
    std::ostringstream s;
    for (int pass = 0; pass < 2; ++pass)
        for (const auto& d : items)
            if (d.isError() == (pass == 0)) s << d.toString() << "\n";
    return s.str();
}

} // namespace fp
