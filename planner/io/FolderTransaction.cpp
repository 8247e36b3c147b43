#include "io/FolderTransaction.h"

#include "io/BoundedFile.h"
#include "io/Sha256.h"
#include "io/TextFormat.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>  // renameat2
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fp {

namespace fs = std::filesystem;

constexpr size_t kMaxExpectedFileBytes = size_t(1) << 30;

namespace {

std::string sysError(const std::string& what) { return what + ": " + std::strerror(errno); }

bool syncPath(const fs::path& p, int flags) {
    const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
    if (fd < 0) return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

// A new file in the private staging folder: written whole and flushed before it can be swapped in.
bool writeSynced(const fs::path& p, const std::string& contents, std::string* error) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) return (*error = sysError(p.string() + ": cannot create")), false;
    size_t done = 0;
    while (done < contents.size()) {
        const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            *error = sysError(p.string() + ": cannot write");
            ::close(fd);
            return false;
        }
        done += size_t(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) return (*error = sysError(p.string() + ": cannot flush to disk")), false;
    return true;
}

// One line per file: its name, size in bytes and SHA-256, so a reader can check that the folder holds these files.
std::string manifestLine(const std::string& name, const std::string& contents) {
    return name + "\t" + std::to_string(contents.size()) + "\t" + sha256Hex(contents) + "\n";
}

std::string manifestText(const FolderChange& c, const std::vector<std::string>& keptLines) {
    std::ostringstream s;
    s << "# The files the last change wrote to this folder, with their sizes in bytes and SHA-256; written with them, as\n"
         "# one change (formation-planner, docs/reliability.md). Files not listed were there before.\n";
    for (const auto& l : keptLines) s << l << "\n";
    for (const auto& [name, contents] : c.write) s << manifestLine(name, contents);
    return s.str();
}

int exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
    return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE);
#else
    errno = ENOSYS;
    return -1;
#endif
}

// The fallback's own files in the folder: ".<name>.fp-new-XXXXXX" (a new file, flushed, not yet renamed in) and
// ".<name>.fp-old-XXXXXX" (a hard link to the file it replaced, until the change is whole).
bool isFallbackTemporary(const std::string& n) {
    if (n.size() < 1 + 8 + 6 || n[0] != '.') return false;
    const std::string tag = n.substr(n.size() - 14, 8);
    return tag == ".fp-new-" || tag == ".fp-old-";
}

bool validName(const std::string& n) {
    return !n.empty() && n != "." && n != ".." && n.find('/') == std::string::npos && n.find('\0') == std::string::npos &&
           n != kFolderManifest && n != kFolderJournal;
}


// A free name ".<file><tag>XXXXXX" beside `target`, not created.
bool freeNameBeside(const fs::path& target, const std::string& tag, fs::path* out) {
    static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    std::error_code ec;
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string suffix;
        for (int i = 0; i < 6; ++i) suffix += kChars[std::rand() % 62];
        const fs::path p = target.parent_path() / ("." + target.filename().string() + tag + suffix);
        if (!fs::exists(fs::symlink_status(p, ec))) {
            *out = p;
            return true;
        }
    }
    errno = EEXIST;
    return false;
}

// The earlier version of a file, kept at `to` until the change is whole: a hard link, else (a file system without
// them) a flushed copy.
bool keepCopy(const fs::path& from, const fs::path& to) {
    if (::link(from.c_str(), to.c_str()) == 0) return true;
    std::error_code ec;
    if (fs::is_symlink(from, ec)) {
        fs::copy_symlink(from, to, ec);
        return !ec;
    }
    fs::copy_file(from, to, ec);
    return !ec && syncPath(to, O_RDONLY);
}

