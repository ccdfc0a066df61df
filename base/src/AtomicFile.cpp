#include "handexo/base/AtomicFile.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace handexo {

AtomicFile::AtomicFile(std::string path)
    : m_path(std::move(path)), m_temporary(m_path + ".tmp." + std::to_string(::getpid())) {
    m_out.open(m_temporary, std::ios::binary | std::ios::trunc);
    if (!m_out) throw std::runtime_error("cannot write '" + m_temporary + "'");
}

AtomicFile::~AtomicFile() {
    if (!m_committed) {
        m_out.close();
        std::remove(m_temporary.c_str());
    }
}

void AtomicFile::commit() {
    m_out.flush();
    m_out.close();
    if (!m_out) throw std::runtime_error("writing '" + m_temporary + "' failed");
    std::error_code ec;
    std::filesystem::rename(m_temporary, m_path, ec);
    if (ec)
        throw std::runtime_error("cannot rename '" + m_temporary + "' to '" + m_path +
                                 "': " + ec.message());
    m_committed = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
    AtomicFile file(path);
    file.stream() << content;
    file.commit();
}

}  // namespace handexo
