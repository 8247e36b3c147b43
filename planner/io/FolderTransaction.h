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
// system), so a full disk fails with nothing replaced; then each is renamed over its target, the file it replaces
// kept as a hard link there until all are in, so a failed rename puts the earlier files back. FolderCommit::whole
// says this path was taken: a kill during the renames can still leave a mix. What a kill left is deleted by the
// next change to the folder.
struct FolderChange {
    std::vector<std::pair<std::string, std::string>> write;  // file name (no '/') and its contents
    std::vector<std::string> remove;                         // names to take away if present
};

struct FolderCommit {
    bool ok = false;
    std::string error;                 // when !ok: what failed; the folder is as it was
    std::vector<std::string> written;  // the change's files, now in the folder
    std::vector<std::string> removed;  // names that were in the folder and are gone
    bool whole = true;                 // swapped as one change (false: file by file, see above)
    std::string notWholeReason;        // why not, when !whole
};

inline constexpr const char* kFolderManifest = "MANIFEST.txt";

FolderCommit commitFolder(const std::string& dir, const FolderChange& change);

// The file names a folder's manifest lists (empty when it has none).
std::vector<std::string> folderManifestFiles(const std::string& dir);

} // namespace fp