// The fault tests' instants (tests/kill_plan_folder.py): with FP_TEST_STOP_IN_FOLDER_CHANGE=N the process stops
// itself (SIGSTOP) at the N-th step of a file-by-file change, for the test to kill it exactly there.
void testStopPoint() {
    static long count = 0;  // counts only while the variable is set (a test's forked child sets it)
    const char* at = std::getenv("FP_TEST_STOP_IN_FOLDER_CHANGE");
    if (at && ++count == std::atol(at)) ::raise(SIGSTOP);
}

// One change of a folder at a time, readers' recoveries included: an advisory lock on the folder itself, waited
// for up to 10 s (a change takes milliseconds), released when the process ends however it ends.
struct FolderLock {
    int fd = -1;
    bool take(const fs::path& dir) {
        fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0) return false;
        for (int i = 0; i < 1000; ++i) {
            if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
            if (errno != EWOULDBLOCK && errno != EINTR) break;
            ::usleep(10000);
        }
        ::close(fd);
        fd = -1;
        return false;
    }
    ~FolderLock() {
        if (fd >= 0) ::close(fd);
    }
};

// The folder a caller names, as every change and reader of it must see it: absolute, without a trailing '/', and
// the folder a symbolic link points to (swapped, keeping the link).
fs::path folderPath(const std::string& dirIn) {
    std::error_code ec;
    fs::path dir = fs::absolute(dirIn.empty() ? "." : dirIn, ec).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    if (fs::is_symlink(dir, ec)) dir = fs::canonical(dir, ec);
    return dir;
}

bool isAlnum6(const std::string& s) {
    return s.size() == 6 && std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

// An interrupted file-by-file change (the journal is there): every file it names goes back to its earlier
// version (or away, where there was none), then the journal and the earlier versions' holding folder go.
// Idempotent: a kill during the roll-back leaves the journal, and the next roll-back finishes it.
FolderRecovery rollBack(const fs::path& dir) {
    FolderRecovery r;
    const fs::path journalPath = dir / kFolderJournal;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(journalPath, ec))) return r;
    r.found = true;
    const std::string where = dir.string() + ": a change of this folder was interrupted (" + kFolderJournal + " is there)";
    std::string text, why;
    if (fs::is_symlink(journalPath, ec) || !readFileBounded(journalPath.string(), 1 << 20, text, &why)) {
        r.ok = false;
        r.message = where + ", and the journal cannot be read (" + (why.empty() ? "it is a link" : why) +
                    "); the folder may hold a mix of two plans. Fix: plan again into an empty folder";
        return r;
    }
    const std::string stagePrefix = "../." + dir.filename().string() + ".fp-stage-";
    struct Entry {
        std::string name, old;
    };
    std::vector<Entry> entries;
    std::set<std::string> holdings;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        const std::string name = line.substr(0, tab), old = tab == std::string::npos ? "" : line.substr(tab + 1);
        const bool nameOk = validName(name) || name == kFolderManifest;
        const std::string beside = "." + name + ".fp-old-";
        const bool oldBeside = old.size() == beside.size() + 6 && old.rfind(beside, 0) == 0 && isAlnum6(old.substr(beside.size()));
        const std::string tail = "/old/" + name;
        const bool oldHeld = old.size() == stagePrefix.size() + 6 + tail.size() && old.rfind(stagePrefix, 0) == 0 &&
                             isAlnum6(old.substr(stagePrefix.size(), 6)) && old.compare(stagePrefix.size() + 6, std::string::npos, tail) == 0;
        if (!nameOk || !(old == "-" || oldBeside || oldHeld)) {
            r.ok = false;
            r.message = where + ", and its line " + std::to_string(lineNo) +
                        " names no file of a change; nothing was put back: the folder may hold a mix of two plans. Fix: plan again into an empty folder";
            return r;
        }
        if (oldHeld) holdings.insert(old.substr(3, stagePrefix.size() - 3 + 6));
        entries.push_back({name, old});
    }
    int restored = 0;
    for (const Entry& e : entries) {
        const fs::path target = dir / e.name;
        if (e.old == "-") {
            if (::unlink(target.c_str()) == 0) ++restored;
            else if (errno != ENOENT) {
                r.ok = false;
                r.message = where + ": " + sysError(target.string() + ": cannot be removed");
                return r;
            }
            continue;
        }
        const fs::path old = (dir / e.old).lexically_normal();
        if (!fs::exists(fs::symlink_status(old, ec))) continue;  // put back already (a roll-back that was itself interrupted)
        if (::rename(old.c_str(), target.c_str()) != 0) {
            r.ok = false;
            r.message = where + ": " + sysError(target.string() + ": cannot be put back");
            return r;
        }
        ++restored;
    }
    if (!syncPath(dir, O_RDONLY | O_DIRECTORY) || ::unlink(journalPath.c_str()) != 0) {
        r.ok = false;
        r.message = where + ": " + sysError(journalPath.string() + ": cannot be removed after the earlier files were put back");
        return r;
    }
    syncPath(dir, O_RDONLY | O_DIRECTORY);
    for (const auto& h : holdings) fs::remove_all(dir.parent_path() / h, ec);
    r.message = where + ": the earlier files were put back (" + std::to_string(restored) + " of the change's " +
                std::to_string(entries.size()) + "), so the folder holds the earlier plan whole, as it was before that change";
    return r;
}
// One file of a journaled change: its target, the new file to rename over it (empty: the change removes it), and
// where its earlier version is kept until the change is whole (empty: it had none).
struct Step {
    fs::path target, fresh, old;
};

