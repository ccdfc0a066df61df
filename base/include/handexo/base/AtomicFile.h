#pragma once
/// \file
/// Writes that never leave a half-written file under the final name: data goes to a temporary
/// file beside the target, which is renamed over the target only once complete. A write that
/// fails throws IoError naming the file and the system's reason (strerror), so that a full disk
/// reads as one ("No space left on device") and a sweep can tell it from a failed case.

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

namespace handexo {

/// A file that could not be written (or a folder not created): an environment failure, not bad
/// input. what() is "cannot write 'PATH': REASON".
class IoError : public std::runtime_error {
public:
    /// `error`: the errno of the failed call.
    IoError(const std::string& path, int error, const std::string& detail = "");
    const std::string& path() const { return m_path; }
    int error() const { return m_error; }

private:
    std::string m_path;
    int m_error;
};

class AtomicFile {
public:
    /// Creates `path`.tmp.<pid> for writing; throws IoError when it cannot.
    explicit AtomicFile(std::string path);
    /// Removes the temporary file unless commit() succeeded.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream();
    /// Writes out, closes and renames onto the final path; throws IoError on failure (the
    /// temporary is removed and the target left as it was).
    void commit();

private:
    class Buffer;
    std::string m_path;
    std::string m_temporary;
    std::unique_ptr<Buffer> m_buffer;
    std::unique_ptr<std::ostream> m_out;
    bool m_committed = false;
};

/// Writes `content` to `path` atomically; throws IoError.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace handexo
