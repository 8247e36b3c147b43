#include "io/FolderTransaction.h"

#include "io/TextFormat.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>  // renameat2
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace fp {

namespace fs = std::filesystem;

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

std::string manifestText(const FolderChange& c) {
    std::ostringstream s;
    s << "# The files the last change wrote to this folder, with their sizes in bytes; written with them, as one\n"
         "# change (formation-planner, docs/reliability.md). Files not listed were there before.\n";
    for (const auto& [name, contents] : c.write) s << name << "\t" << contents.size() << "\n";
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

// A free name for a hard link beside `target` (link() does not take a template as mkstemp does).
bool linkBeside(const fs::path& target, const std::string& tag, fs::path* out) {
    static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string suffix;
        for (int i = 0; i < 6; ++i) suffix += kChars[std::rand() % 62];
        const fs::path p = target.parent_path() / ("." + target.filename().string() + tag + suffix);
        if (::link(target.c_str(), p.c_str()) == 0) {
            *out = p;
            return true;
        }
        if (errno != EEXIST) return false;
    }
    return false;
}

bool validName(const std::string& n) {
    return !n.empty() && n != "." && n != ".." && n.find('/') == std::string::npos && n.find('\0') == std::string::npos &&
           n != kFolderManifest;
}

} // namespace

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
    fs::path dir = fs::absolute(dirIn, ec).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    if (fs::is_symlink(dir, ec)) dir = fs::canonical(dir, ec);  // swap the folder the link points to, keep the link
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

    // What the folder holds now, and what of it the change takes away.
    std::set<std::string> removeNames(change.remove.begin(), change.remove.end());
    if (exists)
        for (const auto& n : folderManifestFiles(dir.string())) removeNames.insert(n);
    for (const auto& n : writeNames) removeNames.erase(n);
    std::vector<std::string> carried, removed;
    if (exists) {
        for (const auto& e : fs::directory_iterator(dir, ec)) {
            const std::string n = e.path().filename().string();
            if (writeNames.count(n) || n == kFolderManifest) continue;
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
        if (!writeSynced(stage / kFolderManifest, manifestText(change), &err)) return fail(err);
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

    // File by file, still one plan: every new file (the manifest too) is written and flushed first, so a full disk
    // fails before anything is replaced; then each is renamed over its target, the file it replaces kept as a hard
    // link until all are in, so a failed rename puts every replaced file back. Once 1 of 9 files was replaced when
    // the disk filled, and the folder held a mix (a new UAV1, the old report saying "ready"). A kill during the
    // renames can still leave a mix (the window is renames only, no writes).
    // The new files and the links wait in a staging folder beside the folder (new/ and old/), where a kill leaves
    // them outside the folder and the next change deletes them; on another file system than the parent's (the
    // folder is a mount point) they wait in the folder itself, as ".<name>.fp-new-XXXXXX" / ".fp-old-XXXXXX".
    fs::create_directories(dir, ec);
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
        ~RemoveHolding() {
            std::error_code e;
            if (!p.empty()) fs::remove_all(p, e);
        }
    } removeHolding{holding};
    struct Step {
        fs::path target, fresh, old;  // old: empty when there was no file to replace (or no link could be made)
        bool existed = false, done = false;
    };
    std::vector<Step> steps;
    auto undo = [&](const std::string& why) {
        std::string restoreProblem;
        for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
            if (it->done) {
                if (!it->old.empty()) {
                    if (::rename(it->old.c_str(), it->target.c_str()) != 0) restoreProblem = sysError(it->target.string() + ": cannot be put back");
                    it->old.clear();
                } else if (!it->existed) {
                    ::unlink(it->target.c_str());
                } else {
                    restoreProblem = it->target.string() + ": cannot be put back (no link to the earlier file could be made)";
                }
            }
            if (!it->fresh.empty() && !it->done) ::unlink(it->fresh.c_str());  // in the holding folder, or beside
            if (!it->old.empty()) ::unlink(it->old.c_str());
        }
        r.written.clear();
        r.error = why + (restoreProblem.empty() ? "; nothing was changed in " + dir.string()
                                                : "; the earlier files could not all be put back (" + restoreProblem + ")");
        return r;
    };
    std::vector<std::pair<std::string, std::string>> files = change.write;
    files.emplace_back(kFolderManifest, manifestText(change));  // after the plan's files, as before
    for (const auto& [name, contents] : files) {
        Step st;
        st.target = dir / name;
        if (!holding.empty()) {
            st.fresh = holding / "new" / name;
        } else {
            std::string tmpl = (dir / ("." + name + ".fp-new-XXXXXX")).string();
            const int fd = ::mkstemp(tmpl.data());
            if (fd < 0) return undo(sysError(dir.string() + ": cannot create a temporary file"));
            ::close(fd);
            ::unlink(tmpl.c_str());  // writeSynced creates it exclusively, with the usual mode
            st.fresh = tmpl;
        }
        steps.push_back(st);
        std::string err;
        if (!writeSynced(steps.back().fresh, contents, &err)) return undo(err);
    }
    for (auto& st : steps) {
        st.existed = fs::exists(fs::symlink_status(st.target, ec));
        // link() does not follow a symbolic link: a link the folder held is kept as itself.
        if (st.existed) {
            if (!holding.empty()) {
                st.old = holding / "old" / st.target.filename();
                if (::link(st.target.c_str(), st.old.c_str()) != 0) st.old.clear();
            } else if (!linkBeside(st.target, ".fp-old-", &st.old)) {
                st.old.clear();
            }
        }
        if (::rename(st.fresh.c_str(), st.target.c_str()) != 0) return undo(sysError(st.target.string() + ": cannot put the new file in place"));
        st.done = true;
        st.fresh.clear();
    }
    for (auto& st : steps) {
        if (!st.old.empty()) ::unlink(st.old.c_str());
        if (st.target.filename() != kFolderManifest) r.written.push_back(st.target.filename().string());
    }
    syncPath(dir, O_RDONLY | O_DIRECTORY);
    for (const auto& n : removed)
        if (::unlink((dir / n).c_str()) == 0) r.removed.push_back(n);
        else if (errno != ENOENT) r.error = sysError((dir / n).string() + ": cannot remove");
    r.ok = r.error.empty();
    return r;
}

} // namespace fp
