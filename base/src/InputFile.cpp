#include "handexo/base/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace handexo {

namespace {

std::uint64_t fromEnvironment(const char* name, std::uint64_t fallback) {
    const char* text = std::getenv(name);
    if (!text || !*text) return fallback;
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (*end != '\0' || errno == ERANGE || v == 0 || text[0] == '-')
        throw InputError(std::string("environment variable ") + name + "='" + text +
                         "': expected a whole number > 0");
    return v;
}

ReadLimits& storage() {
    static ReadLimits limits = [] {
        ReadLimits l;
        l.maxModelBytes = fromEnvironment("HANDEXO_MAX_MODEL_BYTES", l.maxModelBytes);
        l.maxIncludeDepth = int(std::min<std::uint64_t>(
            fromEnvironment("HANDEXO_MAX_INCLUDE_DEPTH", l.maxIncludeDepth), 1 << 20));
        l.maxDataBytes = fromEnvironment("HANDEXO_MAX_DATA_BYTES", l.maxDataBytes);
        l.maxRows = fromEnvironment("HANDEXO_MAX_ROWS", l.maxRows);
        l.maxLineBytes = fromEnvironment("HANDEXO_MAX_LINE_BYTES", l.maxLineBytes);
        l.maxColumns = fromEnvironment("HANDEXO_MAX_COLUMNS", l.maxColumns);
        return l;
    }();
    return limits;
}

SourceLocation placeOf(const std::string& path, const SourceLocation& from) {
    return from.file.empty() ? SourceLocation{path, 0} : from;
}

// the one place that explains a rejected file
[[noreturn]] void reject(const std::string& path, const SourceLocation& from,
                         const std::string& what, const std::string& why) {
    throw InputError(placeOf(path, from), "", "", what + " '" + path + "' " + why);
}

}  // namespace

const ReadLimits& readLimits() {
    return storage();
}

void setReadLimits(const ReadLimits& limits) {
    storage() = limits;
}

std::uint64_t checkInputFile(const std::string& path, std::uint64_t maxBytes, const char* variable,
                             const SourceLocation& from, const std::string& what) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        reject(path, from, what, std::string("cannot be opened: ") + std::strerror(errno));
    if (!S_ISREG(info.st_mode))
        reject(path, from, what,
               S_ISDIR(info.st_mode) ? "is a directory, not a file"
                                     : "is not a regular file (a device, pipe or socket)");
    if (std::uint64_t(info.st_size) > maxBytes)
        reject(path, from, what,
               "is " + std::to_string(info.st_size) + " bytes, more than the limit of " +
                   std::to_string(maxBytes) + " (" + variable + ")");
    return std::uint64_t(info.st_size);
}

std::string readInputFile(const std::string& path, std::uint64_t maxBytes, const char* variable,
                          const SourceLocation& from, const std::string& what) {
    const std::uint64_t size = checkInputFile(path, maxBytes, variable, from, what);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) reject(path, from, what, std::string("cannot be opened: ") + std::strerror(errno));
    std::string text;
    text.reserve(size);
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            ::close(fd);
            reject(path, from, what, std::string("cannot be read: ") + std::strerror(error));
        }
        if (n == 0) break;
        text.append(buffer, std::size_t(n));
        // a file that grows while it is read stops at the limit too
        if (text.size() > maxBytes) {
            ::close(fd);
            reject(path, from, what,
                   "grew past the limit of " + std::to_string(maxBytes) + " bytes (" + variable +
                       ") while it was read");
        }
    }
    ::close(fd);
    return text;
}

}  // namespace handexo