// The journaled part of a file-by-file change (commitFolder's fallback, replaceFilesTogether): the earlier version
// of every target kept (in holding/old, else beside it in the folder), the journal written atomically, every new
// file renamed in or removed target unlinked, and the journal removed last. On failure *journaled says whether
// the journal is in place (roll back with rollBack); the caller undoes the rest.
bool journaledReplace(const fs::path& dir, std::vector<Step>& steps, const fs::path& holding, bool* journaled, std::string* error) {
    std::error_code ec;
    auto fail = [&](const std::string& why) {
        *error = why;
        return false;
    };
    // The earlier version of every file the change touches, kept until the change is whole.
    std::ostringstream journal;
    journal << "# formation-planner: a change of this folder began and did not finish. Each line: a file of the change\n"
               "# and where its earlier version waits (\"-\": it had none). The next change or read of the folder puts\n"
               "# the earlier files back and deletes this journal (docs/reliability.md).\n";
    for (Step& st : steps) {
        if (fs::exists(fs::symlink_status(st.target, ec))) {
            bool kept = false;
            if (!holding.empty()) {
                st.old = holding / "old" / st.target.filename();
                kept = keepCopy(st.target, st.old);
            } else if (freeNameBeside(st.target, ".fp-old-", &st.old)) {
                kept = keepCopy(st.target, st.old);
            }
            if (!kept) {
                st.old.clear();
                return fail(sysError(st.target.string() + ": cannot keep the earlier file until the change is whole"));
            }
        }
        const std::string oldRel = st.old.empty() ? "-" : !holding.empty() ? "../" + holding.filename().string() + "/old/" + st.target.filename().string()
                                                                         : st.old.filename().string();
        journal << st.target.filename().string() << "\t" << oldRel << "\n";
    }
    if (!holding.empty() && !syncPath(holding / "old", O_RDONLY | O_DIRECTORY)) return fail(sysError(holding.string() + ": cannot flush to disk"));
    {
        fs::path tmp;
        if (!holding.empty()) tmp = holding / kFolderJournal;
        else if (!freeNameBeside(dir / kFolderJournal, ".fp-new-", &tmp)) return fail(sysError(dir.string() + ": cannot create the journal"));
        if (!writeSynced(tmp, journal.str(), error)) {
            ::unlink(tmp.c_str());
            return false;
        }
        if (::rename(tmp.c_str(), (dir / kFolderJournal).c_str()) != 0) {
            ::unlink(tmp.c_str());
            return fail(sysError((dir / kFolderJournal).string() + ": cannot write the journal"));
        }
        *journaled = true;
        if (!syncPath(dir, O_RDONLY | O_DIRECTORY)) return fail(sysError(dir.string() + ": cannot flush to disk"));
    }
    testStopPoint();
    for (Step& st : steps) {
        if (st.fresh.empty()) {
            if (::unlink(st.target.c_str()) != 0 && errno != ENOENT) return fail(sysError(st.target.string() + ": cannot remove"));
        } else {
            if (::rename(st.fresh.c_str(), st.target.c_str()) != 0) return fail(sysError(st.target.string() + ": cannot put the new file in place"));
            st.fresh.clear();
        }
        testStopPoint();
    }
    if (!syncPath(dir, O_RDONLY | O_DIRECTORY)) return fail(sysError(dir.string() + ": cannot flush to disk"));
    // Whole: the journal goes last; the earlier files' links with it.
    if (::unlink((dir / kFolderJournal).c_str()) != 0) return fail(sysError((dir / kFolderJournal).string() + ": cannot remove the journal"));
    *journaled = false;
    syncPath(dir, O_RDONLY | O_DIRECTORY);
    return true;
}

} // namespace

