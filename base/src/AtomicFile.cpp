#include "handexo/base/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <streambuf>
#include <vector>

namespace handexo {

IoError::IoError(const std::string& path, int error, const std::string& detail)
    : std::runtime_error("cannot write '" + path + "'" +
                         (detail.empty() ? "" : " (" + detail + ")") + ": " + std::strerror(error)),
      m_path(path),
      m_error(error) {}

// a stream buffer over a file descriptor that keeps the errno of the first failed write
class AtomicFile::Buffer : public std::streambuf {
public:
    explicit Buffer(int fd) : m_fd(fd), m_data(1 << 16) {
        setp(m_data.data(), m_data.data() + m_data.size());
    }
    ~Buffer() override {
        if (m_fd >= 0) ::close(m_fd);
    }
    int error() const { return m_error; }
    // writes what is buffered and closes; the errno of the first failure, or 0
    int finish() {
        drain();
        if (m_fd >= 0 && ::close(m_fd) != 0 && !m_error) m_error = errno;
        m_fd = -1;
        return m_error;
    }

protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return drain() ? 0 : -1; }

private:
    bool drain() {
        const char* p = pbase();
        std::size_t left = std::size_t(pptr() - pbase());
        while (left > 0 && !m_error) {
            const ssize_t n = ::write(m_fd, p, left);
            if (n < 0) {
                if (errno == EINTR) continue;
                m_error = errno;
            } else {
                p += n;
                left -= std::size_t(n);
            }
        }
        setp(m_data.data(), m_data.data() + m_data.size());
        return !m_error;
    }

    int m_fd;
    int m_error = 0;
    std::vector<char> m_data;
};

AtomicFile::AtomicFile(std::string path)
    : m_path(std::move(path)), m_temporary(m_path + ".tmp." + std::to_string(::getpid())) {
    const int fd = ::open(m_temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw IoError(m_path, errno, "its temporary file '" + m_temporary + "'");
    m_buffer = std::make_unique<Buffer>(fd);
    m_out = std::make_unique<std::ostream>(m_buffer.get());
}

AtomicFile::~AtomicFile() {
    if (!m_committed) {
        m_buffer->finish();
        std::remove(m_temporary.c_str());
    }
}

std::ostream& AtomicFile::stream() {
    return *m_out;
}

void AtomicFile::commit() {
    m_out->flush();
    if (const int error = m_buffer->finish()) {
        std::remove(m_temporary.c_str());
        m_committed = true;  // nothing left to clean up
        throw IoError(m_path, error);
    }
    if (std::rename(m_temporary.c_str(), m_path.c_str()) != 0) {
        const int error = errno;
        std::remove(m_temporary.c_str());
        m_committed = true;
        throw IoError(m_path, error, "renaming '" + m_temporary + "' onto it");
    }
    m_committed = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
    AtomicFile file(path);
    file.stream().write(content.data(), std::streamsize(content.size()));
    file.commit();
}

}  // namespace handexo
