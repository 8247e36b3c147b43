#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fp {

// Replaces a set of files in an output folder as one change: afterwards the folder holds the new set whole, or
// (on any failure, a full disk, a kill -9 at any instant) the old set whole, never a mix. docs/reliability.md.
//
// How: the new folder is built beside the old one (a hidden sibling ".<name>.fp-stage-XXXXXX" in the same parent):
// the new files, hard links to every file of the old folder that is not the change's to write or remove, and a
// manifest (kFolderManifest) naming the change's files. It is flushed to disk, then swapped with the old folder in
// one rename (renameat2 RENAME_EXCHANGE), and the old folder, now under the sibling name, is deleted. A kill
// before the swap leaves the old folder as it was; after it, the new one. A sibling a kill left behind is deleted
// by the next change to the same folder.
//
// The files an earlier change's manifest names and this change does not write are removed with it, so a plan
// whose drones were renamed leaves no file of the earlier plan behind.
//
// When the folder cannot be swapped whole (it holds a subfolder, a socket or a FIFO, which cannot be linked; it
// is the current directory or a mount point), every new file is first written and flushed in a staging folder
// beside it (the same sibling; in the folder itself as ".<name>.fp-new-XXXXXX" when the parent is another file
// system), so a full disk fails with nothing replaced; every file it replaces or removes is kept as a hard link
// there; a journal (kFolderJournal) naming each file of the change and where its earlier version waits is
// written into the folder atomically; then the files are renamed in (or removed), and the journal is removed
// last. FolderCommit::whole says this path was taken. A kill during it leaves the journal: the next change to the
// folder, and every reader of a plan folder (recoverFolder), first rolls the interrupted change back, so the
// folder holds the earlier plan whole again, and says so.
//
// FolderChange::keepListed adds files to the folder's set instead (simulate's outputs beside the plan it flew):
// the files the earlier manifest lists stay, listed as they were, and the new ones are listed after them; a later
// change without it removes them all.
struct FolderChange {
    std::vector<std::pair<std::string, std::string>> write;  // file name (no '/') and its contents
    std::vector<std::string> remove;                         // names to take away if present
    bool keepListed = false;                                 // keep the earlier manifest's files (see above)
    // Files of the folder the change was made from, with the SHA-256 they had then: if any differs (another
    // change came between), nothing is written.
    std::vector<std::pair<std::string, std::string>> expect;
};

struct FolderCommit {
    bool ok = false;
    std::string error;                 // when !ok: what failed; the folder is as it was
    std::vector<std::string> written;  // the change's files, now in the folder
    std::vector<std::string> removed;  // names that were in the folder and are gone
    bool whole = true;                 // swapped as one change (false: file by file, see above)
    std::string notWholeReason;        // why not, when !whole
    std::string recovered;             // an interrupted earlier change rolled back first: what was done
};

inline constexpr const char* kFolderManifest = "MANIFEST.txt";
inline constexpr const char* kFolderJournal = "MANIFEST.txt.journal";

struct FolderRecovery {
    bool found = false;   // the folder held an interrupted change (its journal)
    bool ok = true;       // false: it could not be rolled back; the folder may hold a mix (message says what to do)
    std::string message;  // what was found and done, for the user; empty when nothing was found
};

// For every reader of a plan folder, before it reads: an interrupted file-by-file change (its journal is there) is
// rolled back, the earlier files put back whole, and the kill's temporaries deleted. Nothing is done (and nothing
// said) for a folder without them.
FolderRecovery recoverFolder(const std::string& dir);

FolderCommit commitFolder(const std::string& dir, const FolderChange& change);

// Puts files already written and flushed in `dir` (each: its path, and the name it takes there) over their
// targets in that folder as one change, with the journal of commitFolder's fallback: after a kill anywhere,
// recoverFolder (the next reader) finds the earlier files all back, or the new ones all in. No manifest is written.
// make-sample-map's image and DEM, which a mission names together.
bool replaceFilesTogether(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files, std::string* error);

// The file names a folder's manifest lists (empty when it has none). Each manifest line is the name, the size in
// bytes and the SHA-256 (hex), tab-separated.
std::vector<std::string> folderManifestFiles(const std::string& dir);

} // namespace fp
