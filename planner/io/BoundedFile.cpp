#include "io/BoundedFile.h"

#include "io/TextFormat.h"

#include <filesystem>
#include <fstream>

namespace fp {

bool readFileBounded(const std::string& path, size_t maxBytes, std::string& text, std::string* error) {
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return false;
    };
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return fail("no such file.");
    if (!std::filesystem::is_regular_file(status)) return fail("is not a regular file.");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("cannot be read (check its permissions).");
    text.assign(maxBytes + 1, '\0');
    in.read(text.data(), std::streamsize(maxBytes + 1));
    const size_t got = size_t(in.gcount());
    if (got > maxBytes) {
        text.clear();
        return fail(formatText("is larger than %zu bytes, more than such a file holds.", maxBytes));
    }
    text.resize(got);
    return true;
}

} // namespace fp
