#pragma once
/// \file
/// Writes that never leave a half-written file under the final name: data goes to a temporary
/// file beside the target, which is renamed over the target only once complete.

#include <fstream>
#include <string>

namespace handexo {

class AtomicFile {
public:
    /// Opens `path`.tmp.<pid> for writing; throws std::runtime_error when it cannot.
    explicit AtomicFile(std::string path);
    /// Removes the temporary file unless commit() succeeded.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return m_out; }
    /// Flushes, closes and renames onto the final path; throws std::runtime_error on failure.
    void commit();

private:
    std::string m_path;
    std::string m_temporary;
    std::ofstream m_out;
    bool m_committed = false;
};

/// Writes `content` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace handexo
