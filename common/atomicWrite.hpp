#pragma once
// Atomic replacement of a file a user would lose, for every stage (dem/io's checkpoints,
// snapshots and VTK series, the fields file, every file wetgran-fit writes): the content goes to a hidden temporary file beside the target, is flushed
// to disk (fsync), then renamed over the target, and the folder is flushed too. A
// rename within one file system is atomic, so after a crash or kill -9 the target is
// either the old complete file or the new complete file, never a partial one; at worst
// a temporary ".NAME.partial-PID" is left behind, which no reader looks at.
#include <functional>
#include <string>

namespace wetgran::common {

// The temporary path a writer fills before it is renamed to `path`:
// DIR/.NAME.partial-PID (hidden, and not ending in the target's extension, so globs
// such as snapshots/*.h5 never pick it up).
std::string temporaryPathFor(const std::string& path);

// fsync(temporary), rename(temporary, path), fsync(folder of path). Throws naming
// `path` on failure.
void commitTemporary(const std::string& temporary, const std::string& path);

// What to do when the folder of `path` does not exist: fail (a run folder must have
// been made by its owner), or create it and its parents (wetgran-fit's --output).
enum class MissingFolder { fail, create };

// Calls write(temporaryPath) and commits it; on an exception removes the temporary
// file and rethrows, leaving any previous `path` untouched and no temporary behind.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write,
                     MissingFolder missingFolder = MissingFolder::fail);

// Writes `text` to `path` atomically.
void writeTextAtomically(const std::string& path, const std::string& text,
                         MissingFolder missingFolder = MissingFolder::fail);

}  // namespace wetgran::common
