#pragma once
// What every fuzz target shares. A target feeds its input to a reader through the entry point
// the command line uses; an InputError (the reader's verdict on bad input) is the expected end,
// anything else escaping (an "internal error" to a user), a crash, a sanitizer report or a hang
// is a finding. Built two ways (tests/fuzz/CMakeLists.txt): as a libFuzzer target, and as a
// regression runner (RegressionMain.cpp) that ctest runs on the corpus and on every input a
// finding left in regressions/.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/Diagnostics.h"

namespace handexo::fuzz {

/// Runs `read`; returns normally for success or an InputError, aborts (a finding) otherwise.
template <class F>
void expectCleanEnd(F&& read) {
    try {
        read();
    } catch (const InputError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz finding: an internal error escaped: %s\n", e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "fuzz finding: a non-standard exception escaped\n");
        std::abort();
    }
}

/// A folder of this process's own, made once and removed at exit: in /dev/shm where there is one
/// (a file written and read back per input costs ~0.5 ms there, ~3 ms on this machine's disk),
/// else in the temporary directory.
inline const std::filesystem::path& scratch() {
    struct Folder {
        std::filesystem::path path;
        Folder() {
            std::error_code ec;
            const bool shm =
                std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0;
            path =
                (shm ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path()) /
                ("handexo-fuzz-" + std::to_string(::getpid()));
            std::filesystem::create_directories(path);
        }
        ~Folder() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static const Folder folder;
    return folder.path;
}

/// Writes the input to `path` (for readers that take a path).
inline void writeInput(const std::filesystem::path& path, const std::uint8_t* data,
                       std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) {
        std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
        std::abort();
    }
}

}  // namespace handexo::fuzz