FolderRecovery recoverFolder(const std::string& dirIn) {
    std::error_code ec;
    const fs::path dir = folderPath(dirIn);
    bool temporaries = false;
    for (const auto& e : fs::directory_iterator(dir, ec)) temporaries = temporaries || isFallbackTemporary(e.path().filename().string());
    if (!temporaries && !fs::exists(fs::symlink_status(dir / kFolderJournal, ec))) return {};
    FolderLock lock;
    if (!lock.take(dir)) {
        FolderRecovery r;
        r.found = true;
        r.ok = false;
        r.message = dir.string() + ": a change of this folder is under way in another process (it stayed locked for 10 s). Fix: wait for it, then try again";
        return r;
    }
    FolderRecovery r = rollBack(dir);
    if (r.ok)  // the journal's own temporary and the new files a kill left in the folder (a mount point's fallback)
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (isFallbackTemporary(e.path().filename().string()) && e.is_regular_file(ec) && !e.is_symlink(ec)) fs::remove(e.path(), ec);
    return r;
}

bool replaceFilesTogether(const std::string& dirIn, const std::vector<std::pair<std::string, std::string>>& files, std::string* error) {
    const fs::path dir = folderPath(dirIn);
    FolderLock lock;
    if (!lock.take(dir)) {
        *error = dir.string() + ": another change of the folder is under way (it stayed locked for 10 s); nothing was changed";
        return false;
    }
    const FolderRecovery back = rollBack(dir);
    if (!back.ok) {
        *error = back.message + "; nothing was changed";
        return false;
    }
    std::vector<Step> steps;
    for (const auto& [fresh, name] : files) {
        if (!validName(name)) {
            *error = dir.string() + ": \"" + name + "\" is no plain file name; nothing was changed";
            return false;
        }
        steps.push_back({dir / name, fresh, {}});
    }
    bool journaled = false;
    std::string why;
    const bool ok = journaledReplace(dir, steps, {}, &journaled, &why);
    const FolderRecovery undone = ok || !journaled ? FolderRecovery{} : rollBack(dir);
    if (undone.ok)
        for (const Step& st : steps)
            if (!st.old.empty()) ::unlink(st.old.c_str());
    if (!ok)
        *error = why + (undone.ok ? "; nothing was changed in " + dir.string() : "; the earlier files could not all be put back (" + undone.message + ")");
    return ok;
}

std::vector<std::string> folderManifestFiles(const std::string& dir) {
    std::vector<std::string> names;
    std::ifstream in(fs::path(dir) / kFolderManifest);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const std::string name = line.substr(0, line.find('\t'));
        if (validName(name)) names.push_back(name);
    }
    return names;
}

