// libFuzzer target: a mission file's text through load + validate, and every mission that loads through a
// save/reload round trip, which must give a valid mission and the same text again.
#include "FuzzSupport.h"

#include "mission/MissionJson.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace {

// A DEM named by an absolute or parent path could reach any file of the machine (a FIFO would block the
// fuzzer); such inputs are skipped. Relative names are looked up in an empty folder (the initializer's).
bool namesFileOutside(const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return false;
    for (const char* section : {"terrain", "imagery"}) {
        const auto s = j.find(section);
        if (s == j.end() || !s->is_object()) continue;
        const auto f = s->find("file");
        if (f != s->end() && f->is_string()) {
            const std::string name = f->get<std::string>();
            if (name.find('/') != std::string::npos || name.find("..") != std::string::npos || name.rfind("vsi", 0) == 0) return true;
        }
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    char dir[] = "/tmp/fp-fuzz-mission-XXXXXX";
    if (!::mkdtemp(dir) || ::chdir(dir) != 0) std::abort();
    fp::fuzz::quietGdal();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    if (text.find("\"terrain\"") != std::string::npos || text.find("\"imagery\"") != std::string::npos)
        if (namesFileOutside(text)) return 0;
    const fp::MissionLoad first = fp::loadMissionText(text, "fuzz.json");
    const std::string message = first.errorString();  // every diagnostic formats
    if (message.size() > 200000) std::abort();         // messages quote values shortly (issue 15)
    if (!first.ok) return 0;
    const std::string saved = fp::missionToJsonText(first.mission);
    const fp::MissionLoad again = fp::loadMissionText(saved, "resaved.json");
    if (!again.ok) {
        std::fprintf(stderr, "a valid mission saved does not load again:\n%s\n%s\n", again.errorString().c_str(), saved.c_str());
        std::abort();
    }
    if (fp::missionToJsonText(again.mission) != saved) {
        std::fprintf(stderr, "saving the reloaded mission gives different text:\n%s\n", saved.c_str());
        std::abort();
    }
    return 0;
}
