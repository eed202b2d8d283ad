#pragma once
// Atomic file writes: write to a temporary file beside the target, flush it to disk, then
// rename it over the target. A reader (or a rerun after a crash) sees either the old file or
// the complete new one, never a half-written file.
#include <string>
#include <string_view>

namespace benthic {

// Writes `contents` to `path` atomically: every write, the fsync and the close are checked, and
// only a complete file is renamed into place. Throws (ThrowFileError, core/error.h), naming the
// path, BadInput when the folder is missing, EnvironmentError when the machine refuses (a full
// disk, a file size limit, no permission, a read-only file system); the temporary is removed.
void WriteFileAtomic(const std::string& path, std::string_view contents);

// A temporary path next to `path` (same directory, so rename is atomic), unique to this process,
// keeping the extension: "<dir>/.<stem>.tmp-<pid>-<n><ext>" (database.db ->
// .database.tmp-4242-0.db). RemoveStaleTemporaries() deletes leftovers of processes that are no
// longer running (and their SQLite journals); those of live processes are left alone.
std::string TemporaryPathFor(const std::string& path);
void RemoveStaleTemporaries(const std::string& path);
// The same for every file below `dir` (a project: a killed benthic-colour's
// images/colour/left/.0001.tmp-4242-0.png): every temporary of a process no longer running.
// Returns how many were removed.
int RemoveStaleTemporariesIn(const std::string& dir);

// Flushes `temporary` to disk and renames it over `path`, then flushes the directory entry;
// a failed flush or rename removes `temporary` and throws like WriteFileAtomic.
void CommitTemporary(const std::string& temporary, const std::string& path);

// A folder written whole (benthic-synth's survey, benthic-texture's texture/): its files go into
// a hidden staging folder beside it, ".<name>.partial-<pid>", which PutFolderInPlace renames over
// it once complete, so that a reader sees the previous folder or the complete new one, never
// a part. StagingFolderFor also removes the staging folders of processes no longer running.
std::string StagingFolderFor(const std::string& dir);
// Renames `staging` to `dir`; an existing `dir` is moved aside first (".<name>.old-<pid>"),
// put back when the rename fails, and removed once the new one is in place.
void PutFolderInPlace(const std::string& staging, const std::string& dir);

// Throws BadInput naming `dir` when it could not be created: it exists and is not a folder or a
// parent of it is a file; EnvironmentError when the nearest existing folder refuses a new file
// (no permission, a read-only file system). Creates nothing (a probe file is made and removed).
void CheckDirectoryCanBeWritten(const std::string& dir);

}  // namespace benthic