FolderCommit commitFolder(const std::string& dirIn, const FolderChange& change) {
    FolderCommit r;
    std::error_code ec;
    std::set<std::string> writeNames;
    for (const auto& [name, contents] : change.write) {
        if (!validName(name) || !writeNames.insert(name).second) {
            r.error = dirIn + ": the change names \"" + name + "\" twice or as no plain file name; nothing was changed";
            return r;
        }
    }
    const fs::path dir = folderPath(dirIn);
    const bool exists = fs::exists(dir, ec);
    if (exists && !fs::is_directory(dir, ec)) {
        r.error = dir.string() + ": is not a folder; nothing was changed";
        return r;
    }
    const fs::path parent = dir.parent_path();
    const std::string base = dir.filename().string();
    const std::string stagePrefix = "." + base + ".fp-stage-";
    fs::create_directories(parent, ec);
    if (ec) {
        r.error = parent.string() + ": cannot create the folder: " + ec.message();
        return r;
    }
    struct stat st {};
    mode_t mode = 0755;
    if (exists) {
        if (::stat(dir.c_str(), &st) != 0) {
            r.error = sysError(dir.string() + ": cannot be read") + "; nothing was changed";
            return r;
        }
        mode = st.st_mode & 07777;
        // Its owner made it read-only: respect that even where the permission bits would not stop us (root).
        if ((mode & S_IWUSR) == 0 || ::access(dir.c_str(), W_OK) != 0) {
            r.error = dir.string() + ": the folder is read-only (mode " + formatText("%04o", unsigned(mode)) +
                      "); nothing was written or removed";
            return r;
        }
    }

    // One change at a time; first, an earlier change a kill interrupted is rolled back (its journal names where
    // the earlier files wait: the staging folder below must not be deleted before).
    FolderLock lock;
    if (exists) {
        if (!lock.take(dir)) {
            r.error = dir.string() + ": another change of the folder is under way (it stayed locked for 10 s); nothing was changed";
            return r;
        }
        const FolderRecovery back = rollBack(dir);
        if (back.found) r.recovered = back.message;
        if (!back.ok) {
            r.error = back.message + "; nothing was changed";
            return r;
        }
    }
    // A staging folder a kill left behind (the new files never swapped in, or the old ones not yet deleted).
    for (const auto& e : fs::directory_iterator(parent, ec)) {
        const std::string n = e.path().filename().string();
        if (n.size() == stagePrefix.size() + 6 && n.rfind(stagePrefix, 0) == 0 && e.is_directory(ec) && !e.is_symlink(ec))
            fs::remove_all(e.path(), ec);
    }
    // And the file-by-file fallback's temporaries a kill left in the folder itself.
    if (exists && fs::is_directory(dir, ec))
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (isFallbackTemporary(e.path().filename().string()) && e.is_regular_file(ec) && !e.is_symlink(ec)) fs::remove(e.path(), ec);
    // What the folder holds now, and what of it the change takes away.
    std::set<std::string> removeNames(change.remove.begin(), change.remove.end());
    // The files the change was made from must still be as they were (simulate's outputs are of the plan it read).
    for (const auto& [name, hash] : change.expect) {
        std::string text, why;
        if (!validName(name) || !readFileBounded((dir / name).string(), kMaxExpectedFileBytes, text, &why) || sha256Hex(text) != hash) {
            r.error = (dir / name).string() + ": changed since it was read (another plan into the folder?); nothing was written";
            return r;
        }
    }
    // The earlier manifest's files: removed (a new plan), or kept and still listed (files added to the plan).
    std::vector<std::string> keptLines;
    if (exists) {
        std::ifstream in(dir / kFolderManifest);
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            const std::string n = line.substr(0, line.find('\t'));
            if (!validName(n) || writeNames.count(n)) continue;
            if (change.keepListed) keptLines.push_back(line);
            else removeNames.insert(n);
        }
    }
    for (const auto& n : writeNames) removeNames.erase(n);
    const std::string manifest = manifestText(change, keptLines);
    std::vector<std::string> carried, removed;
    if (exists) {
        for (const auto& e : fs::directory_iterator(dir, ec)) {
            const std::string n = e.path().filename().string();
            if (writeNames.count(n) || n == kFolderManifest || n == kFolderJournal) continue;
            if (removeNames.count(n) && !e.is_directory(ec)) {
                removed.push_back(n);
                continue;
            }
            const auto status = e.symlink_status(ec);
            if (fs::is_regular_file(status) || fs::is_symlink(status)) {
                carried.push_back(n);
            } else if (r.whole) {
                r.whole = false;
                r.notWholeReason = "it holds " + n + ", which is not a plain file";
            }
        }
        if (r.whole && fs::equivalent(dir, fs::current_path(ec), ec)) {
            r.whole = false;
            r.notWholeReason = "it is the current directory";
        }
    }
    std::sort(removed.begin(), removed.end());

    if (r.whole) {
        std::string tmpl = (parent / (stagePrefix + "XXXXXX")).string();
        if (!::mkdtemp(tmpl.data())) {
            r.error = sysError(parent.string() + ": cannot create a staging folder") + "; nothing was changed";
            return r;
        }
        const fs::path stage = tmpl;
        auto fail = [&](const std::string& why) {
            fs::remove_all(stage, ec);
            r.error = why + "; nothing was changed in " + dir.string();
            return r;
        };
        std::string err;
        for (const auto& [name, contents] : change.write)
            if (!writeSynced(stage / name, contents, &err)) return fail(err);
        for (const auto& n : carried) {
            const fs::path from = dir / n, to = stage / n;
            if (fs::is_symlink(from, ec)) {
                fs::copy_symlink(from, to, ec);
                if (ec) return fail(to.string() + ": cannot copy the link: " + ec.message());
            } else if (::link(from.c_str(), to.c_str()) != 0) {
                // A file system without hard links: a copy, flushed like the rest.
                fs::copy_file(from, to, ec);
                if (ec || !syncPath(to, O_RDONLY)) return fail(from.string() + ": cannot carry it over: " + ec.message());
            }
        }
        if (!writeSynced(stage / kFolderManifest, manifest, &err)) return fail(err);
        ::chmod(stage.c_str(), mode);
        if (!syncPath(stage, O_RDONLY | O_DIRECTORY)) return fail(sysError(stage.string() + ": cannot flush to disk"));
        int rc = exists ? exchange(stage, dir) : ::rename(stage.c_str(), dir.c_str());
        if (rc != 0 && exists && (errno == EINVAL || errno == ENOSYS || errno == EXDEV || errno == EBUSY || errno == ENOTSUP)) {
            // This file system cannot swap folders (or the folder is a mount point): file by file below.
            fs::remove_all(stage, ec);
            r.whole = false;
            r.notWholeReason = std::string("the file system cannot swap folders (") + std::strerror(errno) + ")";
        } else if (rc != 0) {
            return fail(sysError(dir.string() + ": cannot put the new files in place"));
        } else {
            fs::remove_all(stage, ec);  // the old folder, now under the staging name
            syncPath(parent, O_RDONLY | O_DIRECTORY);
            r.ok = true;
            for (const auto& [name, contents] : change.write) r.written.push_back(name);
            r.removed = removed;
            return r;
        }
    }

    // File by file, still one plan. Every new file (the manifest too) is written and flushed first, so a full disk
    // fails before anything is replaced (once 1 of 9 files was replaced when the disk filled, and the folder held a
    // new UAV1 beside the old report saying "ready"). Then every file the change replaces or removes is kept as a
    // hard link (old/), and a journal (kFolderJournal) naming each of the change's files and where its earlier
    // version waits is written into the folder atomically; only then are the new files renamed in and the removed
    // ones unlinked, and the journal is removed last. A kill in between (trial 102 of 200 once left a new
    // UAV1.waypoints beside the rest of the earlier plan) leaves the journal: the next change to the folder, and
    // every reader of it (recoverFolder), puts the earlier plan back whole before anything else.
    // The new files and the links wait in a staging folder beside the folder (new/ and old/), where the next change
    // deletes them once no journal needs them; on another file system than the parent's (the folder is a mount
    // point) they wait in the folder itself, as ".<name>.fp-new-XXXXXX" / ".fp-old-XXXXXX".
    fs::create_directories(dir, ec);
    if (lock.fd < 0) lock.take(dir);
    fs::path holding;
    struct stat dirSt {}, parentSt {};
    if (::stat(dir.c_str(), &dirSt) == 0 && ::stat(parent.c_str(), &parentSt) == 0 && dirSt.st_dev == parentSt.st_dev) {
        std::string tmpl = (parent / (stagePrefix + "XXXXXX")).string();
        const bool made = ::mkdtemp(tmpl.data()) != nullptr;
        if (made && ::mkdir((fs::path(tmpl) / "new").c_str(), 0700) == 0 && ::mkdir((fs::path(tmpl) / "old").c_str(), 0700) == 0)
            holding = tmpl;
        else if (made)
            fs::remove_all(tmpl, ec);  // in the folder itself, then
    }
    struct RemoveHolding {
        const fs::path& p;
        bool keep = false;  // a roll-back failed: the journal still needs the earlier files held here
        ~RemoveHolding() {
            std::error_code e;
            if (!p.empty() && !keep) fs::remove_all(p, e);
        }
    } removeHolding{holding};
    std::vector<Step> steps;
    std::string err;
    bool journaled = false;
    auto undo = [&](const std::string& why) {
        std::string restoreProblem;
        if (journaled) {
            const FolderRecovery back = rollBack(dir);
            if (!back.ok) restoreProblem = back.message;
        }
        removeHolding.keep = !restoreProblem.empty();
        for (const Step& st : steps) {
            if (!st.fresh.empty()) ::unlink(st.fresh.c_str());  // not renamed in (in the holding folder, or beside)
            if (!st.old.empty() && holding.empty() && restoreProblem.empty()) ::unlink(st.old.c_str());
        }
        r.written.clear();
        r.error = why + (restoreProblem.empty() ? "; nothing was changed in " + dir.string()
                                                : "; the earlier files could not all be put back (" + restoreProblem + ")");
        return r;
    };
    std::vector<std::pair<std::string, std::string>> files = change.write;
    files.emplace_back(kFolderManifest, manifest);  // after the plan's files, as before
    for (const auto& [name, contents] : files) {
        Step st;
        st.target = dir / name;
        if (!holding.empty()) {
            st.fresh = holding / "new" / name;
        } else if (!freeNameBeside(st.target, ".fp-new-", &st.fresh)) {
            return undo(sysError(dir.string() + ": cannot create a temporary file"));
        }
        steps.push_back(st);
        if (!writeSynced(steps.back().fresh, contents, &err)) return undo(err);
    }
    for (const auto& n : removed) steps.push_back({dir / n, {}, {}});
    if (!journaledReplace(dir, steps, holding, &journaled, &err)) return undo(err);
    testStopPoint();
    for (const Step& st : steps) {
        if (holding.empty() && !st.old.empty()) ::unlink(st.old.c_str());
        if (!st.target.empty() && st.target.filename() != kFolderManifest) {
            if (std::find(removed.begin(), removed.end(), st.target.filename().string()) != removed.end())
                r.removed.push_back(st.target.filename().string());
            else
                r.written.push_back(st.target.filename().string());
        }
    }
    r.ok = true;
    return r;
}

} // namespace fp
