#pragma once
// Atomic replacement of a file a user would lose (checkpoints, snapshots, the VTK
// series): the content goes to a hidden temporary file beside the target, is flushed
// to disk (fsync), then renamed over the target, and the folder is flushed too. A
// rename within one file system is atomic, so after a crash or kill -9 the target is
// either the old complete file or the new complete file, never a partial one; at worst
// a temporary ".NAME.partial-PID" is left behind, which no reader looks at.
#include <functional>
#include <string>

namespace wetgran::dem::io {

// The temporary path a writer fills before it is renamed to `path`:
// DIR/.NAME.partial-PID (hidden, and not ending in the target's extension, so globs
// such as snapshots/*.h5 never pick it up).
std::string temporaryPathFor(const std::string& path);

// fsync(temporary), rename(temporary, path), fsync(folder of path). Throws naming
// `path` on failure.
void commitTemporary(const std::string& temporary, const std::string& path);

// Calls write(temporaryPath) and commits it; on an exception removes the temporary
// file and rethrows, leaving any previous `path` untouched.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// Writes `text` to `path` atomically.
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace wetgran::dem::io
