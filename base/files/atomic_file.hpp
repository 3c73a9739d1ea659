// Writing a file all or nothing: into a temporary file in the same folder, renamed over the target
// once every byte is out. A reader sees the old file or the whole new one, never half of one.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace kinelab {

/// What every temporary file's name carries ("cloud.ply.kinelab-tmp.PID.N"), so that a folder's
/// watcher (the page's downloads) can pass them over.
inline constexpr const char* kTemporaryFileMarker = ".kinelab-tmp.";

/// Writes `path` from what `write` puts on the stream. A failure anywhere (no such folder, no
/// rights, a full disk, a file-size limit, an exception from `write`) throws std::runtime_error
/// naming the file and the reason, removes the temporary file and leaves `path` as it was.
/// The new file gets the usual permissions (0666 less the umask). It is not fsync'ed: this guards
/// against failed writes, not against power loss.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// The same for bytes already in memory.
void writeFileAtomically(const std::string& path, const std::string& bytes);

/// Makes a write past the process's file-size limit fail with EFBIG (and so a clear message)
/// instead of killing the process with SIGXFSZ. Call once at start-up.
void reportFileSizeLimitAsAnError();

}  // namespace kinelab
